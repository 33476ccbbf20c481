#include "raytrace/shadow_rays.h"

#include "core/error.h"
#include "core/height_field.h"
#include "core/shading.h"
#include "core/timing.h"

#include <glm/common.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <atomic>
#include <memory>
#include <tuple>
#include <cmath>
#include <limits>
#include <vector>

namespace rt {

namespace {

// The pixels a boundary mask is drawn in: where `inside` (a mask) is set, or, with inside null, the covered
// pixels (alpha 1) where `outside` (a mask, may be null) is not set.
struct Region {
    const Aov* inside = nullptr;
    const Aov* outside = nullptr;
};

bool in_region(const Image& image, const Region& region, std::size_t k) {
    if (region.inside) return region.inside->data[k] > 0.5f;
    return image.rgba[k].a == 1.0f && !(region.outside && region.outside->data[k] > 0.5f);
}

// Where any pixel of `on` (width x height, row-major) lies in the (2 radius + 1)^2 window around a pixel,
// clipped at the image's edges: the window's rows, then its columns.
std::vector<std::uint8_t> window_any(const std::vector<std::uint8_t>& on, int width, int height, int radius) {
    std::vector<std::uint8_t> rows(on.size(), 0), out(on.size(), 0);
    const std::uint8_t* on_data = on.data();
    std::uint8_t* rows_data = rows.data();
    std::uint8_t* out_data = out.data();
    // Rows in parallel, each writing its own row; everything captured by value, so that the byte stores cannot
    // alias the loop bounds.
    tbb::parallel_for(0, height, [=](int y) {
        const std::uint8_t* in = on_data + std::size_t(y) * std::size_t(width);
        std::uint8_t* row = rows_data + std::size_t(y) * std::size_t(width);
        for (int x = 0; x < width; ++x) {
            std::uint8_t any = 0;  // in a register: a byte store to row[x] per step would reload in[]
            for (int i = std::max(0, x - radius); i <= std::min(width - 1, x + radius); ++i) any |= in[i];
            row[x] = any;
        }
    });
    tbb::parallel_for(0, height, [=](int y) {
        std::uint8_t* o = out_data + std::size_t(y) * std::size_t(width);
        for (int j = std::max(0, y - radius); j <= std::min(height - 1, y + radius); ++j) {
            const std::uint8_t* row = rows_data + std::size_t(j) * std::size_t(width);
            for (int x = 0; x < width; ++x) o[x] |= row[x];
        }
    });
    return out;
}

// Mask `out` of mask `source`: 1 at every pixel of the region within `radius` pixels of region pixels of both
// values of `source` (a window that holds both a lit and a dark region pixel).
void add_boundary(Image& image, const char* source, const Region& region, const char* out, int radius) {
    const Aov& mask = image.aovs.at(source);
    std::size_t n = image.pixel_count();
    std::vector<std::uint8_t> inside(n), dark(n), lit(n);
    for (std::size_t k = 0; k < n; ++k) {
        inside[k] = in_region(image, region, k) ? 1 : 0;
        dark[k] = inside[k] && mask.data[k] > 0.5f ? 1 : 0;
        lit[k] = inside[k] && !dark[k] ? 1 : 0;
    }
    std::vector<std::uint8_t> near_dark = window_any(dark, image.width, image.height, radius);
    std::vector<std::uint8_t> near_lit = window_any(lit, image.width, image.height, radius);
    std::vector<float>& band = image.add_aov(out, {"mask"}, 0.0f).data;  // a std::map: `mask` does not move
    for (std::size_t k = 0; k < n; ++k)
        if (inside[k] && near_dark[k] && near_lit[k]) band[k] = 1.0f;
}

// light_reaches() for the direction `t` to the light; cos_outer: cos(radians(outer_cone_deg)) of a spot.
bool reaches(const Light& light, const ToLight& t, glm::vec3 normal, float cos_outer) {
    if (!(glm::dot(normal, t.l) > 0.0f)) return false;
    return light.type != LightType::spot || glm::dot(-t.l, light.direction) > cos_outer;
}

float cos_outer_cone(const Light& light) { return std::cos(glm::radians(light.outer_cone_deg)); }

} // namespace

bool light_reaches(const Light& light, glm::vec3 position, glm::vec3 normal) {
    return reaches(light, to_light(light, position), normal, cos_outer_cone(light));
}

bool occluded1(const EmbreeScene& embree, glm::vec3 origin, glm::vec3 direction, float t_far) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
    ray.dir_x = direction.x, ray.dir_y = direction.y, ray.dir_z = direction.z;
    ray.tnear = 0.0f;
    ray.tfar = t_far;
    ray.mask = ~0u;
    rtcOccluded1(embree.handle(), &context, &ray);
    return ray.tfar == -std::numeric_limits<float>::infinity();  // Embree marks a blocked ray with tfar = -inf
}

void occluded_packets(const EmbreeScene& embree, std::span<const OcclusionRay> rays,
                      std::vector<std::uint8_t>& blocked) {
    blocked.resize(rays.size());
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (std::size_t k0 = 0; k0 < rays.size(); k0 += 16) {
        std::size_t n = std::min<std::size_t>(16, rays.size() - k0);
        alignas(64) int valid[16];
        alignas(64) RTCRay16 packet;
        for (std::size_t i = 0; i < 16; ++i) {
            const OcclusionRay& r = rays[k0 + std::min(i, n - 1)];
            valid[i] = i < n ? -1 : 0;
            packet.org_x[i] = r.origin.x, packet.org_y[i] = r.origin.y, packet.org_z[i] = r.origin.z;
            packet.dir_x[i] = r.direction.x, packet.dir_y[i] = r.direction.y, packet.dir_z[i] = r.direction.z;
            packet.tnear[i] = 0.0f, packet.tfar[i] = r.t_far, packet.time[i] = 0.0f;
            packet.mask[i] = ~0u, packet.id[i] = 0, packet.flags[i] = 0;
        }
        rtcOccluded16(valid, embree.handle(), &context, &packet);
        for (std::size_t i = 0; i < n; ++i)
            blocked[k0 + i] = packet.tfar[i] == -std::numeric_limits<float>::infinity() ? 1 : 0;
    }
}

