// Environment mapping (section 15.3) on the raster side: the environment as the background of a view, and the
// chapter's mirror shader  color = reflectance * textureCube(env, reflect(-v, n))  as the mirror radiance evaluator (fragment.h).
// The ray-traced truth of both is raytrace/reflection_rays.cpp.
#pragma once

#include "core/cubemap.h"
#include "core/image.h"
#include "core/scene.h"
#include "raster/fragment.h"
#include "raster/view.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace rt::raster {

// reflect(-v, n) for a point seen from `eye`: v the unit direction from `position` to the eye, n the unit
// (viewer-facing) normal. Unit length whenever n is; a point at the eye (no v) reflects along n.
glm::vec3 mirror_direction(glm::vec3 position, glm::vec3 normal, glm::vec3 eye);

// The radiance a mirror of material m at (position, unit viewer-facing normal) seen from `eye` reflects:
// reflectance * environment_radiance(scene, reflect(-v, n), lookup) (core/shading.h; lookup approx: the cube
// map, exact: the environment's source image).
glm::vec3 environment_mirror_radiance(const Scene& scene, const Material& m, glm::vec3 position, glm::vec3 normal,
                                      glm::vec3 eye, Evaluator lookup);

// EffectEvaluators::radiance for mirrors seen from `eye` (15.3): every fragment whose material is a mirror gets
// environment_mirror_radiance; others are left to shade(). Mirrors with a reflection map read it instead
// (raster/reflection_map.h reflection_map_evaluator). `scene` must outlive the evaluator.
BatchEvaluator<RadianceOut> environment_mirror_evaluator(const Scene& scene, glm::vec3 eye, Evaluator lookup);

// Fills every pixel of `image` that no triangle covers (AOV object_id -1; alpha 0 in an image without AOVs) with the scene environment's
// radiance along that pixel's primary ray (core/camera_rays.h, through the inverse of view.view_projection:
// the truth's primary ray direction, bit for bit, for the main camera), looked up as `lookup` says. Alpha stays
// 0. No-op without an environment.
void draw_environment_background(const Scene& scene, const View& view, Image& image, Evaluator lookup);

// What draw_environment_background writes at pixel (x, y) (y = 0 the top row) of a width x height image whose
// view has `inverse_view_projection` (glm::inverse of the double view_projection), linear RGB. The scene must
// have an environment.
glm::vec3 environment_background(const Scene& scene, const glm::dmat4& inverse_view_projection, int x, int y,
                                 int width, int height, Evaluator lookup);

} // namespace rt::raster
