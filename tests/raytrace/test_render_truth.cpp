// render_truth: the primary-ray convention, the AOVs against closed forms, counters, and the same bits for 1 and
// 2 threads.
#include "core/effect_plan.h"
#include "core/texture.h"
#include "raytrace/primary_rays.h"
#include "raytrace/raytrace.h"
#include "truth_scenes.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <tuple>

using namespace rt;

namespace {

Scene sphere_on_plane(int width, int height) { return test::sphere_on_plane(width, height, 96); }

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

RenderResult render_with_threads(const Scene& scene, int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    return render_truth(scene, plan_effects(scene));
}

} // namespace

TEST_CASE("The primary ray through the centre pixel of an odd-sized image points along the view direction",
          "[raytrace][camera]") {
    Scene s = test::camera_scene(101, 51, 40.0f);
    s.camera.eye = {1.0f, 2.0f, 3.0f};
    s.camera.target = {-1.0f, 0.5f, -2.0f};
    RayCamera camera = make_ray_camera(s.camera);
    PrimaryRay r = pixel_center_ray(camera, 50, 25);
    glm::dvec3 view = glm::normalize(glm::dvec3(s.camera.target) - glm::dvec3(s.camera.eye));
    CHECK(glm::dot(r.direction, view) == Approx(1.0).margin(1e-12));
    CHECK(glm::length(r.origin - glm::dvec3(s.camera.eye)) == Approx(0.0).margin(1e-12));
    CHECK(r.t_near == Approx(s.camera.near).epsilon(1e-9));
    // A corner ray is off-axis, by the half-diagonal of the field of view.
    CHECK(glm::dot(pixel_center_ray(camera, 0, 0).direction, view) < 0.95);
}

TEST_CASE("pixel_ray is bit for bit core's primary_ray at every pixel", "[raytrace][camera]") {
    Scene s = test::camera_scene(129, 67, 50.0f);
    auto [eye, target, fov] = GENERATE(std::tuple{glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, -1.0f), 50.0f},
                                       std::tuple{glm::vec3(1.0f, 2.0f, 3.0f), glm::vec3(-1.0f, 0.5f, -2.0f), 20.0f},
                                       std::tuple{glm::vec3(-7.0f, 0.3f, 0.1f), glm::vec3(4.0f, -1.0f, 0.2f), 100.0f});
    s.camera.eye = eye;
    s.camera.target = target;
    s.camera.fov_y_deg = fov;
    RayCamera camera = make_ray_camera(s.camera);
    int differing = 0;
    for (int y = 0; y < s.camera.height; ++y) {
        for (int x = 0; x < s.camera.width; ++x) {
            PrimaryRay a = pixel_center_ray(camera, x, y);
            PrimaryRay b = primary_ray(s.camera, camera.inverse_view_projection,
                                       pixel_to_ndc(x + 0.5, y + 0.5, s.camera.width, s.camera.height));
            bool same = a.origin == b.origin && a.direction == b.direction && a.t_near == b.t_near && a.t_far == b.t_far;
            differing += same ? 0 : 1;
        }
    }
    CHECK(differing == 0);
}

TEST_CASE("traced_center_row gives every pixel's to_traced(pixel_center_ray) bit for bit", "[raytrace][camera]") {
    bool wide = GENERATE(true, false);  // eight lanes where the CPU has them, and two
    Scene s = test::camera_scene(129, 67, 50.0f);
    auto [eye, target, fov] = GENERATE(std::tuple{glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, -1.0f), 50.0f},
                                       std::tuple{glm::vec3(1.0f, 2.0f, 3.0f), glm::vec3(-1.0f, 0.5f, -2.0f), 20.0f},
                                       std::tuple{glm::vec3(-7.0f, 0.3f, 0.1f), glm::vec3(4.0f, -1.0f, 0.2f), 100.0f});
    s.camera.eye = eye;
    s.camera.target = target;
    s.camera.fov_y_deg = fov;
    RayCamera camera = make_ray_camera(s.camera);
    int differing = 0;
    std::vector<TracedRay> row(std::size_t(s.camera.width));
    for (int y = 0; y < s.camera.height; ++y) {
        int x0 = y % 3;  // odd and even starts and counts
        traced_center_row(camera, x0, y, s.camera.width - x0, row.data(), wide);
        for (int x = x0; x < s.camera.width; ++x) {
            TracedRay a = row[std::size_t(x - x0)], b = to_traced(pixel_center_ray(camera, x, y));
            bool same = a.origin == b.origin && a.direction == b.direction && a.t_near == b.t_near && a.t_far == b.t_far;
            differing += same ? 0 : 1;
        }
    }
    CHECK(differing == 0);
}

