#include "app/mirror_reach.h"

#include <algorithm>
#include <map>
#include <vector>

namespace rt {

namespace {

std::string reached_name(const Scene& scene, int id) {
    if (id < 0) return "environment";
    return std::size_t(id) < scene.object_names.size() ? scene.object_names[std::size_t(id)] : std::to_string(id);
}

// A 0/1 mask per reached object id over the mirror pixels.
std::map<int, std::vector<float>> masks_by_reached(const float* mirror, const float* reaches, std::size_t n) {
    std::map<int, std::vector<float>> out;
    for (std::size_t i = 0; i < n; ++i) {
        if (mirror[i] <= 0.5f) continue;
        std::vector<float>& m = out[int(reaches[i])];
        if (m.empty()) m.assign(n, 0.0f);
        m[i] = 1.0f;
    }
    return out;
}

} // namespace

nlohmann::json mirror_reach_json(const Scene& scene, const Comparison& c) {
    nlohmann::json out = nlohmann::json::array();
    auto side = c.truth.side_images.find("mirror_reaches");
    if (side == c.truth.side_images.end() || !c.truth.image.aovs.count("mirror")) return out;
    const Image& truth = c.truth.image;
    std::size_t n = std::size_t(truth.width) * std::size_t(truth.height);
    auto masks = masks_by_reached(truth.aovs.at("mirror").data.data(), side->second.aovs.at("object_id").data.data(), n);
    double total = 0.0;
    std::vector<std::pair<double, nlohmann::json>> rows;
    for (const auto& [id, mask] : masks) {
        Metrics m = compute_metrics(truth, c.raster.image, c.metric_options.threshold, mask.data());
        double squared = m.rmse * m.rmse * double(m.pixels - m.nonfinite);
        total += squared;
        rows.push_back({squared, {{"object", reached_name(scene, id)}, {"pixels", m.pixels}, {"rmse", m.rmse}}});
    }
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (auto& [squared, row] : rows) {
        row["share"] = total > 0.0 ? squared / total : 0.0;
        out.push_back(row);
    }
    return out;
}

} // namespace rt
