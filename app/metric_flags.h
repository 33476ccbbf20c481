// The metric flags shared by `compare`, `run` and `check`: which metrics, FLIP's pixels per degree (directly or
// from the viewing set-up), the shift-tolerant radius; and how a verdict is printed.
#pragma once

#include "compare/pair_metrics.h"
#include "compare/thresholds.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace rt {

struct MetricFlags {
    std::string metric = "default";   // --metric default | all | basic,ssim,flip,shift,hdr,hdrflip
    std::optional<float> ppd;         // --ppd, pixels per degree
    float distance_m = 0.7f;          // --viewing-distance, metres
    float monitor_width_m = 0.7f;     // --monitor-width, metres
    float monitor_pixels = 3840.0f;   // --monitor-resolution, pixels across
    int shift_radius = 1;             // --shift-radius, pixels
};

void add_metric_flags(CLI::App& cmd, MetricFlags& flags);

// The options the flags ask for; ppd from --ppd, else from the viewing set-up (67.02 by default).
// threshold is left at its default (the command sets it). Throws InputError for an unknown --metric.
MetricOptions metric_options(const MetricFlags& flags);

// One line per threshold ("FAIL masks.shadow.rmse = 0.031 > 0.02") and the verdict, on stdout.
void print_verdict(const Verdict& verdict, std::FILE* out = stdout);

// The same with `gate_lines` (app/gates.h gate_lines) after the thresholds' and the verdict of `exit_code`, the
// thresholds' and the gates' together.
void print_verdict(const Verdict& verdict, const std::string& gate_lines, int exit_code, std::FILE* out = stdout);

} // namespace rt
