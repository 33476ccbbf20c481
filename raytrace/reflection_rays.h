// The ground truth of environment-mapped mirrors (15.3) and of reflection maps (15.5.1): at a mirror hit, the
// reflected ray reflect(d, n) is traced into the scene (rtcIntersect1), recursively through mirrors, beside
// raster/environment_map.cpp.
//
// Depth: a path has at most scene.truth.max_depth segments, the primary ray included (max_depth 1: primary rays
// only). A mirror reached by the last allowed segment returns black: the light of the paths cut off is missing,
// which bounds the error by reflectance^max_depth times the brightest radiance.
// Origin offset: as shadow rays (shadow_rays.h), the hit point moves along the geometric normal, by
// shadow_ray_offset(p), to the side the reflected ray leaves on.
// Secondary hits on ordinary surfaces are lit as primary hits are, by direct_light() (shade_hits.h: shadow and
// projector rays as the plan calls for them) seen from the mirror point, with lod 0 for their textures
// (reflected rays carry no differentials).
// Escaped rays read the environment with its filter at lod 0, as the raster does, or the background colour.
#pragma once

#include "core/scene.h"
#include "core/shading.h"
#include "raytrace/embree_scene.h"
#include "raytrace/shade_hits.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace rt {

// What the rays traced for one pixel cost.
struct ReflectionTally {
    std::uint64_t rays = 0;         // reflected rays traced
    std::uint64_t shadow_rays = 0;  // shadow rays cast at secondary hits
    std::uint64_t projector_rays = 0;  // projector visibility rays cast at secondary hits (15.4)
};

// The radiance a mirror at `p` (hit by `hit`, on a ray of direction `d`, the path's `depth`-th segment, 1 for
// a primary ray) sends back along -d: reflectance times the radiance arriving along mirror_reflect(d, n)
// (core/shading.h).
// `visibility` is scratch space for secondary shading, one float per light.
glm::vec3 mirror_radiance(const TruthContext& context, const RayHit& hit, const SurfacePoint& p, glm::vec3 d, int depth,
                          std::vector<float>& visibility, ReflectionTally& tally);

} // namespace rt
