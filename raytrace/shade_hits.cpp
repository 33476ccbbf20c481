#include "raytrace/shade_hits.h"

#include "core/error.h"
#include "core/normal_map.h"
#include "core/shading.h"
#include "raytrace/hit.h"
#include "raytrace/projector_rays.h"
#include "raytrace/ray_differentials.h"
#include "raytrace/reflection_rays.h"
#include "raytrace/shadow_rays.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <tbb/enumerable_thread_specific.h>

#include <atomic>
#include <chrono>
#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace rt {

namespace {

// Only a textured or normal-mapped surface needs its footprint (the lod of its texture lookups).
bool needs_footprint(const TruthContext& context, const RayHit& hit) {
    if (!context.plan.texture && !context.plan.normal_map) return false;
    const Mesh& mesh = context.scene.meshes[hit.mesh];
    const Material& m = context.scene.materials[std::size_t(mesh.material)];
    return (m.diffuse_texture >= 0 || m.normal_texture >= 0) && !mesh.uvs.empty();
}

// Mask "normal_mapped" (15.2): the visible surface has a normal map or is a height field's fine mesh.
float normal_mapped_mask(const Scene& scene, const RayHit& hit) {
    const Mesh& mesh = scene.meshes[hit.mesh];
    return mesh.use == MeshUse::truth_only || is_normal_mapped(scene, mesh) ? 1.0f : 0.0f;
}

// Eye-space depth: distance along the view axis.
float view_depth(glm::dvec3 view_axis, const TracedRay& ray, float t) {
    return float(double(t) * glm::dot(glm::dvec3(ray.direction), view_axis));
}

// Where each pixel's values go: the image's colour and AOV arrays, looked up once (the map is not touched by
// the shading threads).
struct TruthTargets {
    glm::vec4* rgba;
    float* depth;
    float* normal;
    float* object_id;
    float* uv;
    float* shadow;  // null without shadows in the plan
    float* projector_lit;       // null without a projector in the plan
    float* projector_occluded;  // null without a projector in the plan
    float* mirror;              // null without reflections in the plan
    float* normal_mapped;  // null without normal maps in the plan
};

float* aov_or_null(Image& image, const char* name) {
    return image.aovs.count(name) ? image.aovs.at(name).data.data() : nullptr;
}

TruthTargets targets(Image& image) {
    return {image.rgba.data(), image.aovs.at("depth").data.data(), image.aovs.at("normal").data.data(),
            image.aovs.at("object_id").data.data(), image.aovs.at("uv").data.data(),
            aov_or_null(image, "shadow"), aov_or_null(image, "projector_lit"),
            aov_or_null(image, "projector_occluded"), aov_or_null(image, "mirror"),
            aov_or_null(image, "normal_mapped")};
}

void write_sample(const TruthTargets& t, std::size_t i, const PixelSample& s) {
    t.rgba[i] = s.rgba;
    t.depth[i] = s.depth;
    t.normal[3 * i + 0] = s.normal.x;
    t.normal[3 * i + 1] = s.normal.y;
    t.normal[3 * i + 2] = s.normal.z;
    t.object_id[i] = s.object_id;
    t.uv[2 * i + 0] = s.uv.x;
    t.uv[2 * i + 1] = s.uv.y;
    if (t.shadow) t.shadow[i] = s.shadow;
    if (t.projector_lit) t.projector_lit[i] = s.projector_lit;
    if (t.projector_occluded) t.projector_occluded[i] = s.projector_occluded;
    if (t.mirror) t.mirror[i] = s.mirror;
    if (t.normal_mapped) t.normal_mapped[i] = s.normal_mapped;
}

Image empty_truth_image(const Scene& scene, const EffectPlan& plan) {
    const Camera& c = scene.camera;
    Image image(c.width, c.height, glm::vec4(scene.background, 0.0f));
    image.add_aov("depth", {"Z"}, 0.0f);
    image.add_aov("normal", {"X", "Y", "Z"}, 0.0f);
    image.add_aov("object_id", {"id"}, -1.0f);
    image.add_aov("uv", {"U", "V"}, 0.0f);
    if (plan.shadow) image.add_aov("shadow", {"mask"}, 0.0f);
    if (plan.projector) {
        image.add_aov("projector_lit", {"mask"}, 0.0f);
        image.add_aov("projector_occluded", {"mask"}, 0.0f);
    }
    if (plan.reflection) image.add_aov("mirror", {"mask"}, 0.0f);
    if (plan.normal_map) image.add_aov("normal_mapped", {"mask"}, 0.0f);
    return image;
}

using Clock = std::chrono::steady_clock;

double ns_since(Clock::time_point start) {
    return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
}

// A mirror's radiance by reflected rays (15.3's truth), tallied into `work`.
glm::vec3 reflected_radiance(const TruthContext& context, const TracedRay& ray, const RayHit& hit,
                             const SurfacePoint& p, PixelWork& work) {
    Clock::time_point start = Clock::now();
    ReflectionTally tally;
    glm::vec3 c = mirror_radiance(context, hit, p, ray.direction, 1, work.visibility, tally);
    work.reflection_rays += tally.rays;
    work.shadow_rays += tally.shadow_rays;
    work.projector_rays += tally.projector_rays;
    work.reflection_ns += ns_since(start);
    return c;
}

bool is_mirror(const TruthContext& context, const SurfacePoint& p) {
    return context.plan.reflection && context.scene.materials[std::size_t(p.material)].mirror;
}

} // namespace

PixelSample background_sample(const Scene& scene, glm::vec3 direction) {
    PixelSample s;
    s.rgba = glm::vec4(environment_radiance(scene, direction), 0.0f);
    return s;
}

