// Scene JSON: defaults, --set overrides, built-in shapes, transforms, and every kind of bad input with its
// key path, message and line.
#include "core/enum_names.h"
#include "core/error.h"
#include "core/height_field.h"
#include "core/image_io.h"
#include "core/scene_load.h"
#include "tests/core/temp_dir.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <functional>

using Catch::Contains;
using rt::test::TempDir;

namespace {

rt::Scene load_text(const TempDir& dir, const std::string& text, const std::vector<std::string>& sets = {}) {
    std::vector<rt::Override> overrides;
    for (const std::string& s : sets) overrides.push_back(rt::parse_override(s));
    return rt::load_scene(dir.write("scene.json", text), overrides);
}

rt::InputError input_error(const std::function<void()>& f) {
    try {
        f();
    } catch (const rt::InputError& e) {
        return e;
    }
    FAIL("expected an InputError");
    throw std::logic_error("unreachable");
}

rt::InputError load_error(const TempDir& dir, const std::string& text, const std::vector<std::string>& sets = {}) {
    return input_error([&] { load_text(dir, text, sets); });
}

// Front face normal of triangle t from its winding (counter-clockwise seen from the front).
glm::vec3 winding_normal(const rt::Mesh& m, std::size_t t) {
    glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
    return glm::normalize(glm::cross(b - a, c - a));
}

// Every triangle's winding agrees with its vertices' normals.
void check_winding_matches_normals(const rt::Mesh& m) {
    for (std::size_t t = 0; t < m.indices.size() / 3; ++t)
        CHECK(glm::dot(winding_normal(m, t), m.normals[m.indices[3 * t]]) > 0.5f);
}

glm::vec3 centre(const rt::Mesh& m) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    return 0.5f * (lo + hi);
}

const char* shapes_scene = R"({
  "objects": [
    {"type": "plane", "size": [4, 2], "subdivisions": 2, "uv_scale": [2, 1]},
    {"type": "box", "size": [1, 2, 3]},
    {"type": "sphere", "radius": 2, "segments": 8, "rings": 4}
  ]
})";

} // namespace

TEST_CASE("An empty document gets every default", "[scene]") {
    TempDir dir;
    rt::Scene s = load_text(dir, "{}");
    CHECK(s.name == "scene");  // the file's stem
    CHECK(s.camera.width == 512);
    CHECK(s.camera.height == 512);
    CHECK(s.camera.fov_y_deg == 45.0f);
    CHECK(s.camera.eye == glm::vec3(0, 1, 5));
    CHECK(s.raster.interpolation == rt::Interpolation::perspective);
    CHECK(s.raster.tile_size == 64);
    CHECK(s.truth.max_depth == 4);
    CHECK(s.compare.threshold == Approx(1e-3));
    CHECK(s.ambient == glm::vec3(0.05f));
    CHECK(s.meshes.empty());
    CHECK(s.lights.empty());
    CHECK(s.source_path == dir.file("scene.json"));
    // The resolved document holds every key with its default.
    CHECK(s.resolved["camera"]["width"] == 512);
    CHECK(s.resolved["camera"]["near"] == 0.1);
    CHECK(s.resolved["raster"]["interpolation"] == "perspective");
    CHECK(s.resolved["compare"]["heatmap_max"] == 0.1);
    CHECK(s.resolved["objects"] == nlohmann::json::array());
}

TEST_CASE("Defaults inside objects, materials, textures and lights", "[scene]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({
      "textures": [{"name": "c", "type": "checkerboard", "resolution": 16, "checks": 2, "color_a": [1, 0, 0], "color_b": [0, 0, 1]}],
      "materials": [{"name": "m", "diffuse_texture": "c", "wrap_u": "clamp", "wrap_v": "mirror", "filter": "nearest"}],
      "objects": [{"type": "box", "material": "m"}, {"type": "sphere", "name": "ball"}],
      "lights": [{}, {"type": "spot", "direction": [0, 0, -2]}, {"type": "directional", "intensity": 3}]
    })");
    REQUIRE(s.textures.size() == 1);
    REQUIRE(s.textures[0].levels[0].width == 16);
    CHECK(s.textures[0].levels[0].texels[0] == glm::vec4(1, 0, 0, 1));   // texel (0, 0): color_a
    CHECK(s.textures[0].levels[0].texels[8] == glm::vec4(0, 0, 1, 1));   // texel (8, 0): the next check
    REQUIRE(s.materials.size() == 2);  // "m" and the default given to the sphere
    CHECK(s.materials[0].diffuse_texture == 0);
    CHECK(s.materials[0].sampler.filter == rt::Filter::nearest);
    CHECK(s.materials[0].sampler.wrap_u == rt::Wrap::clamp);
    CHECK(s.materials[0].sampler.wrap_v == rt::Wrap::mirror);
    CHECK(s.materials[0].shininess == 32.0f);
    CHECK(s.materials[1].name == "(default)");
    CHECK(s.materials[1].diffuse_texture == -1);
    REQUIRE(s.meshes.size() == 2);
    CHECK(s.meshes[0].material == 0);
    CHECK(s.meshes[1].material == 1);
    CHECK(s.meshes[1].object_id == 1);
    CHECK(s.object_names == std::vector<std::string>{"box_0", "ball"});
    REQUIRE(s.lights.size() == 3);
    CHECK(s.lights[0].type == rt::LightType::point);
    CHECK(s.lights[0].name == "point_0");
    CHECK(s.lights[0].position == glm::vec3(0, 5, 0));
    CHECK(s.lights[0].intensity == 25.0f);
    CHECK(s.lights[1].type == rt::LightType::spot);
    CHECK(s.lights[1].direction == glm::vec3(0, 0, -1));  // normalised
    CHECK(s.lights[1].outer_cone_deg == 45.0f);
    CHECK(s.lights[2].type == rt::LightType::directional);
    CHECK(s.lights[2].intensity == 3.0f);
    CHECK(s.resolved["lights"][2]["direction"] == nlohmann::json({0.0, -1.0, 0.0}));
}

