// Environment mapping (section 15.3) on the raster side: the environment as the background of a view, and the
// chapter's mirror shader  color = reflectance * textureCube(env, reflect(-v, n))  as a FragmentHooks::radiance.
// The ray-traced truth of both is raytrace/reflection_rays.cpp.
#pragma once

#include "core/cubemap.h"
#include "core/image.h"
#include "core/scene.h"
#include "raster/fragment.h"
#include "raster/view.h"

#include <glm/vec3.hpp>

#include <functional>
#include <vector>

namespace rt::raster {

// reflect(-v, n) for a point seen from `eye`: v the unit direction from `position` to the eye, n the unit
// (viewer-facing) normal. Unit length whenever n is; a point at the eye (no v) reflects along n.
glm::vec3 mirror_direction(glm::vec3 position, glm::vec3 normal, glm::vec3 eye);

// FragmentHooks::radiance for mirrors seen from `eye`: a fragment whose material is a mirror gets
// reflectance * environment_radiance(scene, reflect(-v, n)) (core/shading.h); others keep their shaded colour.
// Mirrors with a reflection map read it instead (raster/reflection_map.h, wrapped around this hook in
// raster.cpp). `scene` must outlive the hook.
std::function<glm::vec3(const Fragment&, glm::vec3)> mirror_hook(const Scene& scene, glm::vec3 eye);

// Fills every pixel of `image` that no triangle covers (AOV object_id -1) with the scene environment's
// radiance along that pixel's primary ray (core/camera_rays.h, through the inverse of view.view_projection:
// the truth's primary ray direction, bit for bit, for the main camera). Alpha stays 0. No-op without an
// environment.
void draw_environment_background(const Scene& scene, const View& view, Image& image);

} // namespace rt::raster