DirectLight direct_light(const TruthContext& context, const TracedRay& ray, const RayHit& hit, const SurfacePoint& p,
                         std::vector<float>& visibility) {
    DirectLight d;
    std::span<const float> lights;
    std::span<glm::vec3> projectors;
    std::array<glm::vec3, max_projectors> projected;
    if (!context.plan.shadow && !context.plan.projector) {  // no secondary rays: shade() alone (15.1's hot path)
        d.radiance = shade(context.scene, p, ray.origin, lights, projectors);
        return d;
    }
    glm::vec3 ng(geometric_normal(hit_triangle(context.scene, hit)));
    const EmbreeScene& occluders = context.casters ? *context.casters : context.embree;
    if (context.plan.shadow) {  // 15.5.2's truth
        Clock::time_point start = Clock::now();
        visibility.assign(context.scene.lights.size(), 1.0f);
        ShadowSample s = trace_shadow_rays(occluders, context.scene, p.position, p.normal, ng, visibility);
        d.shadow = s.occluded_any ? 1.0f : 0.0f;
        d.shadow_rays = s.rays;
        d.shadow_ns = ns_since(start);
        lights = visibility;
    }
    if (context.plan.projector) {  // 15.4's truth: the mapping at the exact hit, in double
        Clock::time_point start = Clock::now();
        projectors = std::span<glm::vec3>(projected.data(), std::min(context.scene.projectors.size(), max_projectors));
        glm::dvec3 exact = glm::dvec3(ray.origin) + double(hit.t) * glm::dvec3(ray.direction);
        ProjectorSample r = trace_projector_rays(occluders, context.scene, context.projector_matrices, exact,
                                                 p.normal, ng, projectors);
        d.projector_lit = r.lit_any ? 1.0f : 0.0f;
        d.projector_occluded = r.occluded_any ? 1.0f : 0.0f;
        d.projector_rays = r.rays;
        d.projector_ns = ns_since(start);
    }
    d.radiance = shade(context.scene, p, ray.origin, lights, projectors);
    return d;
}

PixelSample evaluate_pixel(const TruthContext& context, const TracedRay& ray, const RayHit& hit, PixelWork& work) {
    if (!hit.hit()) return background_sample(context.scene, ray.direction);
    std::optional<RayDifferential> differential;
    if (needs_footprint(context, hit)) differential = primary_ray_differential(context.differentials, ray);
    SurfacePoint p = surface_point(context.scene, ray, hit, differential ? &*differential : nullptr);
    PixelSample s;
    if (is_mirror(context, p)) {
        s.mirror = 1.0f;
        s.rgba = glm::vec4(reflected_radiance(context, ray, hit, p, work), 1.0f);
    } else {
        DirectLight d = direct_light(context, ray, hit, p, work.visibility);
        s.rgba = glm::vec4(d.radiance, 1.0f);
        s.shadow = d.shadow, s.projector_lit = d.projector_lit, s.projector_occluded = d.projector_occluded;
        work.shadow_rays += d.shadow_rays, work.shadow_ns += d.shadow_ns;
        work.projector_rays += d.projector_rays, work.projector_ns += d.projector_ns;
    }
    s.depth = view_depth(context.differentials.view_axis, ray, hit.t);
    s.normal = p.normal;
    s.object_id = float(p.object_id);
    s.uv = p.uv;
    if (context.plan.normal_map) s.normal_mapped = normal_mapped_mask(context.scene, hit);
    return s;
}

PrimaryPass render_primary_pass(const TruthContext& context, const TraceOptions& options) {
    PrimaryPass pass;
    pass.image = empty_truth_image(context.scene, context.plan);
    const Image& image = pass.image;
    TruthTargets out = targets(pass.image);
    std::vector<Tile> tiles = image_tiles(image.width, image.height, options.tile_size);
    std::atomic<std::uint64_t> hits{0};
    tbb::enumerable_thread_specific<PixelWork> works;
    tbb::enumerable_thread_specific<double> tile_ns(0.0);
    tbb::parallel_for(std::size_t(0), tiles.size(), [&](std::size_t t) {
        Clock::time_point start = Clock::now();
        const Tile& tile = tiles[t];
        PixelWork& work = works.local();
        TileRays traced;
        trace_primary_tile(context.embree, context.camera, options.mode, tile, traced);
        hits += traced.hit_count;
        for (int y = 0; y < tile.height; ++y) {
            for (int x = 0; x < tile.width; ++x) {
                std::size_t i = std::size_t(y) * std::size_t(tile.width) + std::size_t(x);
                PixelSample s = evaluate_pixel(context, traced.rays[i], traced.hits[i], work);
                write_sample(out, image.index(tile.x0 + x, tile.y0 + y), s);
            }
        }
        tile_ns.local() += std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    });
    context.embree.device().check("tracing primary and shadow rays");
    pass.hits = hits;
    double shadow_ns = 0.0, projector_ns = 0.0, reflection_ns = 0.0, total_ns = tile_ns.combine(std::plus<double>());
    for (const PixelWork& w : works) {
        pass.shadow_rays += w.shadow_rays, shadow_ns += w.shadow_ns;
        pass.projector_rays += w.projector_rays, projector_ns += w.projector_ns;
        pass.reflection_rays += w.reflection_rays, reflection_ns += w.reflection_ns;
    }
    // Each share is of the tiles' thread time; together they never exceed it.
    auto share = [&](double ns, double taken) { return total_ns > 0.0 ? std::min(1.0 - taken, ns / total_ns) : 0.0; };
    pass.shadow_share = share(shadow_ns, 0.0);
    pass.projector_share = share(projector_ns, pass.shadow_share);
    pass.reflection_share = share(reflection_ns, pass.shadow_share + pass.projector_share);
    return pass;
}

} // namespace rt
