#include "app/decomposed_error.h"

namespace rt {

using nlohmann::json;

namespace {

// a - b per decomposed metric (null where either is null).
json difference(const json& a, const json& b) {
    json out = json::object();
    for (auto& [name, value] : a.items())
        out[name] = value.is_number() && b[name].is_number() ? json(value.get<double>() - b[name].get<double>())
                                                             : json(nullptr);
    return out;
}

} // namespace

const std::vector<std::string>& decomposed_metrics() {
    static const std::vector<std::string> names = {"mae", "mse", "rmse", "percent_over", "flip_mean", "dssim"};
    return names;
}

json decomposed(const json& metrics) {
    json out = json::object();
    for (const std::string& name : decomposed_metrics()) {
        if (name == "mse") {
            out[name] = metrics["rmse"].get<double>() * metrics["rmse"].get<double>();
        } else if (name == "dssim") {
            out[name] = metrics.contains("ssim") && metrics["ssim"].is_number() ? json(1.0 - metrics["ssim"].get<double>())
                                                                               : json(nullptr);
        } else {
            out[name] = metrics.contains(name) && metrics[name].is_number() ? metrics[name] : json(nullptr);
        }
    }
    return out;
}

json decomposed_all_and_masks(const json& m) {
    json masks = json::object();
    for (auto& [name, value] : m["masks"].items()) masks[name] = decomposed(value);
    return {{"all", decomposed(m["all"])}, {"masks", masks}};
}

json difference_all_and_masks(const json& a, const json& b) {
    json masks = json::object();
    for (auto& [name, value] : a["masks"].items()) masks[name] = difference(value, b["masks"][name]);
    return {{"all", difference(a["all"], b["all"])}, {"masks", masks}};
}

} // namespace rt
