#include "compare/metric_table.h"

namespace rt {

namespace {

using F = MetricFamily;
using B = Better;

// key, family, better, threshold, csv; the formulas are in docs/metrics.md
const std::vector<MetricInfo> table = {
    {"mae", F::basic, B::lower, true, true},
    {"rmse", F::basic, B::lower, true, true},
    {"psnr", F::basic, B::higher, true, true},
    {"psnr_peak", F::basic, B::neither, false, false},
    {"psnr_peak1", F::basic, B::higher, true, true},
    {"max", F::basic, B::lower, true, true},
    {"percent_over", F::basic, B::lower, true, true},
    {"pixels_over", F::basic, B::lower, true, true},
    {"pixels", F::basic, B::neither, false, true},
    {"nonfinite", F::basic, B::lower, true, true},
    {"alpha_max", F::basic, B::lower, true, false},
    {"threshold", F::basic, B::neither, false, true},
    {"ssim", F::ssim, B::higher, true, true},
    {"flip_mean", F::flip, B::lower, true, true},
    {"flip_weighted_median", F::flip, B::lower, true, true},
    {"flip_q1", F::flip, B::lower, true, true},
    {"flip_q3", F::flip, B::lower, true, true},
    {"flip_min", F::flip, B::lower, true, true},
    {"flip_max", F::flip, B::lower, true, true},
    {"shift_radius", F::shift, B::neither, false, true},
    {"shift_mean", F::shift, B::lower, true, true},
    {"shift_max", F::shift, B::lower, true, true},
    {"shift_percent_over", F::shift, B::lower, true, true},
    {"relmse", F::hdr, B::lower, true, true},
    {"log_rmse", F::hdr, B::lower, true, true},
    {"ssim_tonemapped", F::hdr, B::higher, true, true},
    {"hdrflip_mean", F::hdrflip, B::lower, true, true},
    {"hdrflip_max", F::hdrflip, B::lower, true, true},
    {"hdrflip_start_exposure", F::hdrflip, B::neither, false, true},
    {"hdrflip_stop_exposure", F::hdrflip, B::neither, false, true},
    {"hdrflip_exposures", F::hdrflip, B::neither, false, true},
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