namespace {

// trace_shadow_rays over n points, point i given by at(i) as (position, shading normal, geometric normal),
// queued in `order` (empty: 0, 1, ...).
template <class PointAt>
void trace_shadow_rays_at(const EmbreeScene& embree, const Scene& scene, std::size_t n, PointAt at,
                          ShadowBatch& out, std::span<const std::uint32_t> order = {}) {
    std::size_t lights = scene.lights.size();
    out.visibility.assign(n * lights, 1.0f);
    out.shadowed.assign(n, 0);
    out.queued.clear();
    out.slot.clear();
    for (std::size_t l = 0; l < lights; ++l) {  // light by light: the rays towards one light are coherent
        const Light& light = scene.lights[l];
        if (!light.cast_shadows) continue;
        float cos_outer = cos_outer_cone(light);
        bool directional = light.type == LightType::directional;
        const ToLight sun = to_light(light, glm::vec3(0.0f));  // a directional light's, the same at every point
        for (std::size_t k = 0; k < n; ++k) {
            std::size_t i = order.empty() ? k : std::size_t(order[k]);
            auto [position, normal, geometric_normal] = at(i);
            ToLight t = directional ? sun : to_light(light, position);
            if (!reaches(light, t, normal, cos_outer)) continue;
            OcclusionRay& ray = out.queued.emplace_back();  // member by member: no struct copied through memory
            ray.origin = offset_origin(position, geometric_normal, t.l);
            ray.direction = t.l;
            ray.t_far = t.distance();
            out.slot.push_back(std::uint32_t(i * lights + l));
        }
    }
    occluded_packets(embree, out.queued, out.blocked);
    for (std::size_t k = 0; k < out.queued.size(); ++k)
        if (out.blocked[k]) out.visibility[out.slot[k]] = 0.0f;
    for (std::size_t i = 0; i < n; ++i)  // only a blocked ray sets a light's visibility to 0
        for (std::size_t l = 0; l < lights; ++l)
            if (out.visibility[i * lights + l] == 0.0f) out.shadowed[i] = 1;
    out.rays = out.queued.size();
}

struct ShadowRayContext {
    const Scene* scene = nullptr;
    std::unique_ptr<EmbreeScene> embree;
    std::shared_ptr<std::atomic<std::uint64_t>> rays;
    mutable tbb::enumerable_thread_specific<ShadowBatch> scratch;
};

void shadow_rays_of_points(const ShadowRayContext& c, const PointBatch& batch, std::span<float> out) {
    ShadowBatch& work = c.scratch.local();
    auto at = [&](std::size_t i) {
        return std::tuple<glm::vec3, glm::vec3, glm::vec3>(batch.position[i], batch.normal[i],
                                                          batch.geometric_normal[i]);
    };
    trace_shadow_rays_at(*c.embree, *c.scene, batch.position.size(), at, work);
    std::size_t lights = c.scene->lights.size();
    for (std::size_t k = 0; k < work.visibility.size(); ++k)  // only shadow-casting lights were traced
        if (c.scene->lights[k % lights].cast_shadows) out[k] = work.visibility[k];
    *c.rays += work.rays;
}

} // namespace

Scene raster_shadow_casters(const Scene& scene) {
    Scene built;
    return shadow_casters(height_field_geometry(scene, GeometryFor::raster, built));
}

void trace_shadow_rays(const EmbreeScene& embree, const Scene& scene, std::span<const SurfaceHit> hits,
                       ShadowBatch& out, std::span<const std::uint32_t> order) {
    RT_CHECK(order.empty() || order.size() == hits.size());
    auto at = [&](std::size_t i) {
        return std::tuple<glm::vec3, glm::vec3, glm::vec3>(hits[i].point.position, hits[i].point.normal,
                                                          hits[i].geometric_normal);
    };
    trace_shadow_rays_at(embree, scene, hits.size(), at, out, order);
}

ShadowRayEvaluator shadow_ray_evaluator(const Scene& scene) {
    Clock::time_point start = Clock::now();
    auto context = std::make_shared<ShadowRayContext>();
    context->scene = &scene;
    context->embree = std::make_unique<EmbreeScene>(raster_shadow_casters(scene));
    context->rays = std::make_shared<std::atomic<std::uint64_t>>(0);
    ShadowRayEvaluator e;
    e.rays = context->rays;
    e.bvh_ms = ms_since(start);
    e.visibility = make_point_evaluator<std::span<float>, ShadowRayContext>(context, &shadow_rays_of_points);
    return e;
}

const Aov* aov_or_null(const Image& image, const char* name) {
    auto it = image.aovs.find(name);
    return it == image.aovs.end() ? nullptr : &it->second;
}

void add_shadow_boundary(Image& image, int radius) {
    add_boundary(image, "shadow", Region{nullptr, aov_or_null(image, "mirror")}, "shadow_boundary", radius);
}

void add_mirror_shadow_boundary(Image& image, int radius) {
    add_boundary(image, "mirror_shadow", Region{aov_or_null(image, "mirror"), nullptr}, "mirror_shadow_boundary", radius);
}

} // namespace rt
