// The scene format's `environment` section and mirror material keys (15.3): OpenEXR cube strips and lat-long
// maps from ../shared/data/envmaps, six face images, .hdr panoramas, the plan's flags, and bad input naming its key.
#include "../shared_data.h"
#include "core/effect_plan.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/scene_load.h"
#include "temp_dir.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <functional>

using rt::test::TempDir;
using rt::test::have_shared_data;
using rt::test::shared_data;

namespace {

rt::Scene load_text(const TempDir& dir, const std::string& text) {
    return rt::load_scene(dir.write("scene.json", text));
}

rt::InputError load_error(const TempDir& dir, const std::string& text) {
    try {
        load_text(dir, text);
    } catch (const rt::InputError& e) {
        return e;
    }
    FAIL("expected an InputError");
    throw std::logic_error("unreachable");
}

std::string env_scene(const std::string& environment) {
    return R"({"environment": )" + environment + "}";
}

std::string json_string(const std::string& s) { return "\"" + s + "\""; }

// Mean absolute RGB difference of two cube maps over `n` pseudo-random directions (a fixed LCG: deterministic).
double mean_lookup_difference(const rt::CubeMap& a, const rt::CubeMap& b, int n = 4000) {
    unsigned s = 12345u;
    auto next = [&] { s = s * 1664525u + 1013904223u; return float(s >> 8) / 16777216.0f * 2.0f - 1.0f; };
    double sum = 0.0;
    int count = 0;
    while (count < n) {
        glm::vec3 d(next(), next(), next());
        float len = glm::length(d);
        if (len > 1.0f || len < 0.1f) continue;  // uniform in the unit ball, so uniform over directions
        glm::vec4 x = rt::sample_cube(a, d, rt::Filter::bilinear, 0), y = rt::sample_cube(b, d, rt::Filter::bilinear, 0);
        for (int c = 0; c < 3; ++c) sum += std::abs(double(x[c]) - double(y[c]));
        ++count;
    }
    return sum / (3.0 * n);
}

} // namespace

TEST_CASE("No environment by default and mirror keys default to off", "[scene][environment]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"materials": [{"name": "m"}], "objects": [{"type": "sphere", "material": "m"}]})");
    CHECK_FALSE(s.environment.present());
    CHECK(s.resolved["environment"].is_null());
    CHECK_FALSE(s.materials[0].mirror);
    CHECK(s.materials[0].reflectance == glm::vec3(1.0f));
    rt::EffectPlan plan = rt::plan_effects(s);
    CHECK_FALSE(plan.environment);
    CHECK_FALSE(plan.reflection);
}

TEST_CASE("Mirror materials set the reflection flag only on meshes with triangles", "[scene][environment]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"materials": [{"name": "m", "mirror": true, "reflectance": [0.9, 0.8, 0.7]}],
                                     "objects": [{"type": "sphere", "material": "m"}]})");
    CHECK(s.materials[0].mirror);
    CHECK(s.materials[0].reflectance == glm::vec3(0.9f, 0.8f, 0.7f));
    CHECK(rt::plan_effects(s).reflection);
    CHECK(rt::plan_effects(s).names() == std::vector<std::string>{"reflection"});
    // A mirror material no object uses calls for nothing.
    rt::Scene unused = load_text(dir, R"({"materials": [{"name": "m", "mirror": true}], "objects": [{"type": "box"}]})");
    CHECK_FALSE(rt::plan_effects(unused).reflection);
    s.meshes[0].indices.clear();
    CHECK_FALSE(rt::plan_effects(s).reflection);
}

TEST_CASE("An OpenEXR cube strip loads as a cube map with the plan's environment flag", "[scene][environment]") {
    if (!have_shared_data("envmaps/OrientationCube.exr")) return;
    TempDir dir;
    rt::Scene s = load_text(dir, env_scene(R"({"image": )" + json_string(shared_data("envmaps/OrientationCube.exr")) +
                                           R"(, "intensity": 2})"));
    REQUIRE(s.environment.present());
    CHECK(s.environment.cube.size == 512);
    CHECK(s.environment.intensity == 2.0f);
    CHECK(s.environment.filter == rt::Filter::bilinear);
    CHECK(s.resolved["environment"]["layout"] == "auto");
    rt::EffectPlan plan = rt::plan_effects(s);
    CHECK(plan.environment);
    CHECK_FALSE(plan.reflection);
}

TEST_CASE("The cube and lat-long forms of OpenEXR's orientation map agree to filtering error", "[scene][environment]") {
    if (!have_shared_data("envmaps/OrientationCube.exr") || !have_shared_data("envmaps/OrientationLatLong.exr")) return;
    TempDir dir;
    auto load = [&](const std::string& file) {
        return load_text(dir, env_scene(R"({"image": )" + json_string(shared_data("envmaps/" + file)) + R"(, "size": 128})"))
            .environment.cube;
    };
    rt::CubeMap cube = load("OrientationCube.exr"), latlong = load("OrientationLatLong.exr");
    REQUIRE(cube.size == 128);
    REQUIRE(latlong.size == 128);
    // Both are resampled (bilinear) to 128-texel faces: what differs is filtering of the map's thin lines and
    // letters. Measured: 0.0078 mean |difference| of RGB (values in [0, 1]) over 4000 directions (0.0101 at
    // the maps' own 512-texel faces).
    double same = mean_lookup_difference(cube, latlong);
    CHECK(same < 0.01);
    // The bound tells orientations apart: the lat-long map mirrored left to right (longitude negated) is
    // several times further away (measured 0.053).
    rt::Image mirrored = rt::read_image(shared_data("envmaps/OrientationLatLong.exr"));
    rt::Image flipped = mirrored;
    for (int y = 0; y < mirrored.height; ++y)
        for (int x = 0; x < mirrored.width; ++x) flipped.at(x, y) = mirrored.at(mirrored.width - 1 - x, y);
    double wrong = mean_lookup_difference(cube, rt::cube_from_latlong("flipped", flipped, 128, true));
    CHECK(wrong > 0.04);
    CHECK(wrong > 5.0 * same);
}

