#include "app/sweep/truth_config.h"

#include "core/effects.h"

#include <sstream>

namespace rt {

namespace {

std::vector<std::string> split(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream s(path);
    for (std::string part; std::getline(s, part, '.');) parts.push_back(part);
    return parts;
}

// Top-level sections that never reach the truth renderer.
bool raster_or_compare(const std::string& first) { return first == "raster" || first == "compare"; }

// Does `pattern` (with '*') match the start of `parts`?
bool pattern_covers(const std::vector<std::string>& pattern, const std::vector<std::string>& parts) {
    if (parts.size() < pattern.size()) return false;
    for (std::size_t i = 0; i < pattern.size(); ++i)
        if (pattern[i] != "*" && pattern[i] != parts[i]) return false;
    return true;
}

// Removes every key matched by `pattern[depth..]` from `node`.
void erase_pattern(nlohmann::json& node, const std::vector<std::string>& pattern, std::size_t depth) {
    if (depth >= pattern.size() || !node.is_structured()) return;
    const std::string& seg = pattern[depth];
    bool last = depth + 1 == pattern.size();
    if (node.is_object() && seg != "*") {
        if (!node.contains(seg)) return;
        if (last) node.erase(seg);
        else erase_pattern(node[seg], pattern, depth + 1);
        return;
    }
    if (last && node.is_object()) node = nlohmann::json::object();
    if (last && node.is_array()) node = nlohmann::json::array();
    if (last) return;
    for (auto& child : node) erase_pattern(child, pattern, depth + 1);
}

} // namespace

const std::vector<std::string>& raster_only_keys() {
    // Each effect's own (core/effects.h EffectInfo::raster_only_keys: a shadow map's size, a projector's divide,
    // the baked normal map, the reflection maps, the environment's cube), then effects.<name>.evaluator, which
    // chooses the raster's evaluators: the reference truth's are always exact.
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const EffectInfo& e : effect_table)
            for (std::string_view key : e.raster_only_keys)
                if (!key.empty()) k.emplace_back(key);
        k.emplace_back("effects");
        return k;
    }();
    return keys;
}

bool affects_truth(const std::string& key_path) {
    std::vector<std::string> parts = split(key_path);
    if (parts.empty() || raster_or_compare(parts[0])) return false;
    for (const std::string& pattern : raster_only_keys())
        if (pattern_covers(split(pattern), parts)) return false;
    return true;
}

// With truth.texture_filter = reference the truth takes a texture's mean over the footprint, whatever filter the
// material names (15.1), so one truth serves every filter of a sweep.
bool truth_ignores_material_filters(const nlohmann::json& resolved) {
    return resolved.is_object() && resolved.contains("truth") && resolved["truth"].is_object() &&
           resolved["truth"].value("texture_filter", "") == "reference";
}

std::string truth_config_key(const nlohmann::json& resolved) {
    nlohmann::json doc = resolved;
    if (doc.is_object()) {
        doc.erase("raster");
        doc.erase("compare");
    }
    for (const std::string& pattern : raster_only_keys()) erase_pattern(doc, split(pattern), 0);
    if (truth_ignores_material_filters(resolved)) erase_pattern(doc, split("materials.*.filter"), 0);
    return doc.dump();
}

} // namespace rt
