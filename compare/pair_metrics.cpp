#include "compare/pair_metrics.h"

#include "compare/shift_tolerant.h"
#include "compare/ssim.h"
#include "core/error.h"

#include <cmath>
#include <sstream>

namespace rt {

MetricSet parse_metric_set(const std::string& list) {
    if (list == "all" || list.empty()) return {};
    MetricSet s{false, false, false};
    std::stringstream in(list);
    for (std::string item; std::getline(in, item, ',');) {
        if (item == "ssim") s.ssim = true;
        else if (item == "flip") s.flip = true;
        else if (item == "shift") s.shift = true;
        else if (item == "all") s = MetricSet{};
        else if (item != "basic")
            throw InputError("", "--metric", "unknown metric '" + item + "' (all, basic, ssim, flip, shift)");
    }
    return s;
}

PairMaps compute_maps(const Image& reference, const Image& test, const Image& reference_display,
                      const Image& test_display, const MetricOptions& o) {
    PairMaps m;
    m.width = reference.width;
    m.height = reference.height;
    if (o.which.ssim) m.ssim = ssim_map(reference_display, test_display);
    if (o.which.flip) m.flip = flip_error_map(reference_display, test_display, o.ppd);
    if (o.which.shift) m.shift = shift_tolerant_error(reference, test, o.shift_radius);
    return m;
}

nlohmann::json pair_metrics_json(const Metrics& basic, const PairMaps& maps, const MetricOptions& o,
                                 const float* mask) {
    nlohmann::json j = to_json(basic);
    if (!maps.ssim.empty()) {
        const double ssim = ssim_mean(maps.ssim, maps.width, maps.height, mask);
        j["ssim"] = std::isfinite(ssim) ? nlohmann::json(ssim) : nlohmann::json(nullptr);  // null: no pixel counted
    }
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
    return j;
}

} // namespace rt
