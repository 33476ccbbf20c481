#include "raytrace/reflection_rays.h"

#include "raytrace/hit.h"
#include "raytrace/shadow_rays.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace rt {

namespace {

// The radiance arriving at `origin` along unit `direction`, the path's `depth`-th segment.
glm::vec3 trace_reflected(const TruthContext& context, glm::vec3 origin, glm::vec3 direction, int depth,
                          std::vector<float>& visibility, ReflectionTally& tally) {
    constexpr float inf = std::numeric_limits<float>::infinity();
    RayHit hit = intersect1(context.embree, origin, direction, 0.0f, inf);
    ++tally.rays;
    if (!hit.hit()) return environment_radiance(context.scene, direction);
    TracedRay ray{origin, direction, 0.0f, inf};
    SurfacePoint p = surface_point(context.scene, ray, hit, nullptr);
    if (context.scene.materials[std::size_t(p.material)].mirror)
        return mirror_radiance(context, hit, p, direction, depth, visibility, tally);
    DirectLight d = direct_light(context, ray, hit, p, visibility);  // lit as a primary hit is
    tally.shadow_rays += d.shadow_rays;
    tally.projector_rays += d.projector_rays;
    return d.radiance;
}

} // namespace

glm::vec3 mirror_radiance(const TruthContext& context, const RayHit& hit, const SurfacePoint& p, glm::vec3 d, int depth,
                          std::vector<float>& visibility, ReflectionTally& tally) {
    if (depth >= context.scene.truth.max_depth) return glm::vec3(0.0f);  // the path may not go on: black
    glm::vec3 r = mirror_reflect(glm::normalize(d), p.normal);
    glm::vec3 ng(geometric_normal(hit_triangle(context.scene, hit)));
    glm::vec3 offset = shadow_ray_offset(p.position) * ng;
    glm::vec3 origin = p.position + (glm::dot(ng, r) >= 0.0f ? offset : -offset);
    const Material& m = context.scene.materials[std::size_t(p.material)];
    return m.reflectance * trace_reflected(context, origin, r, depth + 1, visibility, tally);
}

} // namespace rt
