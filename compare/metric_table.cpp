#include "compare/metric_table.h"

namespace rt {

namespace {

using F = MetricFamily;
using B = Better;

// key, family, better, threshold, csv, per_mask; the formulas are in docs/metrics.md
const std::vector<MetricInfo> table = {
    {"mae", F::basic, B::lower, true, true, true},
    {"rmse", F::basic, B::lower, true, true, true},
    {"psnr", F::basic, B::higher, true, true, true},
    {"psnr_peak", F::basic, B::neither, false, false, false},
    {"psnr_peak1", F::basic, B::higher, true, true, false},
    {"max", F::basic, B::lower, true, true, true},
    {"percent_over", F::basic, B::lower, true, true, true},
    {"pixels_over", F::basic, B::lower, true, true, false},
    {"pixels", F::basic, B::neither, false, true, true},
    {"nonfinite", F::basic, B::lower, true, true, true},
    {"alpha_max", F::basic, B::lower, true, false, false},
    {"threshold", F::basic, B::neither, false, true, false},
    {"ssim", F::ssim, B::higher, true, true, true},
    {"flip_mean", F::flip, B::lower, true, true, true},
    {"flip_weighted_median", F::flip, B::lower, true, true, true},
    {"flip_q1", F::flip, B::lower, true, true, false},
    {"flip_q3", F::flip, B::lower, true, true, false},
    {"flip_min", F::flip, B::lower, true, true, false},
    {"flip_max", F::flip, B::lower, true, true, true},
    {"shift_radius", F::shift, B::neither, false, true, false},
    {"shift_mean", F::shift, B::lower, true, true, false},
    {"shift_max", F::shift, B::lower, true, true, true},
    {"shift_percent_over", F::shift, B::lower, true, true, false},
    {"relmse", F::hdr, B::lower, true, true, false},
    {"log_rmse", F::hdr, B::lower, true, true, false},
    {"ssim_tonemapped", F::hdr, B::higher, true, true, false},
    {"hdrflip_mean", F::hdrflip, B::lower, true, true, false},
    {"hdrflip_max", F::hdrflip, B::lower, true, true, false},
    {"hdrflip_start_exposure", F::hdrflip, B::neither, false, true, false},
    {"hdrflip_stop_exposure", F::hdrflip, B::neither, false, true, false},
    {"hdrflip_exposures", F::hdrflip, B::neither, false, true, false},
};

} // namespace

const std::vector<MetricInfo>& metric_table() { return table; }

const MetricInfo* find_metric(std::string_view key) {
    for (const MetricInfo& m : table)
        if (key == m.key) return &m;
    return nullptr;
}

std::vector<std::string> metric_keys(bool MetricInfo::*member) {
    std::vector<std::string> keys;
    for (const MetricInfo& m : table)
        if (m.*member) keys.emplace_back(m.key);
    return keys;
}

} // namespace rt