TEST_CASE("Overrides change the document before validation", "[scene][override]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"objects": [{"type": "box"}]})",
                            {"camera.width=256", "raster.interpolation=affine", "objects.0.translate=[1,2,3]"});
    CHECK(s.camera.width == 256);
    CHECK(s.camera.height == 512);
    CHECK(s.raster.interpolation == rt::Interpolation::affine);
    REQUIRE(s.meshes.size() == 1);
    CHECK(centre(s.meshes[0]).x == Approx(1.0f));
    CHECK(centre(s.meshes[0]).y == Approx(2.0f));
    CHECK(centre(s.meshes[0]).z == Approx(3.0f));
    CHECK(s.resolved["camera"]["width"] == 256);
    CHECK(s.resolved["raster"]["interpolation"] == "affine");
    CHECK(s.resolved["objects"][0]["translate"] == nlohmann::json({1, 2, 3}));
}

TEST_CASE("parse_override splits at the first '=' and parses JSON when it can", "[override]") {
    rt::Override o = rt::parse_override("camera.width=256");
    CHECK(o.key_path == "camera.width");
    CHECK(o.value == "256");
    o = rt::parse_override(" name = a=b");
    CHECK(o.key_path == "name");
    CHECK(o.value == " a=b");
    CHECK_THROWS_AS(rt::parse_override("camera.width"), rt::InputError);
    CHECK_THROWS_AS(rt::parse_override("=3"), rt::InputError);

    TempDir dir;
    rt::Scene s = load_text(dir, "{}", {"name=fig 15.1"});
    CHECK(s.name == "fig 15.1");  // not JSON: taken as a string
}

TEST_CASE("Built-in shapes: counts, normals, winding, uvs", "[scene][shapes]") {
    TempDir dir;
    rt::Scene s = load_text(dir, shapes_scene);
    REQUIRE(s.meshes.size() == 3);
    const rt::Mesh& plane = s.meshes[0];
    CHECK(plane.positions.size() == 9);
    CHECK(plane.indices.size() == 3 * 8);
    for (const glm::vec3& n : plane.normals) CHECK(n == glm::vec3(0, 1, 0));
    CHECK(plane.positions[0] == glm::vec3(-2, 0, -1));  // far-left corner (-x, -z) ...
    CHECK(plane.uvs[0] == glm::vec2(0, 0));             // ... is the image's top-left
    CHECK(plane.positions[8] == glm::vec3(2, 0, 1));
    CHECK(plane.uvs[8] == glm::vec2(2, 1));             // times uv_scale
    check_winding_matches_normals(plane);

    const rt::Mesh& box = s.meshes[1];
    CHECK(box.positions.size() == 24);
    CHECK(box.indices.size() == 3 * 12);
    for (std::size_t i = 0; i < box.positions.size(); ++i) {
        CHECK(glm::length(box.normals[i]) == Approx(1.0f));
        CHECK(glm::dot(box.normals[i], box.positions[i]) > 0.0f);  // outward
        CHECK(box.uvs[i].x >= 0.0f);
        CHECK(box.uvs[i].y <= 1.0f);
    }
    check_winding_matches_normals(box);
    CHECK(box.positions[0] == glm::vec3(-0.5f, 1.0f, 1.5f));  // +z face: top-left seen from the front
    CHECK(box.uvs[0] == glm::vec2(0, 0));

    const rt::Mesh& sphere = s.meshes[2];
    CHECK(sphere.positions.size() == 9 * 5);
    CHECK(sphere.indices.size() == 3 * 2 * 8 * 3);
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
        CHECK(glm::length(sphere.positions[i]) == Approx(2.0f));
        CHECK(glm::distance(sphere.normals[i], sphere.positions[i] / 2.0f) == Approx(0.0f).margin(1e-5));
    }
    check_winding_matches_normals(sphere);
    // u = 0.5, v = 0.5 (i = 4 of 8, j = 2 of 4) faces +z.
    CHECK(sphere.uvs[2 * 9 + 4] == glm::vec2(0.5f, 0.5f));
    CHECK(glm::distance(sphere.positions[2 * 9 + 4], glm::vec3(0, 0, 2)) == Approx(0.0f).margin(1e-5));
    CHECK(glm::distance(sphere.positions[2 * 9 + 6], glm::vec3(2, 0, 0)) == Approx(0.0f).margin(1e-5));  // u = 0.75: +x
}

