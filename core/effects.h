// The effect table: chapter 15's effects, one row each. Everything that lists effects (the plan's names, the
// masks a comparison measures, the passes and counters that prove the plan, report prose) derives from it, so
// adding an effect means adding a row here rather than editing parallel lists.
//
// Each effect has two evaluators: the real-time approximation (`approx`, the rasterizer's default) and what
// it stands in for (`exact`, the truth's default). Scene key `effects.<name>.evaluator` chooses one per
// renderer; mixing them isolates one technique's share of the error (attribution) and gives the hybrid
// renderers engines ship (ray-traced shadows in a rasterized frame).
#pragma once

#include "core/effect_kind.h"
#include "core/effect_plan.h"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rt {

struct EffectInfo {
    Effect effect;
    std::string_view name;                   // "shadow": plan entry, key prefix effects.<name>.
    std::string_view section;                // the chapter's section, "15.5.2"
    std::string_view approx;                 // the approximation, as the raster evaluates it
    std::string_view exact;                  // what it stands in for, as the truth evaluates it
    std::array<std::string_view, 2> masks;   // truth mask AOVs ("mask" channel, 0/1) it defines; "" = none
    std::string_view raster_pass;            // its pass in the raster's timings; "" = none of its own
    std::string_view truth_pass;             // its pass in the truth's timings; "" = none of its own
    std::string_view raster_counter;         // the counter that proves the raster did it; "" = none
    std::string_view truth_counter;          // the counter that proves the truth did it; "" = none
    bool mixable = false;                    // both evaluators exist in both renderers (core/evaluators.h):
                                             // effects.<name>.evaluator may be exact in the raster, and
                                             // attribution (app/attribution.h) gives this effect its variants
    std::array<std::string_view, 2> mirror_masks;  // the same masks for what mirrors show (the surface a mirror
                                                   // pixel's reflected path reaches), when the plan also has
                                                   // reflection; "" = none
    std::array<std::string_view, 2> raster_only_keys;  // scene keys (patterns, * = any index) only its
                                                       // approximation reads: a sweep over them reuses one truth
                                                       // (app/sweep/truth_config.h); "" = none
};

// In the chapter's order, which is also the order of EffectPlan::names().
inline constexpr std::array<EffectInfo, effect_count> effect_table = {{
    // Lent either way, the footprint alone (counter "texture.footprints" in the renderer that borrows it, the points
    // it was asked for): the raster's 2x2-quad uv differences at the truth's primary hits (not at reflected hits,
    // which keep their ray differentials), the truth's ray differentials at the raster's fragments of the main pass
    // (not in the cube faces of 15.5.1, which keep the raster's LOD). A normal map's lookup keeps its renderer's own.
    {Effect::texture, "texture", "15.1",
     "interpolated uv varyings, texture2D at the LOD of uv differences over the 2x2 quad",
     "the texture at the exact hit, footprint from the primary ray's differentials at the pixel centre "
     "(its mean over the footprint with truth.texture_filter = reference)",
     {"texture_minified", "texture_magnified"}, "", "", "", "", true, {"", ""}, {"", ""}},
    {Effect::normal_map, "normal_map", "15.2",
     "normal map n = 2 rgb - 1 on the coarse surface (in the truth: the coarse rectangle and its baked map traced)",
     "the fine geometry the map was baked from (in the raster: the exact gradient of h at the fragment's uv on the "
     "coarse rectangle, counter normal_map.exact_normals)",
     {"normal_mapped", ""}, "normal_map_bake", "fine_mesh", "normal_map.baked_texels", "triangles.fine_mesh", true,
     {"", ""}, {"objects.*.normal_map", ""}},
    {Effect::environment, "environment", "15.3",
     "textureCube(env, reflect(-v, n)): the cube map (environment.size texels a face) at level 0 with its filter",
     "the image the scene names, bilinear at its own resolution, along the direction: a lat-long panorama read "
     "directly (core/shading.h environment_radiance); for six faces the cube itself, so then only the filter "
     "differs",
     {"", ""}, "", "", "", "", true, {"", ""}, {"environment.size", "environment.filter"}},
    {Effect::projector, "projector", "15.4", "P_s M_s x as a vec4 varying, divided by w per fragment",
     "the exact mapping at the hit, with a visibility ray", {"projector_lit", "projector_occluded"}, "",
     "projector_rays", "fragments.projector", "rays.projector", true,
     {"mirror_projector_lit", "mirror_projector_occluded"}, {"projectors.*.divide", "projectors.*.back_projection"}},
    {Effect::reflection, "reflection", "15.5.1", "a cube map rendered from the mirror's centre",
     "reflection rays from every surface point", {"mirror", ""}, "reflection", "reflection_rays",
     "passes.reflection", "rays.reflection", true, {"", ""}, {"reflection", ""}},
    {Effect::shadow, "shadow", "15.5.2", "a depth map from the light, compared with a tolerance",
     "shadow rays to the light", {"shadow", "shadow_boundary"}, "shadow", "shadow_rays", "passes.shadow",
     "rays.shadow", true, {"mirror_shadow", "mirror_shadow_boundary"}, {"lights.*.shadow", ""}},
}};

// Masks that belong to no effect: where the geometry itself differs (edges against the background).
inline constexpr std::array<std::string_view, 1> geometry_masks = {"silhouette"};

inline const EffectInfo& effect_info(Effect e) { return effect_table[std::size_t(e)]; }

// The row named `name`, or nullopt.
std::optional<Effect> effect_named(std::string_view name);

// Whether the plan calls for effect `e`.
bool in_plan(const EffectPlan& plan, Effect e);

// The names of the mixable effects, "shadow" or "shadow, reflection", for messages.
std::string mixable_effect_names();

// Every mask name a truth image may carry, effects' first (in table order, each effect's masks then its mirror
// masks), then geometry_masks.
std::span<const std::string_view> all_mask_names();

} // namespace rt
