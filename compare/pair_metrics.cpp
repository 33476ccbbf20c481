#include "compare/pair_metrics.h"

#include "compare/relative_error.h"
#include "compare/shift_tolerant.h"
#include "compare/ssim.h"
#include "compare/tone_map.h"
#include "core/error.h"

#include <cmath>
#include <sstream>

namespace rt {

namespace {

constexpr MetricSet every_family{true, true, true, true, true};

// Adds the families one --metric entry names to `s`; false for an unknown entry.
bool add_family(MetricSet& s, const std::string& item) {
    if (item == "ssim") s.ssim = true;
    else if (item == "flip") s.flip = true;
    else if (item == "shift") s.shift = true;
    else if (item == "hdr") s.hdr = true;
    else if (item == "hdrflip") s.hdrflip = true;
    else if (item == "default") s.ssim = s.flip = s.shift = true;
    else if (item == "all") s = every_family;
    else return item == "basic";
    return true;
}

// The HDR-aware maps, on the linear images.
void add_hdr_maps(PairMaps& m, const Image& reference, const Image& test, const MetricOptions& o) {
    if (o.which.hdr) {
        m.relative_se = relative_squared_error(reference, test);
        m.log_se = log_squared_error(reference, test);
        m.ssim_tonemapped = ssim_map(reinhard_display(reference), reinhard_display(test));
    }
    if (o.which.hdrflip) {
        m.hdrflip_range = hdrflip_exposure_range(reference);
        m.hdrflip = hdrflip_error_map(reference, test, o.ppd, m.hdrflip_range);
    }
}

// The mean SSIM of `map`, null when no pixel is counted.
nlohmann::json ssim_json(const std::vector<float>& map, int width, int height, const float* mask) {
    const double ssim = ssim_mean(map, width, height, mask);
    return std::isfinite(ssim) ? nlohmann::json(ssim) : nlohmann::json(nullptr);
}

void add_hdr_json(nlohmann::json& j, const PairMaps& maps, const float* mask) {
    if (!maps.relative_se.empty()) {
        j["relmse"] = mean_per_channel(maps.relative_se, mask);
        j["log_rmse"] = std::sqrt(mean_per_channel(maps.log_se, mask));
        j["ssim_tonemapped"] = ssim_json(maps.ssim_tonemapped, maps.width, maps.height, mask);
    }
    if (!maps.hdrflip.empty()) {
        const FlipStats f = flip_stats(maps.hdrflip, mask);
        j["hdrflip_mean"] = f.mean, j["hdrflip_max"] = f.max;
        j["hdrflip_start_exposure"] = maps.hdrflip_range.start;
        j["hdrflip_stop_exposure"] = maps.hdrflip_range.stop;
        j["hdrflip_exposures"] = maps.hdrflip_range.count;
    }
}

} // namespace

MetricSet parse_metric_set(const std::string& list) {
    if (list == "default" || list.empty()) return {};
    MetricSet s{false, false, false, false, false};
    std::stringstream in(list);
    for (std::string item; std::getline(in, item, ',');)
        if (!add_family(s, item))
            throw InputError("", "--metric", "unknown metric '" + item +
                                                 "' (default, all, basic, ssim, flip, shift, hdr, hdrflip)");
    return s;
}

nlohmann::json metric_encodings(const MetricSet& which) {
    nlohmann::json e = {{"basic", "linear RGB, unclamped"},
                        {"ssim_flip", "clamped to [0, 1] and sRGB-encoded (LDR-FLIP's and SSIM's definition)"}};
    if (which.hdr)
        e["hdr"] = "relmse, log_rmse: linear RGB, unclamped (log_rmse: negative values as 0); ssim_tonemapped: "
                   "Reinhard v / (1 + v) per channel, then sRGB-encoded";
    if (which.hdrflip)
        e["hdrflip"] = "linear RGB, unclamped, exposed by 2^c for each exposure c, ACES fit tone map, clamped "
                       "to [0, 1] (HDR-FLIP's definition)";
    return e;
}

PairMaps compute_maps(const Image& reference, const Image& test, const Image& reference_display,
                      const Image& test_display, const MetricOptions& o) {
    PairMaps m;
    m.width = reference.width;
    m.height = reference.height;
    if (o.which.ssim) m.ssim = ssim_map(reference_display, test_display);
    if (o.which.flip) m.flip = flip_error_map(reference_display, test_display, o.ppd);
    if (o.which.shift) m.shift = shift_tolerant_error(reference, test, o.shift_radius);
    add_hdr_maps(m, reference, test, o);
    return m;
}

nlohmann::json pair_metrics_json(const Metrics& basic, const PairMaps& maps, const MetricOptions& o,
                                 const float* mask) {
    nlohmann::json j = to_json(basic);
    if (!maps.ssim.empty()) j["ssim"] = ssim_json(maps.ssim, maps.width, maps.height, mask);
    if (!maps.flip.empty()) {
        const FlipStats f = flip_stats(maps.flip, mask);
        j["flip_mean"] = f.mean, j["flip_weighted_median"] = f.weighted_median;
        j["flip_q1"] = f.q1, j["flip_q3"] = f.q3, j["flip_min"] = f.min, j["flip_max"] = f.max;
    }
    if (!maps.shift.empty()) {
        const ShiftStats s = shift_stats(maps.shift, o.shift_radius, float(basic.threshold), mask);
        j["shift_radius"] = s.radius, j["shift_mean"] = s.mean, j["shift_max"] = s.max;
        j["shift_percent_over"] = s.percent_over;
    }
    add_hdr_json(j, maps, mask);
    return j;
}

} // namespace rt