TEST_CASE("Object transform: scale, then rotate x, y, z, then translate, normals by the inverse transpose",
          "[scene][shapes]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"objects": [
        {"type": "box", "scale": [2, 1, 1], "rotate_deg": [0, 90, 0], "translate": [0, 0, 10]},
        {"type": "sphere", "scale": [2, 1, 1], "segments": 16, "rings": 8},
        {"type": "plane", "scale": [1, -1, 1]},
        {"type": "box", "rotate_deg": [90, 90, 0]}
    ]})");
    REQUIRE(s.meshes.size() == 4);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : s.meshes[0].positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    // x scaled to [-1, 1], then rotated +90 degrees about y: x -> -z.
    CHECK(lo.x == Approx(-0.5f));
    CHECK(hi.x == Approx(0.5f));
    CHECK(lo.z == Approx(9.0f));
    CHECK(hi.z == Approx(11.0f));
    check_winding_matches_normals(s.meshes[0]);

    // The ellipsoid x^2/4 + y^2 + z^2 = 1: its normal is along (x/4, y, z).
    const rt::Mesh& e = s.meshes[1];
    for (std::size_t i = 0; i < e.positions.size(); ++i) {
        glm::vec3 p = e.positions[i];
        glm::vec3 expected = glm::normalize(glm::vec3(p.x / 4.0f, p.y, p.z));
        CHECK(glm::distance(e.normals[i], expected) == Approx(0.0f).margin(1e-4));
    }
    check_winding_matches_normals(e);

    // A mirroring scale flips the normal and the winding together.
    for (const glm::vec3& n : s.meshes[2].normals) CHECK(n == glm::vec3(0, -1, 0));
    check_winding_matches_normals(s.meshes[2]);

    // x first, then y: the +z face's normal goes (0,0,1) -> x 90 -> (0,-1,0) -> y 90 -> (0,-1,0);
    // the +y face's normal goes (0,1,0) -> (0,0,1) -> (1,0,0).
    const rt::Mesh& r = s.meshes[3];
    CHECK(glm::distance(r.normals[0], glm::vec3(0, -1, 0)) == Approx(0.0f).margin(1e-5));
    CHECK(glm::distance(r.normals[4 * 4], glm::vec3(1, 0, 0)) == Approx(0.0f).margin(1e-5));
}

TEST_CASE("The basic texturing scene (fig15_1) loads and is self-contained", "[scene]") {
    rt::Scene s = rt::load_scene(rt::test::source_dir("scenes/fig15_1_basic_texturing.json"),
                                 {rt::parse_override("camera.width=64"), rt::parse_override("camera.height=48")});
    CHECK(s.name == "fig15_1_basic_texturing");
    CHECK(s.camera.width == 64);
    CHECK(s.camera.height == 48);
    CHECK(s.meshes.size() >= 3);
    CHECK(s.textures.size() >= 2);
    CHECK(!s.lights.empty());
    for (const rt::Mesh& m : s.meshes) {
        CHECK(m.uvs.size() == m.positions.size());
        CHECK(s.materials[std::size_t(m.material)].diffuse_texture >= 0);
    }
    CHECK(s.camera.eye.y < 1.5f);  // low camera: a grazing view of the ground
}

// --- bad input ---------------------------------------------------------------------------------------------

TEST_CASE("A missing scene file", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = input_error([&] { rt::load_scene(dir.file("nope.json")); });
    CHECK(e.file == dir.file("nope.json"));
    CHECK_THAT(e.what(), Contains("no such file"));
}

TEST_CASE("Malformed JSON names its line", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = load_error(dir, "{\n  \"camera\": {\n    \"width\": 256,\n  },\n  \"ambient\": [0, 0, 0]\n}\n");
    CHECK(e.file == dir.file("scene.json"));
    CHECK(e.line == 4);  // the '}' after the trailing comma
    CHECK_THAT(e.what(), Contains("malformed JSON"));
    CHECK_THAT(e.what(), Contains("scene.json:4:"));

    e = load_error(dir, "{\n\"name\": \"x\"\n\"camera\": {}}");
    CHECK(e.line == 3);
    e = load_error(dir, "[1, 2]");
    CHECK_THAT(e.what(), Contains("expected the scene document"));
}

TEST_CASE("Comments are allowed in scene files", "[scene]") {
    TempDir dir;
    rt::Scene s = load_text(dir, "{\n  // the camera\n  \"camera\": {\"width\": 8} /* small */\n}\n");
    CHECK(s.camera.width == 8);
}

TEST_CASE("Unknown keys name the key path, the line and the allowed keys", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = load_error(dir, "{\n  \"camera\": {\n    \"widht\": 256\n  }\n}\n");
    CHECK(e.key_path == "camera.widht");
    CHECK(e.line == 3);
    CHECK_THAT(e.what(), Contains("unknown key"));
    CHECK_THAT(e.what(), Contains("fov_y_deg"));  // the allowed keys are listed

    e = load_error(dir, "{\"objects\": [{\"type\": \"plane\"},\n {\"type\": \"sphere\",\n \"size\": [1, 1, 1]}]}");
    CHECK(e.key_path == "objects.1.size");
    CHECK(e.line == 3);
    CHECK_THAT(e.what(), Contains("sphere object"));
    CHECK_THAT(e.what(), Contains("radius"));

    e = load_error(dir, "{\"shadows\": true}");
    CHECK(e.key_path == "shadows");
}

