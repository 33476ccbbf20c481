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

// What one mirror object reflects: a cube map looked up with `filter` and scaled by `intensity`; no cube
// (null) reflects the scene's background colour, as a truth ray escaping into no environment does.
struct MirrorCube {
    const CubeMap* cube = nullptr;
    float intensity = 1.0f;             // radiance scale, linear
    Filter filter = Filter::bilinear;   // level 0 (lod 0) for bilinear and nearest
};

// One entry per object id (Scene::object_names), every one reflecting the scene's environment (15.3). A
// reflection-map pass (15.5.1) replaces the entries of mirrors that should see a probe's cube instead; the
// vector must outlive the hooks made from it.
std::vector<MirrorCube> environment_mirror_cubes(const Scene& scene);

// The environment's radiance along world-space `direction` (need not be unit): intensity * lookup, or the
// background colour without a cube.
glm::vec3 environment_radiance(const MirrorCube& source, glm::vec3 background, glm::vec3 direction);

// reflect(-v, n) for a point seen from `eye`: v the unit direction from `position` to the eye, n the unit
// (viewer-facing) normal. Unit length whenever n is; a point at the eye (no v) reflects along n.
glm::vec3 mirror_direction(glm::vec3 position, glm::vec3 normal, glm::vec3 eye);

// FragmentHooks::radiance for mirrors seen from `eye`: a fragment whose material is a mirror gets
// reflectance * environment_radiance(cubes[object id], reflect(-v, n)) (the scene's environment for an id
// beyond `cubes`); others keep their shaded colour.
// `scene` and `cubes` must outlive the hook.
std::function<glm::vec3(const Fragment&, glm::vec3)> mirror_hook(const Scene& scene, const std::vector<MirrorCube>& cubes,
                                                                 glm::vec3 eye);

// Fills every pixel of `image` that no triangle covers (AOV object_id -1) with the scene environment's
// radiance along that pixel's primary ray (core/camera_rays.h, through the inverse of view.view_projection:
// the truth's primary ray direction, bit for bit, for the main camera). Alpha stays 0. No-op without an
// environment.
void draw_environment_background(const Scene& scene, const View& view, Image& image);

} // namespace rt::raster
