#include "raytrace/reflection_rays.h"

#include "raytrace/shadow_rays.h"

#include <glm/geometric.hpp>

#include <limits>
#include <memory>

namespace rt {

// The buffers of one segment's batch: what arrives at each mirror, its reflected rays' hits by kind, and how
// they are lit.
struct ReflectionScratch::Level {
    std::vector<TracedRay> rays;  // the batch's reflected rays
    std::vector<RayHit> hits;     // ... and their closest hits
    std::vector<glm::vec3> arriving;
    HitBuffer ordinary, mirrors;  // the batch's reflected rays' hits by kind, each with the mirror it came from
    LightScratch light;
    std::vector<DirectLight> lit;
    std::vector<glm::vec3> mirrored;         // what the mirrors among the hits send back (the next segment)
    std::vector<DirectLight> seen_further;   // ... and the masks of what they show
};

ReflectionScratch::ReflectionScratch() = default;
ReflectionScratch::~ReflectionScratch() = default;
ReflectionScratch::ReflectionScratch(ReflectionScratch&&) noexcept = default;
ReflectionScratch& ReflectionScratch::operator=(ReflectionScratch&&) noexcept = default;

namespace {

ReflectionScratch::Level& level_of(ReflectionScratch& scratch, int depth) {
    while (scratch.levels.size() < std::size_t(depth)) scratch.levels.push_back(std::make_unique<ReflectionScratch::Level>());
    return *scratch.levels[std::size_t(depth) - 1];
}

// The reflected ray of mirror hit `h`: reflect(d, n) from the hit point offset to the side it leaves on.
TracedRay reflected_ray(const SurfaceHit& h) {
    constexpr float inf = std::numeric_limits<float>::infinity();
    glm::vec3 r = mirror_reflect(glm::normalize(h.ray.direction), h.point.normal);
    return {offset_origin(h.point.position, h.geometric_normal, r), r, 0.0f, inf};
}

// Where the reflected ray `ray` of mirror i of the batch goes: the environment's radiance to `arriving` when it
// escapes, else its hit joins `level`'s ordinary hits or its mirrors.
void sort_reflected(const TruthContext& context, TriangleCache& triangles, const TracedRay& ray, const RayHit& hit,
                    std::size_t i, glm::vec3& arriving, ReflectionScratch::Level& level) {
    if (!hit.hit()) {
        arriving = environment_radiance(context.scene, ray.direction, context.environment);
        return;
    }
    TriangleFacts& facts = triangles.facts(context.scene, hit);
    bool mirror = context.scene.materials[std::size_t(facts.tri.mesh->material)].mirror;
    SurfaceHit& s = (mirror ? level.mirrors : level.ordinary).add(i);
    surface_hit(context.scene, facts, ray, hit, nullptr, true, s);
}

} // namespace

void mirror_radiance(const TruthContext& context, std::span<const SurfaceHit> mirrors, int depth,
                     ReflectionScratch& scratch, std::vector<glm::vec3>& out, EvaluatorTally& tally,
                     std::vector<DirectLight>* seen) {
    out.assign(mirrors.size(), glm::vec3(0.0f));
    if (seen) seen->assign(mirrors.size(), DirectLight{});
    if (depth >= context.scene.truth.max_depth || mirrors.empty()) return;  // the paths may not go on: black
    ReflectionScratch::Level& level = level_of(scratch, depth);
    level.arriving.assign(mirrors.size(), glm::vec3(0.0f));
    level.ordinary.reset(mirrors.size()), level.mirrors.reset(mirrors.size());
    level.rays.resize(mirrors.size());
    for (std::size_t i = 0; i < mirrors.size(); ++i) level.rays[i] = reflected_ray(mirrors[i]);
    trace_ray_list(context.embree, context.reflection_trace, level.rays, level.hits);
    for (std::size_t i = 0; i < mirrors.size(); ++i)
        sort_reflected(context, scratch.triangles, level.rays[i], level.hits[i], i, level.arriving[i], level);
    tally.reflection_rays += mirrors.size();
    EvaluatorTally secondary;
    direct_light(context, level.ordinary.span(), level.light, level.lit, secondary);  // lit as primary hits are
    for (std::size_t k = 0; k < level.lit.size(); ++k) level.arriving[level.ordinary.index[k]] = level.lit[k].radiance;
    if (seen)
        for (std::size_t k = 0; k < level.lit.size(); ++k) (*seen)[level.ordinary.index[k]] = level.lit[k];
    mirror_radiance(context, level.mirrors.span(), depth + 1, scratch, level.mirrored, secondary,
                    seen ? &level.seen_further : nullptr);
    for (std::size_t k = 0; k < level.mirrored.size(); ++k) level.arriving[level.mirrors.index[k]] = level.mirrored[k];
    if (seen)
        for (std::size_t k = 0; k < level.seen_further.size(); ++k)
            (*seen)[level.mirrors.index[k]] = level.seen_further[k];
    tally.reflection_rays += secondary.reflection_rays;
    tally.shadow_rays += secondary.shadow_rays;
    tally.projector_rays += secondary.projector_rays;
    tally.projector_mask_rays += secondary.projector_mask_rays;
    for (std::size_t i = 0; i < mirrors.size(); ++i)
        out[i] = context.scene.materials[std::size_t(mirrors[i].point.material)].reflectance * level.arriving[i];
}

} // namespace rt