TEST_CASE("Wrong types", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = load_error(dir, "{\n\"camera\": {\"width\": \"abc\"}}");
    CHECK(e.key_path == "camera.width");
    CHECK(e.line == 2);
    CHECK_THAT(e.what(), Contains("camera.width: expected a positive integer, got \"abc\""));
    CHECK(load_error(dir, R"({"camera": {"width": 2.5}})").key_path == "camera.width");
    CHECK(load_error(dir, R"({"camera": {"eye": [1, 2]}})").key_path == "camera.eye");
    CHECK(load_error(dir, R"({"camera": []})").key_path == "camera");
    CHECK(load_error(dir, R"({"objects": {}})").key_path == "objects");
    CHECK(load_error(dir, R"({"materials": [{"name": "m", "double_sided": "yes"}]})").key_path == "materials.0.double_sided");
    CHECK(load_error(dir, R"({"objects": [{}]})").key_path == "objects.0.type");  // required
}

TEST_CASE("Out-of-range values", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = load_error(dir, R"({"camera": {"fov_y_deg": 200}})");
    CHECK(e.key_path == "camera.fov_y_deg");
    CHECK_THAT(e.what(), Contains("must be in [0.01, 179], got 200"));
    CHECK(load_error(dir, R"({"camera": {"near": 0}})").key_path == "camera.near");
    CHECK(load_error(dir, R"({"camera": {"near": 5, "far": 2}})").key_path == "camera.far");
    CHECK(load_error(dir, R"({"camera": {"width": 0}})").key_path == "camera.width");
    CHECK(load_error(dir, R"({"camera": {"height": 20000}})").key_path == "camera.height");
    CHECK(load_error(dir, R"({"camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}})").key_path == "camera.target");
    CHECK(load_error(dir, R"({"camera": {"eye": [0, 5, 0]}})").key_path == "camera.up");  // parallel to the view
    CHECK(load_error(dir, R"({"materials": [{"name": "m", "shininess": -1}]})").key_path == "materials.0.shininess");
    CHECK(load_error(dir, R"({"ambient": [0, -1, 0]})").key_path == "ambient.1");
    CHECK(load_error(dir, R"({"textures": [{"name": "t", "type": "checkerboard", "resolution": 0}]})").key_path ==
          "textures.0.resolution");
    CHECK(load_error(dir, R"({"objects": [{"type": "box", "scale": [1, 0, 1]}]})").key_path == "objects.0.scale.1");
    CHECK(load_error(dir, R"({"lights": [{"type": "spot", "inner_cone_deg": 50, "outer_cone_deg": 40}]})").key_path ==
          "lights.0.inner_cone_deg");
}

TEST_CASE("Unknown enum strings list the allowed values", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = load_error(dir, R"({"materials": [{"name": "m", "filter": "cubic"}]})");
    CHECK(e.key_path == "materials.0.filter");
    CHECK_THAT(e.what(), Contains("unknown value \"cubic\"; allowed: trilinear, bilinear, nearest"));
    e = load_error(dir, R"({"objects": [{"type": "cone"}]})");
    CHECK(e.key_path == "objects.0.type");
    CHECK_THAT(e.what(), Contains("plane, box, sphere, gltf"));
    CHECK(load_error(dir, "{}", {"raster.interpolation=linear"}).key_path == "raster.interpolation");
}

TEST_CASE("References to unknown names", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = load_error(dir, "{\"materials\": [{\"name\": \"floor\"}],\n"
                                       " \"objects\": [{\"type\": \"box\", \"material\": \"floor\"},\n"
                                       "   {\"type\": \"box\",\n    \"material\": \"nope\"}]}");
    CHECK(e.key_path == "objects.1.material");
    CHECK(e.line == 4);
    CHECK_THAT(e.what(), Contains("unknown material \"nope\"; defined: floor"));
    e = load_error(dir, R"({"materials": [{"name": "m", "diffuse_texture": "t"}]})");
    CHECK(e.key_path == "materials.0.diffuse_texture");
    e = load_error(dir, R"({"materials": [{"name": "m"}, {"name": "m"}]})");
    CHECK(e.key_path == "materials.1.name");
    CHECK_THAT(e.what(), Contains("duplicate"));
}

TEST_CASE("Overrides of unknown keys or indices are blamed on the override", "[scene][errors][override]") {
    TempDir dir;
    rt::InputError e = load_error(dir, R"({"objects": [{"type": "box"}]})", {"camera.widht=3"});
    CHECK(e.key_path == "camera.widht");
    CHECK(e.file.empty());
    CHECK_THAT(e.what(), Contains("unknown key"));
    CHECK_THAT(e.what(), Contains("--set camera.widht=3"));

    e = load_error(dir, R"({"objects": [{"type": "box"}]})", {"objects.3.translate=[1,2,3]"});
    CHECK(e.key_path == "objects.3");
    CHECK_THAT(e.what(), Contains("out of range"));
    e = load_error(dir, "{}", {"lights.0.intensity=2"});
    CHECK(e.key_path == "lights.0");
    e = load_error(dir, "{}", {"camera.width=abc"});
    CHECK(e.key_path == "camera.width");
    CHECK_THAT(e.what(), Contains("expected a positive integer, got \"abc\""));
    e = load_error(dir, "{}", {"camera.width.x=1"});  // into a number
    CHECK(e.key_path == "camera.width");
    e = load_error(dir, "{}", {"shadow.map_size=2048"});
    CHECK(e.key_path == "shadow");
    CHECK_THAT(e.what(), Contains("unknown key"));
}

