// The threshold flags shared by `compare` and `run` (idiff's -fail / -warn / -failpercent, per metric and mask).
#pragma once

#include "compare/thresholds.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rt {

struct ThresholdOptions {
    std::vector<std::string> fail;     // --fail METRIC=VALUE, repeatable
    std::vector<std::string> warn;     // --warn METRIC=VALUE, repeatable
    std::optional<double> failpercent;  // --failpercent P: fail when more than P % of pixels exceed --failthresh
    bool allow_nonfinite = false;       // --allow-nonfinite: NaN / Inf pixels do not fail the comparison
    bool failthresh_given = false;      // the command's --failthresh was on the command line (set by the command)
};

// Adds --fail, --warn, --failpercent and --allow-nonfinite to `cmd` (--failthresh is the command's own).
void add_threshold_options(CLI::App& cmd, ThresholdOptions& options);

// The thresholds the flags ask for, in order: nonfinite=0 (fail, unless allowed), percent_over=P (fail), then
// each --fail and --warn. P is --failpercent when given; else `implicit_failpercent` (compare's implicit pixel
// test, idiff's default 0) when set and either no --fail / --warn is given or --failthresh is. `masks`: the
// mask names the command's comparisons can have (parse_threshold). Throws InputError.
std::vector<Threshold> thresholds_from(const ThresholdOptions& options, const std::vector<std::string>& masks,
                                       std::optional<double> implicit_failpercent = std::nullopt);

} // namespace rt
