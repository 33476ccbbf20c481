// Reflection mapping (section 15.5.1, Figure 15.9): for each mirror object, the scene is rendered into a cube
// map from a probe point (default: the centre of the object's world bounds) with six square 90-degree views,
// the mirror itself left out; the mirror's fragments then look that cube map up along B(v) = reflect(-v, n)
// (eq. 14.1) as 15.3 looks up an environment. The map is right for the probe only: a mirror point away from the
// probe sees its surroundings from somewhere else, and objects near the mirror appear in the wrong place
// (Figure 15.9). box_projected (ReflectionParams) corrects the parallax for surfaces on a box proxy.
//
// Faces follow core/cubemap.h (GL's order +x, -x, +y, -y, +z, -z and table 8.19's orientation): the face
// rendered for direction d is stored so that cube_coord(d) / sample_cube read back what that view saw.
// Faces are shaded exactly as the main pass (same EffectEvaluators: textures, shadow-map visibility, other mirrors'
// direct lookup), with the probe as the eye. Pixels no surface covers show the environment along the face
// pixel's direction when the scene has one, else the background colour (render_view's
// draw_environment_background). Radiance is linear RGB.
#pragma once

#include "core/cubemap.h"
#include "core/evaluators.h"
#include "core/image.h"
#include "core/scene.h"
#include "raster/fragment.h"
#include "raster/view.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace rt::raster {

// Face `face` (0..5, GL order) of a cube seen from `probe`: square, 90 degrees, clip planes [near, far] along the
// face's axis, GL's up vectors. Its image rows run bottom-up in cube-map t (render_reflection_maps flips them); the mirror
// `hidden_object` is not drawn.
View cube_face_view(glm::vec3 probe, int face, int size, float near, float far, int hidden_object);

// The cube map of one mirror object and how to look it up.
struct ReflectionProbe {
    int object = -1;                   // object_id of the mirror
    glm::vec3 centre{0.0f};            // the viewpoint the six faces were rendered from, world space
    glm::vec3 proxy_min{0.0f}, proxy_max{0.0f};  // box_projected's proxy, world space
    CubeMap cube;                      // what the probe saw (radiance), level 0 alone, cube_size
};

struct ReflectionMaps {
    std::vector<ReflectionProbe> probes;  // one per mirror object that sees other geometry, in object order
    std::uint64_t passes = 0;             // cube faces rendered (6 per probe)

    const ReflectionProbe* probe_of(int object) const;  // nullptr when the object has no map
};

// Object ids of the scene's mirrors (objects with a mesh whose material has `mirror`), ascending.
std::vector<int> mirror_objects(const Scene& scene);

// Whether mirror `object` needs a map: some other object has triangles. A mirror alone in an environment looks
// the environment up directly (15.3) with no passes.
bool sees_other_geometry(const Scene& scene, int object);

// The main pass's evaluators without reflection maps as seen from `eye` (shadow maps, other mirrors' direct
// environment lookup, raster/environment_map.h).
using EvaluatorsFrom = std::function<EffectEvaluators(glm::vec3 eye)>;

// Renders one map per mirror that needs one (6 colour passes each, shaded as render_view would with
// evaluators_from(probe), all probes' faces as one parallel job, pipeline.h render_views;
// mirrors seen in a map show their direct lookup, no inter-reflection). An empty evaluators_from shades
// without evaluators. The faces are written into the memory of `spare` (blocks of a previous render's faces,
// release_cube_memory; any sizes, taken from the back) as far as it goes, else into new memory; the texels are
// the same either way, since every texel of every face is written.
ReflectionMaps render_reflection_maps(const Scene& scene, const EvaluatorsFrom& evaluators_from,
                                      std::vector<std::vector<glm::vec4>> spare = {});

// The memory of the maps' cube faces, for the next render_reflection_maps' `spare` (the maps are left without
// texels).
std::vector<std::vector<glm::vec4>> release_cube_memory(ReflectionMaps& maps);

// EffectEvaluators::radiance of the main pass with reflection maps (15.5.1): a mirror fragment whose object has
// a probe in `maps` gets reflection_radiance seen from scene.camera.eye, other mirrors their environment lookup
// (environment_map.h, as `environment` says). `scene` and `maps` must outlive the evaluator.
BatchEvaluator<RadianceOut> reflection_map_evaluator(const Scene& scene, const ReflectionMaps& maps,
                                                     Evaluator environment);

// What a mirror point (material `m`, object `object`) seen from `eye` reflects with the maps: reflection_radiance
// with its object's probe, or the environment lookup (15.3, as `environment` says) when it has none. The main
// pass's mirror fragments get this from reflection_map_evaluator.
glm::vec3 mapped_mirror_radiance(const Scene& scene, const ReflectionMaps& maps, const Material& m, int object,
                                 glm::vec3 position, glm::vec3 normal, glm::vec3 eye, Evaluator environment);

// The maps lent to another renderer (core/evaluators.h): mapped_mirror_radiance for each point of a batch, so
// that the truth's mirrors carry the cube map's error alone (attribution). `scene` must outlive the evaluator.
MirrorRadiance reflection_map_point_evaluator(const Scene& scene, ReflectionMaps maps, Evaluator environment);

// The world direction to look the probe's cube map up along, for a mirror point at `position` whose reflected
// direction is `r` (unit): r itself (single_viewpoint, the chapter's), or for box_projected the direction from
// the probe to where the ray position + t r (t > 0) leaves the proxy box (r when the point is outside the box).
glm::vec3 reflection_lookup_direction(const ReflectionProbe& probe, ReflectionMode mode, glm::vec3 position,
                                      glm::vec3 r);

// Radiance a mirror fragment seen from `eye` reflects: reflectance * cube(lookup direction of reflect(-v, n)),
// bilinear at level 0 (one sample per pixel, as the truth's one reflected ray).
glm::vec3 reflection_radiance(const ReflectionProbe& probe, const ReflectionParams& params, const Material& material,
                              glm::vec3 position, glm::vec3 normal, glm::vec3 eye);

// The map as an image a reader can look at: the six faces side by side in GL order (+x, -x, +y, -y, +z, -z),
// each in cube-map orientation (t = 0 the top row), linear RGB, alpha 1. Faces larger than max_face_size are
// subsampled to fit. Written into the memory of `recycled` (a previous render's such image) when it has this
// size; the pixels are the same.
inline constexpr int reflection_map_image_face_size = 512;  // the default max_face_size
Image reflection_map_image(const ReflectionProbe& probe, int max_face_size = reflection_map_image_face_size,
                           Image recycled = {});

} // namespace rt::raster