TEST_CASE("Missing texture and glTF files are named with the key that names them", "[scene][errors]") {
    TempDir dir;
    rt::InputError e = load_error(dir, "{\"textures\": [\n  {\"name\": \"logo\", \"type\": \"image\", \"file\": \"logo.png\"}]}");
    CHECK(e.file == dir.file("scene.json"));
    CHECK(e.key_path == "textures.0.file");
    CHECK(e.line == 2);
    CHECK_THAT(e.what(), Contains("logo.png"));
    e = load_error(dir, R"({"objects": [{"type": "gltf", "file": "model.gltf"}]})");
    CHECK(e.key_path == "objects.0.file");
    CHECK_THAT(e.what(), Contains("model.gltf"));
}

TEST_CASE("A light's shadow map parameters: defaults, values, --set overrides and bad values", "[scene][shadow]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"lights": [{"cast_shadows": true},
      {"type": "spot", "shadow": {"map_size": 512, "bias": 0.01, "slope_bias": 2, "normal_offset": 0,
                                  "pcf_radius": 2, "filter": "bilinear", "near": 0.5}}]})",
                            {"lights.0.shadow.map_size=2048", "lights.0.shadow.filter=none"});
    REQUIRE(s.lights.size() == 2);
    CHECK(s.lights[0].cast_shadows);
    CHECK(s.lights[0].shadow.map_size == 2048);
    CHECK(s.lights[0].shadow.filter == rt::ShadowFilter::none);
    CHECK(s.lights[0].shadow.bias == 0.002f);  // defaults
    CHECK(s.lights[0].shadow.slope_bias == 1.0f);
    CHECK(s.lights[0].shadow.normal_offset == 0.5f);
    CHECK(s.lights[0].shadow.pcf_radius == 1);
    CHECK(s.lights[0].shadow.near == 0.0f);
    CHECK_FALSE(s.lights[1].cast_shadows);
    CHECK(s.lights[1].shadow.map_size == 512);
    CHECK(s.lights[1].shadow.bias == 0.01f);
    CHECK(s.lights[1].shadow.slope_bias == 2.0f);
    CHECK(s.lights[1].shadow.normal_offset == 0.0f);
    CHECK(s.lights[1].shadow.pcf_radius == 2);
    CHECK(s.lights[1].shadow.filter == rt::ShadowFilter::bilinear);
    CHECK(s.lights[1].shadow.near == 0.5f);
    CHECK(s.resolved["lights"][0]["shadow"]["map_size"] == 2048);

    CHECK(load_error(dir, R"({"lights": [{}]})", {"lights.0.shadow.map_size=3"}).key_path == "lights.0.shadow.map_size");
    CHECK(load_error(dir, R"({"lights": [{"shadow": {"bias": -1}}]})").key_path == "lights.0.shadow.bias");
    CHECK(load_error(dir, R"({"lights": [{"shadow": {"filter": "pcss"}}]})").key_path == "lights.0.shadow.filter");
    CHECK(load_error(dir, R"({"lights": [{"shadow": {"size": 4}}]})").key_path == "lights.0.shadow.size");
}

TEST_CASE("A projector: defaults, values, direction instead of target, --set overrides and bad values",
          "[scene][projector]") {
    TempDir dir;
    const std::string textures = R"("textures": [{"name": "slide", "type": "checkerboard", "resolution": 16, "checks": 4}])";
    rt::Scene s = load_text(dir, "{" + textures + R"(, "projectors": [{"image": "slide"},
      {"name": "p", "position": [1, 2, 3], "direction": [0, 0, -2], "fov_y_deg": 60, "aspect": 2, "image": "slide",
       "intensity": 3, "back_projection": true}]})",
                            {"projectors.0.divide=per_vertex"});
    REQUIRE(s.projectors.size() == 2);
    CHECK(s.projectors[0].name == "perspective_0");
    CHECK(s.projectors[0].image == 0);
    CHECK(s.projectors[0].divide == rt::ProjectorDivide::per_vertex);
    CHECK(s.projectors[0].position == glm::vec3(0.0f, 4.0f, 4.0f));  // defaults
    CHECK(s.projectors[0].target == glm::vec3(0.0f));
    CHECK(s.projectors[0].fov_y_deg == 30.0f);
    CHECK(s.projectors[0].intensity == 10.0f);
    CHECK_FALSE(s.projectors[0].back_projection);
    CHECK(s.projectors[1].target == glm::vec3(1.0f, 2.0f, 2.0f));  // position + unit direction
    CHECK(s.projectors[1].aspect == 2.0f);
    CHECK(s.projectors[1].divide == rt::ProjectorDivide::per_fragment);
    CHECK(s.projectors[1].back_projection);
    CHECK(s.resolved["projectors"][0]["divide"] == "per_vertex");

    auto bad = [&](const std::string& projector, const std::vector<std::string>& sets = {}) {
        return load_error(dir, "{" + textures + R"(, "projectors": [)" + projector + "]}", sets).key_path;
    };
    CHECK(bad(R"({})") == "projectors.0.image");
    CHECK(bad(R"({"image": "nope"})") == "projectors.0.image");
    CHECK(bad(R"({"image": "slide", "fov_y_deg": 180})") == "projectors.0.fov_y_deg");
    CHECK(bad(R"({"image": "slide", "aspect": 0})") == "projectors.0.aspect");
    CHECK(bad(R"({"image": "slide", "intensity": -1})") == "projectors.0.intensity");
    CHECK(bad(R"({"image": "slide"})", {"projectors.0.divide=per_pixel"}) == "projectors.0.divide");
    CHECK(bad(R"({"image": "slide", "back_projection": 1})") == "projectors.0.back_projection");
    CHECK(bad(R"({"image": "slide", "position": [0, 0, 0], "target": [0, 0, 0]})") == "projectors.0.target");
    CHECK(bad(R"({"image": "slide", "direction": [0, 1, 0]})") == "projectors.0.up");
    CHECK(bad(R"({"image": "slide", "direction": [0, 0, 0]})") == "projectors.0.direction");
    CHECK(bad(R"({"image": "slide", "zoom": 2})") == "projectors.0.zoom");
}

