// The output bits do not depend on the thread count (tiles in scene order) nor on the tile size.
#include "raster/raster.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

#include <tbb/global_control.h>

#include <cmath>
#include <cstring>

using namespace rt;

namespace {

// A lit, textured, perspective scene: a UV sphere over a floor that reaches behind the camera.
Scene busy_scene() {
    Scene s = test::flat_scene(200);
    s.camera.width = 211;  // odd sizes: partial tiles and quads
    s.camera.eye = {0.3f, 1.2f, 3.0f};
    s.camera.target = {0.0f, 0.3f, 0.0f};
    s.camera.fov_y_deg = 50.0f;
    s.camera.far = 50.0f;
    s.textures.push_back(make_checkerboard("checks", 64, 8, glm::vec4(0.9f), glm::vec4(0.1f, 0.2f, 0.3f, 1.0f)));
    s.materials[0].diffuse_texture = 0;
    s.materials[0].specular = glm::vec3(0.3f);
    Light light;
    light.position = {2.0f, 4.0f, 2.0f};
    s.lights.push_back(light);
    test::add_mesh(s, {{-20, 0, 20}, {20, 0, 20}, {20, 0, -20}, {-20, 0, 20}, {20, 0, -20}, {-20, 0, -20}}, 0,
                   {{0, 0}, {10, 0}, {10, 10}, {0, 0}, {10, 10}, {0, 10}});
    s.meshes.back().normals.assign(6, glm::vec3(0, 1, 0));
    Mesh sphere;
    sphere.object_id = 1;
    const int rings = 24, segments = 48;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= segments; ++j) {
            float th = float(M_PI) * float(i) / rings, ph = 2.0f * float(M_PI) * float(j) / segments;
            glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
            sphere.positions.push_back(glm::vec3(0, 0.6f, 0) + 0.6f * n);
            sphere.normals.push_back(n);
            sphere.uvs.push_back({float(j) / segments, float(i) / rings});
        }
    for (std::uint32_t i = 0; i < rings; ++i)
        for (std::uint32_t j = 0; j < segments; ++j) {
            std::uint32_t a = i * (segments + 1) + j, b = a + segments + 1;
            sphere.indices.insert(sphere.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
    s.meshes.push_back(sphere);
    return s;
}

Image render_with(const Scene& s, int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    return render_raster(s, plan_effects(s)).image;
}

bool bitwise_equal(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.aovs.size() != b.aovs.size()) return false;
    if (std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) != 0) return false;
    for (const auto& [name, aov] : a.aovs) {
        const Aov& other = b.aovs.at(name);
        if (aov.data.size() != other.data.size() ||
            std::memcmp(aov.data.data(), other.data.data(), aov.data.size() * sizeof(float)) != 0)
            return false;
    }
    return true;
}

} // namespace

TEST_CASE("1 and 2 threads give bitwise-equal images and AOVs", "[raster][threads]") {
    Scene s = busy_scene();
    Image one = render_with(s, 1);
    Image two = render_with(s, 2);
    REQUIRE(test::count_covered(one) > 10000);
    CHECK(bitwise_equal(one, two));
}

TEST_CASE("the tile size does not change the image", "[raster][threads]") {
    Scene s = busy_scene();
    Image reference = render_raster(s, plan_effects(s)).image;
    int tile = GENERATE(1, 7, 16, 64, 1024);
    s.raster.tile_size = tile;
    CHECK(bitwise_equal(reference, render_raster(s, plan_effects(s)).image));
}

TEST_CASE("no NaN anywhere in a busy image", "[raster][threads]") {
    Scene s = busy_scene();
    Image img = render_raster(s, plan_effects(s)).image;
    for (const glm::vec4& p : img.rgba) REQUIRE((std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b)));
    for (const auto& [name, aov] : img.aovs)
        for (float v : aov.data) REQUIRE(std::isfinite(v));
}
