// The truth's reflected rays (raytrace/reflection_rays.h) on fig15_8 with the sun's shadows: traced in packets
// they give every mirror pixel the radiance and masks one rtcIntersect1 per ray gives, bit for bit, their hits
// lit four at a time are shade()'s bits, and the whole truth is the same bits with 1 and 2 threads.
#include "core/effect_plan.h"
#include "core/scene_load.h"
#include "raytrace/raytrace.h"
#include "raytrace/reflection_rays.h"
#include "raytrace/shadow_rays.h"
#include "raytrace/truth_setup.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace rt;
using rt::test::source_dir;

namespace {

Scene mirror_with_shadows(int size) {
    std::string side = std::to_string(size);
    return load_scene(source_dir("scenes/fig15_8_moved_cube.json"),
                      {{"camera.width", side}, {"camera.height", side}, {"lights.0.cast_shadows", "true"}});
}

// The primary hits on mirrors, pixel by pixel, row by row (one rtcIntersect1 each).
std::vector<SurfaceHit> mirror_hits(const Scene& scene, const EmbreeScene& embree, const RayCamera& camera) {
    std::vector<SurfaceHit> hits;
    for (int y = 0; y < scene.camera.height; ++y) {
        for (int x = 0; x < scene.camera.width; ++x) {
            TracedRay ray = to_traced(pixel_center_ray(camera, x, y));
            RayHit hit = intersect1(embree, ray.origin, ray.direction, ray.t_near, ray.t_far);
            if (!hit.hit() || !scene.materials[std::size_t(scene.meshes[hit.mesh].material)].mirror) continue;
            hits.push_back(surface_hit(scene, ray, hit, nullptr, true));
        }
    }
    return hits;
}

struct Mirrored {
    std::vector<glm::vec3> radiance;
    std::vector<DirectLight> seen;
    EvaluatorTally tally;
};

// mirror_radiance() of the hits in batches of 100 (packets left partly empty at each batch's end).
Mirrored mirrored(const TruthContext& context, const std::vector<SurfaceHit>& hits) {
    Mirrored out;
    ReflectionScratch scratch;
    std::vector<glm::vec3> radiance;
    std::vector<DirectLight> seen;
    for (std::size_t k0 = 0; k0 < hits.size(); k0 += 100) {
        std::span<const SurfaceHit> batch(hits.data() + k0, std::min<std::size_t>(100, hits.size() - k0));
        mirror_radiance(context, batch, 1, scratch, radiance, out.tally, &seen);
        out.radiance.insert(out.radiance.end(), radiance.begin(), radiance.end());
        out.seen.insert(out.seen.end(), seen.begin(), seen.end());
    }
    return out;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

} // namespace

TEST_CASE("Reflected rays in packets give the radiance and masks of one rtcIntersect1 per ray, bit for bit",
          "[raytrace][reflection]") {
    Scene scene = mirror_with_shadows(128);
    EffectPlan plan = plan_effects(scene);
    REQUIRE(plan.reflection);
    REQUIRE(plan.shadow);
    TruthScenes scenes = build_truth_scenes(scene, plan, true);
    RayCamera camera = make_ray_camera(scene.camera);
    TruthContext context = truth_context(scene, plan, scenes, camera, {});
    std::vector<SurfaceHit> hits = mirror_hits(scene, *scenes.all, camera);
    REQUIRE(hits.size() > 1000);  // the sphere covers a good part of the image

    context.reflection_trace = TraceMode::single;
    Mirrored one = mirrored(context, hits);
    std::size_t ground = 0, escaped = 0, shadowed = 0;
    for (const DirectLight& d : one.seen) {
        ground += d.object >= 0.0f ? 1 : 0;
        escaped += d.object < 0.0f ? 1 : 0;
        shadowed += d.shadow > 0.5f ? 1 : 0;
    }
    CHECK(ground > 100);    // reflected rays that reach the ground or the cube,
    CHECK(escaped > 100);   // ... that escape into the background,
    CHECK(shadowed > 10);   // ... and that show a shadow
    CHECK(one.tally.reflection_rays == hits.size());

    for (TraceMode mode : {TraceMode::packet16, TraceMode::packet8, TraceMode::stream}) {
        INFO(to_string(mode));
        context.reflection_trace = mode;
        Mirrored packets = mirrored(context, hits);
        CHECK(same_bits(one.radiance, packets.radiance));
        REQUIRE(one.seen.size() == packets.seen.size());
        for (std::size_t k = 0; k < one.seen.size(); ++k) {
            CHECK(one.seen[k].shadow == packets.seen[k].shadow);
            CHECK(one.seen[k].object == packets.seen[k].object);
        }
        CHECK(packets.tally.reflection_rays == one.tally.reflection_rays);
        CHECK(packets.tally.shadow_rays == one.tally.shadow_rays);
    }
}

TEST_CASE("Reflected hits lit four at a time are, hit by hit, reflectance times shade() from the mirror point",
          "[raytrace][reflection]") {
    Scene scene = mirror_with_shadows(128);
    EffectPlan plan = plan_effects(scene);
    TruthScenes scenes = build_truth_scenes(scene, plan, true);
    RayCamera camera = make_ray_camera(scene.camera);
    TruthContext context = truth_context(scene, plan, scenes, camera, {});
    const EmbreeScene& occluders = scenes.casters ? *scenes.casters : *scenes.all;
    std::vector<SurfaceHit> hits = mirror_hits(scene, *scenes.all, camera);
    Mirrored batched = mirrored(context, hits);
    REQUIRE(batched.radiance.size() == hits.size());
    std::size_t lit = 0, shadowed = 0;
    for (std::size_t k = 0; k < hits.size(); ++k) {
        // The reflected ray of mirror_radiance(), traced alone, its hit lit alone by shade().
        const SurfaceHit& h = hits[k];
        glm::vec3 r = mirror_reflect(glm::normalize(h.ray.direction), h.point.normal);
        TracedRay ray{offset_origin(h.point.position, h.geometric_normal, r), r, 0.0f, INFINITY};
        RayHit hit = intersect1(*scenes.all, ray.origin, ray.direction, ray.t_near, ray.t_far);
        if (!hit.hit()) continue;
        SurfaceHit s = surface_hit(scene, ray, hit, nullptr, true);
        ShadowBatch shadow;
        trace_shadow_rays(occluders, scene, std::span<const SurfaceHit>(&s, 1), shadow);
        glm::vec3 reflectance = scene.materials[std::size_t(h.point.material)].reflectance;
        glm::vec3 expected = reflectance * shade(scene, s.point, ray.origin, shadow.visibility, {});
        INFO("mirror hit " << k);
        CHECK(std::memcmp(&expected, &batched.radiance[k], sizeof(glm::vec3)) == 0);
        ++lit;
        shadowed += shadow.shadowed[0];
    }
    CHECK(lit > 500);
    CHECK(shadowed > 10);
}

TEST_CASE("A mirror showing the ground, a cube and shadows renders the same truth bits with 1 and 2 threads",
          "[raytrace][reflection][determinism]") {
    Scene scene = mirror_with_shadows(96);
    EffectPlan plan = plan_effects(scene);
    auto with_threads = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        return render_truth(scene, plan);
    };
    RenderResult one = with_threads(1), two = with_threads(2);
    CHECK(same_bits(one.image.rgba, two.image.rgba));
    REQUIRE(one.image.aovs.size() == two.image.aovs.size());
    for (const auto& [name, aov] : one.image.aovs) {
        INFO(name);
        CHECK(same_bits(aov.data, two.image.aovs.at(name).data));
    }
    CHECK(one.counters == two.counters);
    CHECK(one.counters.at("rays.reflection") > 0);
}