TEST_CASE("height field from an image: loaded as data and refused without its file", "[core][scene][normal_map]") {
    TempDir dir;
    rt::Image ramp(8, 4, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 8; ++i) ramp.rgba[ramp.index(i, j)] = glm::vec4(glm::vec3(float(i) / 7.0f), 1.0f);
    rt::write_image(dir.file("heights.exr"), ramp);
    const std::string object = R"({"camera": {"width": 8, "height": 8}, "objects": [{"type": "height_field", )"
                               R"("size": [1, 1], "amplitude": 0.5, "fine_subdivisions": 8, )";
    rt::Scene loaded = load_text(dir, object + R"("pattern": "image", "image": "heights.exr"}]})");
    CHECK(loaded.meshes.empty());  // plain data: the renderers build the meshes
    REQUIRE(loaded.height_fields.size() == 1);
    rt::Scene s = rt::with_height_field_geometry(loaded, rt::GeometryFor::truth);
    REQUIRE(s.meshes.size() == 1);
    const rt::Mesh* fine = &s.meshes[0];
    // the fine mesh's vertices sit at h = 0.5 g(u): the ramp rises along +x. At the edge u = 0, half a texel
    // outside the first centre, the clamped samples (0, 0, 0, 1/7) at t = 1/2 give Catmull-Rom's overshoot
    // w3 / 7 = (1/2)(1/8 - 1/4) / 7, so h = -0.5 * 0.0625 / 7; symmetrically 0.5 + 0.5 * 0.0625 / 7 at u = 1.
    float lowest = 1.0f, highest = -1.0f;
    for (const glm::vec3& q : fine->positions) lowest = std::min(lowest, q.y), highest = std::max(highest, q.y);
    CHECK(lowest == Approx(-0.5 * 0.0625 / 7.0).margin(1e-6));
    CHECK(highest == Approx(0.5 + 0.5 * 0.0625 / 7.0).margin(1e-6));
    CHECK(load_error(dir, object + R"("pattern": "image"}]})").key_path == "objects.0.pattern");
    CHECK(load_error(dir, object + R"("image": "heights.exr"}]})").key_path == "objects.0.image");
    CHECK(load_error(dir, object + R"("pattern": "image", "image": "missing.exr"}]})").key_path == "objects.0.image");
}