TEST_CASE("A .hdr lat-long panorama becomes a cube of the chosen size", "[scene][environment]") {
    if (!have_shared_data("envmaps/venice_sunset_1k.hdr")) return;
    TempDir dir;
    rt::Scene s = load_text(dir, env_scene(R"({"image": )" + json_string(shared_data("envmaps/venice_sunset_1k.hdr")) +
                                           R"(, "size": 32, "layout": "latlong", "filter": "nearest"})"));
    REQUIRE(s.environment.cube.size == 32);
    CHECK(s.environment.filter == rt::Filter::nearest);
    for (const rt::Texture& face : s.environment.cube.faces) {
        REQUIRE(face.levels.size() == 6);  // 32, 16, 8, 4, 2, 1
        for (const glm::vec4& t : face.levels[0].texels) {
            CHECK(std::isfinite(t.r));
            CHECK(t.r >= 0.0f);
        }
    }
    // The sky above is brighter than the ground below (a sunset over water).
    glm::vec4 up = rt::sample_cube(s.environment.cube, {0.0f, 1.0f, 0.0f}, rt::Filter::bilinear, 0);
    glm::vec4 down = rt::sample_cube(s.environment.cube, {0.0f, -1.0f, 0.0f}, rt::Filter::bilinear, 0);
    CHECK(up.r + up.g + up.b > down.r + down.g + down.b);
}

TEST_CASE("Six face images load in GL order", "[scene][environment]") {
    TempDir dir;
    std::string faces;
    for (int f = 0; f < 6; ++f) {
        rt::Image img(4, 4, glm::vec4(float(f) / 8.0f, 0.5f, 0.25f, 1.0f));
        std::string name = "face" + std::to_string(f) + ".exr";
        rt::write_image(dir.file(name), img);
        faces += (f ? ", " : "") + json_string(name);
    }
    rt::Scene s = load_text(dir, env_scene(R"({"faces": [)" + faces + "]}"));
    REQUIRE(s.environment.cube.size == 4);
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f)
        CHECK(rt::sample_cube(s.environment.cube, axes[f], rt::Filter::bilinear, 0).r == Approx(float(f) / 8.0f));
    // The faces' size is theirs: another size is refused.
    CHECK(load_error(dir, env_scene(R"({"faces": [)" + faces + R"(], "size": 8})")).key_path == "environment.size");
}

TEST_CASE("Bad environment input names its key", "[scene][environment][errors]") {
    TempDir dir;
    rt::write_image(dir.file("wide.exr"), rt::Image(8, 4, glm::vec4(1.0f)));
    rt::write_image(dir.file("odd.exr"), rt::Image(5, 4, glm::vec4(1.0f)));
    rt::write_image(dir.file("sq.exr"), rt::Image(4, 4, glm::vec4(1.0f)));
    rt::write_image(dir.file("rect.exr"), rt::Image(4, 3, glm::vec4(1.0f)));
    CHECK(load_error(dir, env_scene(R"({"image": "missing.exr"})")).key_path == "environment.image");
    CHECK(load_error(dir, env_scene(R"({})")).key_path == "environment.image");
    CHECK(load_error(dir, env_scene(R"({"image": "sq.exr", "faces": ["a", "b", "c", "d", "e", "f"]})")).key_path ==
          "environment.faces");
    CHECK(load_error(dir, env_scene(R"({"faces": ["a", "b"]})")).key_path == "environment.faces");
    CHECK(load_error(dir, env_scene(R"({"faces": ["sq.exr", "sq.exr", "rect.exr", "sq.exr", "sq.exr", "sq.exr"]})"))
              .key_path == "environment.faces.2");
    CHECK(load_error(dir, env_scene(R"({"faces": ["sq.exr", "sq.exr", "sq.exr", "sq.exr", "sq.exr", "nope.exr"]})"))
              .key_path == "environment.faces.5");
    CHECK(load_error(dir, env_scene(R"({"image": "odd.exr"})")).key_path == "environment.layout");
    CHECK(load_error(dir, env_scene(R"({"image": "wide.exr", "layout": "cube"})")).key_path == "environment.layout");
    CHECK(load_error(dir, env_scene(R"({"image": "wide.exr", "layout": "sphere"})")).key_path == "environment.layout");
    CHECK(load_error(dir, env_scene(R"({"image": "wide.exr", "size": -1})")).key_path == "environment.size");
    CHECK(load_error(dir, env_scene(R"({"image": "wide.exr", "intensity": -1})")).key_path == "environment.intensity");
    CHECK(load_error(dir, env_scene(R"({"image": "wide.exr", "filter": "cubic"})")).key_path == "environment.filter");
    CHECK(load_error(dir, env_scene(R"({"image": "wide.exr", "colour": 1})")).key_path == "environment.colour");
    CHECK(load_error(dir, env_scene(R"("wide.exr")")).key_path == "environment");
    CHECK(load_error(dir, R"({"materials": [{"name": "m", "mirror": "yes"}]})").key_path == "materials.0.mirror");
    CHECK(load_error(dir, R"({"materials": [{"name": "m", "reflectance": [1, -1, 0]}]})").key_path ==
          "materials.0.reflectance.1");
    // A well-formed 2:1 image is a lat-long map with faces of width / 4 texels.
    CHECK(load_text(dir, env_scene(R"({"image": "wide.exr"})")).environment.cube.size == 2);
}
