// Renders with an evaluator chosen per effect (DESIGN.md: either renderer may use either evaluator of an
// effect). This is where one renderer lends the other an evaluator (core/evaluators.h), so that raster/ and
// raytrace/ never reach into each other:
//   - the raster with an effect exact is the hybrid renderer engines ship (ray-traced shadows or reflections in
//     a rasterized frame): the raster's pass of that effect is replaced by the truth's rays;
//   - the truth with an effect approximate isolates that approximation's error (attribution, app/attribution.h).
// Only effects marked mixable in the effect table (core/effects.h) can be switched; asking for another throws
// InputError naming effects.<name>.evaluator.
#pragma once

#include "core/effect_kind.h"
#include "core/effect_plan.h"
#include "core/scene.h"

#include <string>

namespace rt {

// The raster's default (every effect approx) and the truth's (every effect exact).
inline EvaluatorChoice raster_default_evaluators() { return EvaluatorChoice::all(Evaluator::approx); }
inline EvaluatorChoice truth_default_evaluators() { return EvaluatorChoice::all(Evaluator::exact); }

// The raster with `choice`, any combination of the mixable effects' evaluators:
//   - an exact shadow (15.5.2) traces shadow rays from its fragments: pass "shadow_bvh_build" and no "shadow";
//     counter rays.shadow, no passes.shadow;
//   - an exact reflection (15.5.1) gets its mirror fragments' radiance from the truth's reflection rays
//     (raytrace/reflection_ray_evaluator.h): pass "reflection_bvh_build" and no "reflection", no
//     passes.reflection, no reflection_map side image; counter rays.reflection. The reflected hits' shadows are
//     the frame's choice: shadow rays (added to rays.shadow) when shadow is exact, else the raster's shadow maps
//     (pass "reflection_shadow_maps", added to passes.shadow). Their projector light is the frame's choice too:
//     projector rays (added to rays.projector) when the projector is exact, else the raster's lookup (added to
//     fragments.projector);
//   - an exact projector (15.4) gives every fragment (main pass and cube faces) the truth's exact mapping and a
//     visibility ray (raytrace/projector_ray_evaluator.h): pass "projector_bvh_build", counter rays.projector,
//     no fragments.projector;
//   - an exact environment (15.3) is looked up in the scene's source image (the lat-long panorama, or the strip's
//     own faces) instead of the cube map, in the background, the mirrors that see only it, the cube faces and
//     the reflected rays that escape (core/shading.h environment_radiance); nothing is built, no counter.
// With every effect approx it is render_raster(), bit for bit.
RenderResult render_raster_with(const Scene& scene, const EffectPlan& plan, const EvaluatorChoice& choice);

// The truth with `choice`, likewise:
//   - an approximate shadow looks its hits up in the raster's shadow maps: pass "shadow", counter
//     passes.shadow; no "shadow_rays", no rays.shadow;
//   - an approximate reflection looks its mirror hits up in the raster's cube maps (single viewpoint or box
//     projected as the scene says; raster/reflection_map.h): pass "reflection", counter passes.reflection; no
//     "reflection_rays", no rays.reflection. The faces are shaded with the frame's choice for shadows (the
//     raster's maps, added to passes.shadow, or shadow rays, added to rays.shadow). The masks of what mirrors
//     show are still traced (raytrace.h LentToTruth: "mirror_mask_rays", rays.mirror_masks). The faces' projector
//     light is the frame's choice: projector rays (pass "projector_bvh_build", added to rays.projector) when
//     exact, else the raster's varying;
//   - an approximate projector lights every hit (primary and reflected) with the raster's projective lookup
//     (raster/projector.h projector_point_evaluator): counter fragments.projector (hits x projectors), no
//     "projector_rays", no rays.projector; the projector masks are still traced (LentToTruth:
//     "projector_mask_rays", rays.projector_masks);
//   - an approximate environment is looked up in the cube map where primary and reflected rays escape, and in
//     the lent cube faces.
// With every effect exact it is render_truth().
RenderResult render_truth_with(const Scene& scene, const EffectPlan& plan, const EvaluatorChoice& choice);

// The evaluator of every effect in the plan, {"shadow": "exact", ...}, for report.json.
nlohmann::json evaluators_json(const EffectPlan& plan, const EvaluatorChoice& choice);

// Throws InputError (effects.<name>.evaluator) when `choice` has an effect exact that `renderer` (e.g. "gl")
// cannot lend itself.
void require_all_approx(const Scene& scene, const EvaluatorChoice& choice, const std::string& renderer);

} // namespace rt