TEST_CASE("The depth AOV of a plane at distance d is d, and normal, id and alpha are the plane's", "[raytrace][aov]") {
    const double d = GENERATE(2.0, 7.5);
    Scene s = test::camera_scene(33, 21, 60.0f);
    Mesh plane = test::square_z(100.0f, float(-d), [](float x, float y) { return glm::vec2(x, y); });
    plane.object_id = 3;
    s.meshes.push_back(plane);
    Light light;  // straight above the centre of the view at distance 1 from the plane
    light.position = {0.0f, 0.0f, float(-d + 1.0)};
    light.intensity = 2.0f;
    s.lights.push_back(light);
    RenderResult r = render_truth(s, plan_effects(s));
    const Image& img = r.image;
    REQUIRE(img.width == 33);
    REQUIRE(img.height == 21);
    const Aov& depth = img.aovs.at("depth");
    const Aov& normal = img.aovs.at("normal");
    const Aov& id = img.aovs.at("object_id");
    REQUIRE(depth.channel_names == std::vector<std::string>{"Z"});
    REQUIRE(normal.channel_names == std::vector<std::string>{"X", "Y", "Z"});
    REQUIRE(id.channel_names == std::vector<std::string>{"id"});
    REQUIRE(img.aovs.at("uv").channel_names == std::vector<std::string>{"U", "V"});
    for (std::size_t i = 0; i < img.pixel_count(); ++i) {
        REQUIRE(depth.data[i] == Approx(d).epsilon(1e-6));
        REQUIRE(normal.data[3 * i + 2] == Approx(1.0f).margin(1e-6));
        REQUIRE(id.data[i] == 3.0f);
        REQUIRE(img.rgba[i].a == 1.0f);
    }
    // Closed form at the centre pixel: ambient * k_d + k_d * I / 1^2 * cos 0.
    glm::vec4 centre = img.at(16, 10);
    CHECK(centre.r == Approx(s.ambient.r + 2.0f).epsilon(1e-5));
    // uv = world xy at the hit: the centre pixel looks at (0, 0, -d).
    CHECK(img.aovs.at("uv").data[2 * img.index(16, 10)] == Approx(0.0).margin(1e-5));
}

TEST_CASE("Counters: one primary ray per pixel, hits = pixels with an object id", "[raytrace][counters]") {
    Scene s = sphere_on_plane(45, 31);
    RenderResult r = render_truth(s, plan_effects(s));
    std::set<std::string> names;
    for (const auto& [name, value] : r.counters) names.insert(name);
    CHECK(names == std::set<std::string>{"rays.primary", "rays.hit"});
    CHECK(r.counters.at("rays.primary") == 45u * 31u);
    const Aov& id = r.image.aovs.at("object_id");
    auto with_id = std::uint64_t(std::count_if(id.data.begin(), id.data.end(), [](float v) { return v >= 0.0f; }));
    CHECK(r.counters.at("rays.hit") == with_id);
    CHECK(with_id > 0u);
    CHECK(with_id < 45u * 31u);

    std::set<std::string> passes;
    for (const PassTime& p : r.passes) passes.insert(p.name);
    CHECK(passes == std::set<std::string>{"bvh_build", "primary_rays"});
    CHECK(r.total_ms > 0.0);

    // Background pixels: scene.background with alpha 0, depth 0, id -1.
    for (std::size_t i = 0; i < r.image.pixel_count(); ++i) {
        if (id.data[i] >= 0.0f) continue;
        REQUIRE(r.image.rgba[i] == glm::vec4(s.background, 0.0f));
        REQUIRE(r.image.aovs.at("depth").data[i] == 0.0f);
    }
}

TEST_CASE("The truth is the same bits with 1 and with 2 threads", "[raytrace][determinism]") {
    Scene s = sphere_on_plane(96, 80);
    RenderResult one = render_with_threads(s, 1);
    RenderResult two = render_with_threads(s, 2);
    REQUIRE(one.image.rgba.size() == two.image.rgba.size());
    CHECK(std::memcmp(one.image.rgba.data(), two.image.rgba.data(), one.image.rgba.size() * sizeof(glm::vec4)) == 0);
    REQUIRE(one.image.aovs.size() == two.image.aovs.size());
    for (const auto& [name, aov] : one.image.aovs) {
        INFO(name);
        CHECK(same_bits(aov.data, two.image.aovs.at(name).data));
    }
    CHECK(one.counters == two.counters);
}