TEST_CASE("Every enum a scene names reads back as the value its name table gives, and the schema allows exactly those names", "[scene][enums]") {
    TempDir dir;
    for (const auto& [value, name] : rt::wrap_names) {
        INFO(name);
        rt::Scene s = load_text(dir, std::string(R"({"materials": [{"name": "m", "wrap_u": ")") + name + R"("}]})");
        CHECK(s.materials[0].sampler.wrap_u == value);
        CHECK(std::string(rt::name_of(rt::wrap_names, value)) == name);
    }
    for (const auto& [value, name] : rt::shadow_filter_names) {
        INFO(name);
        rt::Scene s = load_text(dir, std::string(R"({"lights": [{"type": "point", "shadow": {"filter": ")") + name + R"("}}]})");
        CHECK(s.lights[0].shadow.filter == value);
    }
    for (const auto& [value, name] : rt::interpolation_names) {
        INFO(name);
        CHECK(load_text(dir, "{}", {std::string("raster.interpolation=") + name}).raster.interpolation == value);
    }
    // The allowed values in a message are the table's, in its order.
    CHECK_THAT(load_error(dir, R"({"reflection": {"mode": "none"}})").what(),
               Contains("allowed: single_viewpoint, box_projected"));
    // A name the schema let through but no table has is a bug (exit 5), never a silent default.
    CHECK_THROWS_AS(rt::enum_of(rt::filter_names, "cubic"), std::logic_error);
    CHECK_FALSE(rt::find_enum(rt::light_type_names, "area").has_value());
}

TEST_CASE("A bound key's default is its struct member's, written in the document as the docs write it", "[scene][bindings]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"materials": [{"name": "m"}], "lights": [{"type": "spot"}]})");
    const rt::ShadowMapParams shadow;
    const rt::Material material;
    CHECK(s.lights[0].shadow.bias == shadow.bias);
    CHECK(s.lights[0].shadow.normal_offset == shadow.normal_offset);
    CHECK(s.materials[0].shininess == material.shininess);
    CHECK(s.materials[0].sampler.filter == material.sampler.filter);
    CHECK(s.reflection.near == rt::ReflectionParams{}.near);
    // The float members' defaults appear as their shortest decimals (0.002, not 0.0020000000949949026).
    CHECK(s.resolved["lights"][0]["shadow"]["bias"].get<double>() == 0.002);
    CHECK(s.resolved["reflection"]["near"].get<double>() == 0.01);
    CHECK(s.resolved["compare"]["threshold"].get<double>() == 0.001);
    CHECK(s.resolved["ambient"] == nlohmann::json({0.05, 0.05, 0.05}));
    CHECK(s.resolved["materials"][0]["filter"] == "trilinear");
    CHECK(s.resolved["lights"][0]["shadow"]["map_size"].is_number_integer());
}

TEST_CASE("Every bound key reaches its struct member", "[scene][bindings]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"name": "n", "ambient": [0.1, 0.2, 0.3], "background": [0.4, 0.5, 0.6],
      "camera": {"eye": [1, 2, 3], "target": [0, 0, -1], "up": [0, 2, 0], "fov_y_deg": 30, "near": 0.5, "far": 50,
                 "width": 64, "height": 48},
      "textures": [{"name": "t", "type": "checkerboard", "resolution": 8, "checks": 2}],
      "materials": [{"name": "m", "diffuse": [0.1, 0.2, 0.3], "filter": "bilinear", "wrap_u": "clamp", "wrap_v": "mirror",
                     "specular": [0.4, 0.5, 0.6], "shininess": 8, "double_sided": false, "mirror": true,
                     "reflectance": [0.7, 0.8, 0.9], "normal_texture": "t", "normal_scale": 0.5, "normal_space": "object"}],
      "lights": [{"type": "spot", "name": "L", "position": [1, 2, 3], "direction": [0, 0, -3], "color": [0.5, 0.25, 1],
                  "intensity": 7, "inner_cone_deg": 10, "outer_cone_deg": 20, "cast_shadows": true}],
      "raster": {"interpolation": "affine", "tile_size": 16},
      "reflection": {"cube_size": 64, "near": 0.02, "probe": [1, 1, 1], "mode": "box_projected",
                     "proxy_min": [-1, -2, -3], "proxy_max": [1, 2, 3]},
      "truth": {"max_depth": 2, "texture_filter": "reference"},
      "compare": {"threshold": 0.01, "heatmap_max": 0.5}})");
    CHECK(s.name == "n");
    CHECK(s.ambient == glm::vec3(0.1f, 0.2f, 0.3f));
    CHECK(s.background == glm::vec3(0.4f, 0.5f, 0.6f));
    const rt::Camera& c = s.camera;
    CHECK((c.eye == glm::vec3(1, 2, 3) && c.target == glm::vec3(0, 0, -1) && c.up == glm::vec3(0, 1, 0)));
    CHECK((c.fov_y_deg == 30.0f && c.near == 0.5f && c.far == 50.0f && c.width == 64 && c.height == 48));
    const rt::Material& m = s.materials[0];
    CHECK((m.name == "m" && m.diffuse == glm::vec3(0.1f, 0.2f, 0.3f) && m.specular == glm::vec3(0.4f, 0.5f, 0.6f)));
    CHECK((m.sampler.filter == rt::Filter::bilinear && m.sampler.wrap_u == rt::Wrap::clamp && m.sampler.wrap_v == rt::Wrap::mirror));
    CHECK((m.shininess == 8.0f && !m.double_sided && m.mirror && m.reflectance == glm::vec3(0.7f, 0.8f, 0.9f)));
    CHECK((m.normal_texture == 0 && m.diffuse_texture == -1 && m.normal_scale == 0.5f));
    CHECK((m.normal_space == rt::NormalSpace::object && m.normal_sampler.wrap_v == rt::Wrap::mirror));
    const rt::Light& l = s.lights[0];
    CHECK((l.name == "L" && l.type == rt::LightType::spot && l.position == glm::vec3(1, 2, 3)));
    CHECK((l.direction == glm::vec3(0, 0, -1) && l.color == glm::vec3(0.5f, 0.25f, 1.0f) && l.intensity == 7.0f));
    CHECK((l.inner_cone_deg == 10.0f && l.outer_cone_deg == 20.0f && l.cast_shadows));
    CHECK((s.raster.interpolation == rt::Interpolation::affine && s.raster.tile_size == 16));
    const rt::ReflectionParams& r = s.reflection;
    CHECK((r.cube_size == 64 && r.near == 0.02f && r.has_probe && r.probe == glm::vec3(1.0f)));
    CHECK((r.mode == rt::ReflectionMode::box_projected && r.has_proxy));
    CHECK((r.proxy_min == glm::vec3(-1, -2, -3) && r.proxy_max == glm::vec3(1, 2, 3)));
    CHECK((s.truth.max_depth == 2 && s.truth.texture_filter == rt::TruthTextureFilter::reference));
    CHECK((s.compare.threshold == 0.01f && s.compare.heatmap_max == 0.5f));
}

