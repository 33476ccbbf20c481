#include "core/effects.h"

#include <vector>

namespace rt {

std::optional<Effect> effect_named(std::string_view name) {
    for (const EffectInfo& e : effect_table)
        if (e.name == name) return e.effect;
    return std::nullopt;
}

bool in_plan(const EffectPlan& plan, Effect e) {
    switch (e) {
    case Effect::texture: return plan.texture;
    case Effect::normal_map: return plan.normal_map;
    case Effect::environment: return plan.environment;
    case Effect::projector: return plan.projector;
    case Effect::reflection: return plan.reflection;
    case Effect::shadow: return plan.shadow;
    }
    return false;
}

std::string mixable_effect_names() {
    std::string out;
    for (const EffectInfo& e : effect_table)
        if (e.mixable) out += (out.empty() ? "" : ", ") + std::string(e.name);
    return out;
}

std::span<const std::string_view> all_mask_names() {
    static const std::vector<std::string_view> names = [] {
        std::vector<std::string_view> out;
        for (const EffectInfo& e : effect_table)
            for (const auto& masks : {e.masks, e.mirror_masks})
                for (std::string_view m : masks)
                    if (!m.empty()) out.push_back(m);
        out.insert(out.end(), geometry_masks.begin(), geometry_masks.end());
        return out;
    }();
    return names;
}

} // namespace rt
