#include "raytrace/reflection_rays.h"

#include "raytrace/shadow_rays.h"

#include <glm/geometric.hpp>

#include <limits>

namespace rt {

namespace {

bool is_mirror(const Scene& scene, const SurfaceHit& h) {
    return scene.materials[std::size_t(h.point.material)].mirror;
}

// The hits of one batch of reflected rays, sorted into ordinary surfaces and mirrors; `*_of` give the index of
// the mirror each came from.
struct ReflectedHits {
    std::vector<SurfaceHit> ordinary, mirrors;
    std::vector<std::size_t> ordinary_of, mirror_of;
};

// Traces the reflected ray of mirror hit `h` (the path's depth-th segment): the environment's radiance goes to
// `arriving` when it escapes, else its hit joins `next`.
void trace_reflected(const TruthContext& context, const SurfaceHit& h, std::size_t i, glm::vec3& arriving,
                     ReflectedHits& next) {
    constexpr float inf = std::numeric_limits<float>::infinity();
    glm::vec3 r = mirror_reflect(glm::normalize(h.ray.direction), h.point.normal);
    glm::vec3 origin = offset_origin(h.point.position, h.geometric_normal, r);
    RayHit hit = intersect1(context.embree, origin, r, 0.0f, inf);
    if (!hit.hit()) {
        arriving = environment_radiance(context.scene, r);
        return;
    }
    SurfaceHit s = surface_hit(context.scene, TracedRay{origin, r, 0.0f, inf}, hit, nullptr, true);
    bool mirror = is_mirror(context.scene, s);
    (mirror ? next.mirrors : next.ordinary).push_back(s);
    (mirror ? next.mirror_of : next.ordinary_of).push_back(i);
}

} // namespace

void mirror_radiance(const TruthContext& context, std::span<const SurfaceHit> mirrors, int depth,
                     std::vector<glm::vec3>& out, EvaluatorTally& tally, std::vector<DirectLight>* seen) {
    out.assign(mirrors.size(), glm::vec3(0.0f));
    if (seen) seen->assign(mirrors.size(), DirectLight{});
    if (depth >= context.scene.truth.max_depth || mirrors.empty()) return;  // the paths may not go on: black
    std::vector<glm::vec3> arriving(mirrors.size(), glm::vec3(0.0f));
    ReflectedHits next;
    for (std::size_t i = 0; i < mirrors.size(); ++i) trace_reflected(context, mirrors[i], i, arriving[i], next);
    tally.reflection_rays += mirrors.size();
    LightScratch scratch;
    std::vector<DirectLight> lit;
    EvaluatorTally secondary;
    direct_light(context, next.ordinary, scratch, lit, secondary);  // lit as primary hits are
    for (std::size_t k = 0; k < lit.size(); ++k) arriving[next.ordinary_of[k]] = lit[k].radiance;
    if (seen)
        for (std::size_t k = 0; k < lit.size(); ++k) (*seen)[next.ordinary_of[k]] = lit[k];
    std::vector<glm::vec3> mirrored;
    std::vector<DirectLight> seen_further;
    mirror_radiance(context, next.mirrors, depth + 1, mirrored, secondary, seen ? &seen_further : nullptr);
    for (std::size_t k = 0; k < mirrored.size(); ++k) arriving[next.mirror_of[k]] = mirrored[k];
    if (seen)
        for (std::size_t k = 0; k < seen_further.size(); ++k) (*seen)[next.mirror_of[k]] = seen_further[k];
    tally.reflection_rays += secondary.reflection_rays;
    tally.shadow_rays += secondary.shadow_rays;
    tally.projector_rays += secondary.projector_rays;
    for (std::size_t i = 0; i < mirrors.size(); ++i)
        out[i] = context.scene.materials[std::size_t(mirrors[i].point.material)].reflectance * arriving[i];
}

} // namespace rt
