// Every key a comparison's metrics object can hold (pair_metrics_json(), plus compare's alpha_max), in one
// table: which --metric family computes it, which way is better, whether a --fail/--warn threshold may name it
// whether compare's CSV has a column for it and whether report.html's per-mask table does. Threshold names, the
// better direction, the CSV columns and report.html's metric tables are derived from it; docs/metrics.md documents every key (a test checks that it names each one).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rt {

enum class MetricFamily { basic, ssim, flip, shift, hdr, hdrflip };  // the --metric choice that computes it ("basic" always)
enum class Better { lower, higher, neither };          // neither: a count or a parameter, not an error

struct MetricInfo {
    const char* key;
    MetricFamily family;
    Better better;
    bool threshold;  // may be named in --fail / --warn and a suite's thresholds
    bool csv;        // a column of compare --csv, in table order
    bool per_mask;   // a column of report.html's per-mask table (the few that read well mask by mask)
};

// In the order of compare's CSV columns and of the threshold names in messages.
const std::vector<MetricInfo>& metric_table();

// The row of `key`, or nullptr for a key no comparison writes.
const MetricInfo* find_metric(std::string_view key);

// The keys of the rows where `member` is true (&MetricInfo::threshold, ::csv or ::per_mask), in table order.
std::vector<std::string> metric_keys(bool MetricInfo::*member);

} // namespace rt