TEST_CASE("A height field's bound keys reach the meshes and the map each renderer builds from them", "[scene][bindings][normal_map]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"objects": [{"type": "height_field", "size": [2, 6], "subdivisions": 3,
      "fine_subdivisions": 5, "normal_map": {"resolution": 16, "bit_depth": 16, "filter": "nearest"}}]})");
    CHECK(s.meshes.empty());
    CHECK(s.textures.empty());
    CHECK(s.built.baked_texels == 0);
    CHECK(rt::triangle_count(s) == 2u * 3u * 3u);  // the coarse rectangle the raster draws
    rt::Scene truth = rt::with_height_field_geometry(s, rt::GeometryFor::truth);
    REQUIRE(truth.meshes.size() == 1);
    CHECK(truth.meshes[0].indices.size() == 3u * 2u * 5u * 5u);  // 2 n^2 triangles, n = fine_subdivisions
    CHECK(truth.textures.empty());
    CHECK(truth.built.fine_mesh_triangles == 2u * 5u * 5u);
    CHECK(truth.built.height_field_objects == std::vector<int>{0});
    rt::Scene raster = rt::with_height_field_geometry(s, rt::GeometryFor::raster);
    REQUIRE(raster.meshes.size() == 1);
    CHECK(raster.meshes[0].indices.size() == 3u * 2u * 3u * 3u);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : raster.meshes[0].positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    CHECK(hi - lo == glm::vec3(2.0f, 0.0f, 6.0f));
    REQUIRE(raster.textures.size() == 1);
    CHECK(raster.textures[0].levels[0].width == 16);
    CHECK(raster.materials[std::size_t(raster.meshes[0].material)].normal_sampler.filter == rt::Filter::nearest);
    CHECK(raster.built.baked_texels == 16u * 16u);
    CHECK(raster.built.fine_mesh_triangles == 0);
    // Building again is a no-op: the scene returned has no height field left.
    CHECK(rt::with_height_field_geometry(raster, rt::GeometryFor::raster).meshes.size() == 1);
}

TEST_CASE("The built-in shapes', placements' and checkerboards' keys reach the meshes and textures built from them",
          "[scene][bindings]") {
    TempDir dir;
    rt::Scene s = load_text(dir, R"({"textures": [{"name": "t", "type": "checkerboard", "resolution": 4, "checks": 2, "color_a": [1, 0, 0],
                                                   "color_b": [0, 0, 1]}],
      "objects": [{"type": "plane", "size": [2, 6], "subdivisions": 3, "uv_scale": [2, 3], "translate": [0, 1, 0]},
                  {"type": "box", "size": [1, 2, 4], "subdivisions": 2, "scale": [2, 1, 1]},
                  {"type": "sphere", "radius": 0.5, "segments": 5, "rings": 4, "rotate_deg": [0, 0, 0]},
                  {"type": "sphere"}],
      "lights": [{"type": "directional", "direction": [0, -1, 0]}, {}]})");
    // The checkerboard: 4 x 4 texels, 2 x 2 checks of 2 x 2 texels, color_a at the top left.
    const rt::Texture& t = s.textures[0];
    REQUIRE(t.levels[0].width == 4);
    CHECK(t.levels[0].texels[0] == glm::vec4(1, 0, 0, 1));
    CHECK(t.levels[0].texels[2] == glm::vec4(0, 0, 1, 1));
    REQUIRE(s.meshes.size() == 4);
    // Triangle counts of core/shapes.h: plane 2 n^2, box 12 n^2, sphere 2 segments (rings - 1).
    CHECK(s.meshes[0].indices.size() == 3u * 2u * 3u * 3u);
    CHECK(s.meshes[1].indices.size() == 3u * 12u * 2u * 2u);
    CHECK(s.meshes[2].indices.size() == 3u * 2u * 5u * 3u);
    CHECK(s.meshes[3].indices.size() == 3u * 2u * 64u * 31u);  // the sphere's defaults: 64 segments, 32 rings
    const auto extent = [](const rt::Mesh& m) {
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        return std::pair{lo, hi};
    };
    CHECK(extent(s.meshes[0]).first == glm::vec3(-1.0f, 1.0f, -3.0f));  // size [2, 6], translated up by 1
    CHECK(extent(s.meshes[0]).second == glm::vec3(1.0f, 1.0f, 3.0f));
    CHECK(extent(s.meshes[1]).second == glm::vec3(1.0f, 1.0f, 2.0f));   // size [1, 2, 4] scaled by 2 along x
    CHECK(extent(s.meshes[2]).second.y == 0.5f);                         // radius 0.5, at the north pole
    const glm::vec2 uv_max = [&] {
        glm::vec2 m(0.0f);
        for (const glm::vec2& uv : s.meshes[0].uvs) m = glm::max(m, uv);
        return m;
    }();
    CHECK(uv_max == glm::vec2(2.0f, 3.0f));
    // Light::type through the name table, "point" by default.
    CHECK(s.lights[0].type == rt::LightType::directional);
    CHECK(s.lights[1].type == rt::LightType::point);
}
