// glTF loading: public sample models (counts, node transforms, uv orientation, textures, samplers), a glTF
// file as the scene (camera, KHR_lights_punctual), and broken files written here (accessor bounds, indices).
#include "core/error.h"
#include "core/gltf_load.h"
#include "core/image_io.h"
#include "core/scene_load.h"
#include "tests/core/temp_dir.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cstring>

using Catch::Contains;
using rt::test::TempDir;

namespace {

const rt::Mesh& mesh_named(const rt::ModelAsset& a, const std::string& name) {
    for (const rt::Mesh& m : a.meshes)
        if (m.name == name) return m;
    FAIL("no mesh named " << name);
    throw std::logic_error("unreachable");
}

struct Box3 {
    glm::vec3 lo{1e30f}, hi{-1e30f};
};

Box3 bounds(const rt::Mesh& m) {
    Box3 b;
    for (const glm::vec3& p : m.positions) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
    return b;
}

// The uv of the mesh vertex nearest to `p`.
glm::vec2 uv_near(const rt::Mesh& m, glm::vec3 p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < m.positions.size(); ++i)
        if (glm::distance(m.positions[i], p) < glm::distance(m.positions[best], p)) best = i;
    CHECK(glm::distance(m.positions[best], p) < 1e-3f);
    return m.uvs[best];
}

std::size_t triangles(const rt::ModelAsset& a) {
    std::size_t n = 0;
    for (const rt::Mesh& m : a.meshes) n += m.indices.size() / 3;
    return n;
}

// --- small glTF files written by the tests -------------------------------------------------------------

// A triangle's buffer: 3 float positions (36 bytes) then 3 uint16 indices (6 bytes, padded to 8).
std::string triangle_bin(std::uint16_t last_index) {
    float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::uint16_t idx[4] = {0, 1, last_index, 0};
    std::string bytes(44, '\0');
    std::memcpy(bytes.data(), pos, 36);
    std::memcpy(bytes.data() + 36, idx, 8);
    return bytes;
}

// The glTF JSON for that buffer; `index_count` is the indices accessor's count (3 is right).
std::string triangle_gltf(int index_count, const std::string& extra_nodes = "", const std::string& extensions = "") {
    return R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0)" + std::string(extra_nodes.empty() ? "" : ", 1, 2") + R"(]}],
  "nodes": [{"mesh": 0, "name": "tri", "translation": [0, 0, -2]})" + extra_nodes + R"(],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 1, "componentType": 5123, "count": )" + std::to_string(index_count) + R"(, "type": "SCALAR"}
  ],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 6}
  ],
  "buffers": [{"byteLength": 44, "uri": "tri.bin"}])" + extensions + R"(
})";
}

std::string write_triangle(const TempDir& dir, int index_count, std::uint16_t last_index) {
    dir.write("tri.bin", triangle_bin(last_index));
    return dir.write("tri.gltf", triangle_gltf(index_count));
}

rt::InputError gltf_error(const std::string& path) {
    try {
        rt::load_gltf(path);
    } catch (const rt::InputError& e) {
        return e;
    }
    FAIL("expected an InputError from " << path);
    throw std::logic_error("unreachable");
}

} // namespace

TEST_CASE("BoxTextured: counts, node matrix, uvs, texture and sampler", "[gltf]") {
    const std::string file = "gltf/BoxTextured/glTF/BoxTextured.gltf";
    if (!rt::test::have_shared_data(file)) return;
    rt::ModelAsset a = rt::load_gltf(rt::test::shared_data(file));
    REQUIRE(a.meshes.size() == 1);
    const rt::Mesh& m = a.meshes[0];
    CHECK(m.positions.size() == 24);
    CHECK(m.indices.size() == 36);
    // The root node's matrix (columns (1,0,0), (0,0,-1), (0,1,0)) maps (x, y, z) to (x, z, -y):
    // vertex 0 at (-0.5, -0.5, 0.5) in the file lands at (-0.5, 0.5, 0.5), its normal (0, 0, 1) at (0, 1, 0).
    CHECK(m.positions[0] == glm::vec3(-0.5f, 0.5f, 0.5f));
    CHECK(glm::distance(m.normals[0], glm::vec3(0, 1, 0)) == Approx(0.0f).margin(1e-6));
    CHECK(m.uvs[0] == glm::vec2(6.0f, 0.0f));
    Box3 b = bounds(m);
    CHECK(b.lo == glm::vec3(-0.5f));
    CHECK(b.hi == glm::vec3(0.5f));

    REQUIRE(a.materials.size() == 1);
    const rt::Material& mat = a.materials[0];
    CHECK(mat.name == "Texture");
    CHECK(mat.diffuse == glm::vec3(1.0f));  // baseColorFactor absent: 1
    CHECK_FALSE(mat.double_sided);
    CHECK(mat.sampler.wrap_u == rt::Wrap::repeat);
    CHECK(mat.sampler.wrap_v == rt::Wrap::repeat);
    CHECK(mat.sampler.filter == rt::Filter::trilinear);  // NEAREST_MIPMAP_LINEAR
    REQUIRE(mat.diffuse_texture == 0);
    REQUIRE(a.textures.size() == 1);
    const rt::MipLevel& level = a.textures[0].levels[0];
    CHECK(level.width == 256);
    CHECK(level.height == 256);
    CHECK(a.textures[0].levels.back().width == 1);

    // Decoded from sRGB: the same texels as OpenImageIO's stored values run through srgb_to_linear.
    rt::Image stored = rt::read_image(rt::test::shared_data("gltf/BoxTextured/glTF/CesiumLogoFlat.png"),
                                      rt::Decode::as_stored);
    for (int k = 0; k < 256; k += 37) {
        glm::vec4 t = level.texels[std::size_t(k) * 256 + std::size_t(255 - k)];
        glm::vec4 s = stored.at(255 - k, k);
        CHECK(t.r == Approx(rt::srgb_to_linear(s.r)).margin(1e-6));
        CHECK(t.b == Approx(rt::srgb_to_linear(s.b)).margin(1e-6));
        CHECK(t.a == 1.0f);
    }
    CHECK(a.lights.empty());
    CHECK_FALSE(a.camera.has_value());
}

TEST_CASE("TextureCoordinateTest: uv (0, 0) is the image's top-left", "[gltf]") {
    const std::string file = "gltf/TextureCoordinateTest/glTF/TextureCoordinateTest.gltf";
    if (!rt::test::have_shared_data(file)) return;
    rt::ModelAsset a = rt::load_gltf(rt::test::shared_data(file));
    CHECK(a.meshes.size() == 5);
    CHECK(triangles(a) == 10);
    const rt::Mesh& top_left = mesh_named(a, "TopLeftObj");
    CHECK(top_left.positions.size() == 4);
    // Its top-left corner in space carries uv (0, 0), its bottom-right corner (0.4, 0.4): v grows downwards.
    glm::vec2 corner = uv_near(top_left, {-1.2f, 1.2f, 0.0f});
    CHECK(corner.x == Approx(0.0f).margin(1e-6));
    CHECK(corner.y == Approx(0.0f).margin(1e-6));
    glm::vec2 inner = uv_near(top_left, {-0.2f, 0.2f, 0.0f});
    CHECK(inner.x == Approx(0.4f).margin(1e-6));
    CHECK(inner.y == Approx(0.4f).margin(1e-6));
    CHECK(uv_near(mesh_named(a, "TopRightObj"), {1.2f, 1.2f, 0.0f}).x == Approx(1.0f).margin(1e-6));
    CHECK(mesh_named(a, "BackPlane").uvs.empty());

    // Four materials share one image: decoded once. An empty sampler: repeat, filter left to us (trilinear).
    REQUIRE(a.textures.size() == 1);
    CHECK(a.textures[0].levels[0].width == 512);
    CHECK(a.textures[0].levels[0].height == 512);
    REQUIRE(a.materials.size() == 5);
    CHECK(a.materials[0].diffuse_texture == -1);
    CHECK(a.materials[0].diffuse.r == Approx(0.16f));
    CHECK(a.materials[3].name == "TopLeftMat");
    CHECK(a.materials[3].diffuse == glm::vec3(0.8f, 0.8f, 0.0f));
    CHECK(a.materials[3].diffuse_texture == 0);
    CHECK(a.materials[3].double_sided);
    CHECK(a.materials[3].sampler.wrap_u == rt::Wrap::repeat);
    CHECK(a.materials[3].sampler.filter == rt::Filter::trilinear);
}

TEST_CASE("OrientationTest: quaternion and matrix nodes turn each arrow to its target", "[gltf]") {
    const std::string file = "gltf/OrientationTest/glTF/OrientationTest.gltf";
    if (!rt::test::have_shared_data(file)) return;
    rt::ModelAsset a = rt::load_gltf(rt::test::shared_data(file));
    CHECK(a.meshes.size() == 13);
    CHECK(triangles(a) == 524);
    Box3 cube = bounds(mesh_named(a, "BaseCube"));
    CHECK(cube.lo.x == Approx(-5.0f));
    CHECK(cube.hi.y == Approx(5.0f));
    // Bounds known from the node transforms: an arrow's thickness (|x| <= 0.33065 in ArrowMeshX1's own
    // space) is unchanged by ArrowX1's rotation about x, then moved by its translation (5, 0, 0); likewise
    // ArrowY2's matrix rotates about y and translates by (0, -5, 0), and ArrowZ1 rotates about z then moves
    // to z = 5.
    Box3 x1 = bounds(mesh_named(a, "ArrowX1"));
    CHECK(x1.lo.x == Approx(4.66935f).margin(1e-4));
    CHECK(x1.hi.x == Approx(5.33065f).margin(1e-4));
    CHECK(x1.hi.y == Approx(2.45746f).margin(1e-4));
    CHECK(x1.lo.z == Approx(-1.72073f).margin(1e-4));
    Box3 y2 = bounds(mesh_named(a, "ArrowY2"));
    CHECK(y2.lo.y == Approx(-5.33065f).margin(1e-4));
    CHECK(y2.hi.y == Approx(-4.66935f).margin(1e-4));
    CHECK(y2.hi.z == Approx(2.93444f).margin(1e-4));
    Box3 z1 = bounds(mesh_named(a, "ArrowZ1"));
    CHECK(z1.lo.z == Approx(4.66935f).margin(1e-4));
    CHECK(z1.hi.z == Approx(5.33065f).margin(1e-4));
    CHECK(z1.hi.y == Approx(2.89778f).margin(1e-4));
    // Each arrow's farthest vertex from its node's origin points at the target of the same colour (a
    // transposed rotation would miss by some 70 degrees).
    struct Arrow {
        const char* name;
        glm::vec3 origin;
    };
    for (Arrow arrow : {Arrow{"X1", {5, 0, 0}}, Arrow{"X2", {-5, 0, 0}}, Arrow{"Y1", {0, 5, 0}},
                        Arrow{"Y2", {0, -5, 0}}, Arrow{"Z1", {0, 0, 5}}, Arrow{"Z2", {0, 0, -5}}}) {
        const rt::Mesh& m = mesh_named(a, std::string("Arrow") + arrow.name);
        glm::vec3 tip = m.positions[0];
        for (const glm::vec3& p : m.positions)
            if (glm::distance(p, arrow.origin) > glm::distance(tip, arrow.origin)) tip = p;
        Box3 target = bounds(mesh_named(a, std::string("Target") + arrow.name));
        glm::vec3 to_target = 0.5f * (target.lo + target.hi) - arrow.origin;
        INFO("arrow " << arrow.name);
        CHECK(glm::dot(glm::normalize(tip - arrow.origin), glm::normalize(to_target)) > 0.98f);
    }
}

TEST_CASE("A glTF object in a JSON scene: transform on top, materials renamed, override", "[gltf][scene]") {
    const std::string file = "gltf/BoxTextured/glTF/BoxTextured.gltf";
    if (!rt::test::have_shared_data(file)) return;
    TempDir dir;
    std::string scene = dir.write("scene.json", R"({
      "materials": [{"name": "red", "diffuse": [1, 0, 0]}],
      "objects": [
        {"type": "plane"},
        {"name": "crate", "type": "gltf", "file": ")" + rt::test::shared_data(file) + R"(", "translate": [0, 0.5, 0], "scale": [2, 2, 2]},
        {"type": "gltf", "file": ")" + rt::test::shared_data(file) + R"(", "material": "red"}
      ]})");
    rt::Scene s = rt::load_scene(scene);
    REQUIRE(s.meshes.size() == 3);
    CHECK(s.object_names == std::vector<std::string>{"plane_0", "crate", "gltf_2"});
    const rt::Mesh& crate = s.meshes[1];
    CHECK(crate.object_id == 1);
    Box3 b = bounds(crate);
    CHECK(b.lo.y == Approx(-0.5f));
    CHECK(b.hi.y == Approx(1.5f));
    CHECK(crate.positions[0] == glm::vec3(-1.0f, 1.5f, 1.0f));
    const rt::Material& m = s.materials[std::size_t(crate.material)];
    CHECK(m.name == "crate/Texture");
    REQUIRE(m.diffuse_texture >= 0);
    CHECK(s.textures[std::size_t(m.diffuse_texture)].levels[0].width == 256);
    CHECK(s.materials[std::size_t(s.meshes[2].material)].name == "red");
    CHECK(s.meshes[2].object_id == 2);
}

TEST_CASE("A glTF file as the scene without a camera is framed from +z, lit by a headlight", "[gltf][scene]") {
    const std::string file = "gltf/BoxTextured/glTF/BoxTextured.gltf";
    if (!rt::test::have_shared_data(file)) return;
    rt::Scene s = rt::load_scene(rt::test::shared_data(file), {rt::parse_override("camera.width=100")});
    CHECK(s.name == "BoxTextured");
    CHECK(s.camera.width == 100);
    CHECK(s.camera.height == 512);
    CHECK(s.camera.fov_y_deg == 45.0f);
    CHECK(s.camera.target == glm::vec3(0.0f));
    CHECK(s.camera.eye.x == 0.0f);
    // The box's enclosing sphere (radius sqrt(3)/2) just fits the 45 degree view.
    CHECK(s.camera.eye.z == Approx(std::sqrt(3.0f) / 2.0f / std::sin(glm::radians(22.5f))));
    REQUIRE(s.lights.size() == 1);
    CHECK(s.lights[0].name == "headlight");
    CHECK(s.lights[0].position == s.camera.eye);
    REQUIRE(s.meshes.size() == 1);
    CHECK(s.resolved["objects"][0]["type"] == "gltf");
    CHECK(s.resolved["objects"][0]["file"] == "BoxTextured.gltf");
    CHECK(s.resolved["camera"]["width"] == 100);
}

TEST_CASE("A glTF file as the scene: its camera and KHR_lights_punctual spot light", "[gltf][scene]") {
    const std::string file = "gltf/ShadowsSpot/glTF/shadows-spot.gltf";
    if (!rt::test::have_shared_data(file)) return;
    rt::Scene s = rt::load_scene(rt::test::shared_data(file), {rt::parse_override("lights.0.intensity=5")});
    CHECK(s.camera.fov_y_deg == Approx(glm::degrees(0.39959652046304894)));
    CHECK(s.camera.near == Approx(0.1f));
    CHECK(s.camera.far == Approx(100.0f));
    CHECK(s.camera.width == 512);
    CHECK(s.camera.height == 288);  // round(512 / (16 / 9))
    CHECK(s.camera.eye == glm::vec3(20.0f, 17.5f, 20.0f));
    glm::vec3 view = glm::normalize(s.camera.target - s.camera.eye);
    CHECK(glm::dot(view, glm::normalize(-s.camera.eye)) > 0.95f);  // looks at the scene near the origin
    CHECK(s.camera.up.y > 0.5f);
    REQUIRE(s.lights.size() == 1);
    const rt::Light& l = s.lights[0];
    CHECK(l.type == rt::LightType::spot);
    CHECK(l.intensity == 5.0f);  // overridden; the file says 1000
    CHECK(glm::distance(l.position, glm::vec3(0, 5, 0)) == Approx(0.0f).margin(1e-5));
    CHECK(glm::distance(l.direction, glm::vec3(0, -1, 0)) == Approx(0.0f).margin(1e-5));  // Light_Orientation's -90 about x
    CHECK(l.inner_cone_deg == Approx(glm::degrees(0.35342918277874724)));
    CHECK(l.outer_cone_deg == Approx(22.5f));
    CHECK(s.object_names.size() == 1);
    CHECK(s.meshes.size() == 5);
}

TEST_CASE("A written glTF with camera, point light and non-indexed flat-shaded geometry", "[gltf]") {
    TempDir dir;
    dir.write("tri.bin", triangle_bin(2));
    std::string nodes = R"(,
    {"camera": 0, "translation": [0, 0, 3]},
    {"extensions": {"KHR_lights_punctual": {"light": 0}}, "translation": [1, 2, 3]})";
    std::string ext = R"(,
  "cameras": [{"type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.5}}],
  "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "color": [1, 0.5, 0.25], "intensity": 7}]}})";
    std::string path = dir.write("scene.gltf", triangle_gltf(3, nodes, ext));
    rt::Scene s = rt::load_scene(path);
    CHECK(s.camera.eye == glm::vec3(0, 0, 3));
    CHECK(glm::distance(glm::normalize(s.camera.target - s.camera.eye), glm::vec3(0, 0, -1)) < 1e-6f);
    CHECK(s.camera.fov_y_deg == Approx(glm::degrees(1.0)));
    CHECK(s.camera.near == 0.5f);
    CHECK(s.camera.far > s.camera.near);
    CHECK(s.camera.height == 512);  // no aspectRatio
    REQUIRE(s.lights.size() == 1);
    CHECK(s.lights[0].type == rt::LightType::point);
    CHECK(s.lights[0].position == glm::vec3(1, 2, 3));
    CHECK(s.lights[0].color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(s.lights[0].intensity == 7.0f);
    REQUIRE(s.meshes.size() == 1);
    const rt::Mesh& m = s.meshes[0];
    CHECK(m.positions.size() == 3);  // flat normals: one vertex per triangle corner
    CHECK(m.positions[1] == glm::vec3(1, 0, -2));
    for (const glm::vec3& n : m.normals) CHECK(n == glm::vec3(0, 0, 1));
    CHECK(s.materials[std::size_t(m.material)].name == "(default)");
}

TEST_CASE("A glTF accessor reading past its buffer view is the file's error", "[gltf][errors]") {
    TempDir dir;
    std::string path = write_triangle(dir, 30, 2);
    rt::InputError e = gltf_error(path);
    CHECK(e.file == path);
    CHECK(e.key_path == "meshes.0.primitives.0.indices");
    CHECK_THAT(e.what(), Contains("accessor 1 reads past the end"));
    CHECK(e.line == 6);  // where "indices" is in the file

    // Through load_scene, from a JSON scene that uses it: still the glTF file's error.
    std::string scene = dir.write("scene.json", R"({"objects": [{"type": "gltf", "file": "tri.gltf"}]})");
    rt::InputError e2 = [&] {
        try {
            rt::load_scene(scene);
        } catch (const rt::InputError& err) {
            return err;
        }
        FAIL("expected an InputError");
        throw std::logic_error("unreachable");
    }();
    CHECK(e2.file == path);
    CHECK(e2.key_path == "meshes.0.primitives.0.indices");
}

TEST_CASE("A glTF buffer view past the end of its buffer", "[gltf][errors]") {
    TempDir dir;
    dir.write("tri.bin", triangle_bin(2));
    std::string text = triangle_gltf(3);
    text.replace(text.find("\"byteOffset\": 36, \"byteLength\": 6"), 33, "\"byteOffset\": 40, \"byteLength\": 6");
    std::string path = dir.write("tri.gltf", text);
    rt::InputError e = gltf_error(path);
    CHECK(e.file == path);
    CHECK(e.key_path == "meshes.0.primitives.0.indices");
    CHECK_THAT(e.what(), Contains("reads past the end of buffer 0"));
}

TEST_CASE("A glTF index out of range of the vertices", "[gltf][errors]") {
    TempDir dir;
    std::string path = write_triangle(dir, 3, 5);
    rt::InputError e = gltf_error(path);
    CHECK(e.file == path);
    CHECK(e.key_path == "meshes.0.primitives.0.indices");
    CHECK_THAT(e.what(), Contains("index 5"));
    CHECK_THAT(e.what(), Contains("3 vertices"));
}

TEST_CASE("glTF references, modes and files that do not exist", "[gltf][errors]") {
    TempDir dir;
    dir.write("tri.bin", triangle_bin(2));
    std::string text = triangle_gltf(3);
    std::string bad_accessor = text;
    bad_accessor.replace(bad_accessor.find("\"POSITION\": 0"), 13, "\"POSITION\": 9");
    rt::InputError e = gltf_error(dir.write("a.gltf", bad_accessor));
    CHECK(e.key_path == "meshes.0.primitives.0.attributes.POSITION");
    CHECK_THAT(e.what(), Contains("accessor 9 does not exist"));

    std::string lines = text;
    lines.replace(lines.find("\"indices\": 1"), 12, "\"indices\": 1, \"mode\": 1");
    CHECK(gltf_error(dir.write("b.gltf", lines)).key_path == "meshes.0.primitives.0.mode");

    std::string no_bin = text;
    no_bin.replace(no_bin.find("tri.bin"), 7, "gone.bin");
    CHECK(gltf_error(dir.write("c.gltf", no_bin)).file == dir.file("c.gltf"));
    CHECK(gltf_error(dir.file("missing.gltf")).file == dir.file("missing.gltf"));
    CHECK(gltf_error(dir.write("d.gltf", "{ not json")).file == dir.file("d.gltf"));
}

TEST_CASE("NegativeScaleTest: mirroring nodes keep front faces counter-clockwise", "[gltf]") {
    const std::string file = "gltf/NegativeScaleTest/glTF/NegativeScaleTest.gltf";
    if (!rt::test::have_shared_data(file)) return;
    rt::ModelAsset a = rt::load_gltf(rt::test::shared_data(file));
    REQUIRE(!a.meshes.empty());
    std::size_t agree = 0, total = 0;
    for (const rt::Mesh& m : a.meshes) {
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            glm::vec3 p0 = m.positions[m.indices[t]], p1 = m.positions[m.indices[t + 1]], p2 = m.positions[m.indices[t + 2]];
            glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
            if (glm::length(c) < 1e-12f) continue;
            glm::vec3 n = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
            agree += glm::dot(c, n) > 0.0f ? 1 : 0;
            ++total;
        }
    }
    CHECK(total > 0);
    CHECK(agree == total);
}

TEST_CASE("A binary .glb file loads like its .gltf", "[gltf]") {
    TempDir dir;
    std::string json = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0, "scale": [2, 2, 2]}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "buffers": [{"byteLength": 44}]})";
    while (json.size() % 4) json += ' ';
    std::string bin = triangle_bin(2);
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    std::string glb = "glTF" + u32(2) + u32(std::uint32_t(12 + 8 + json.size() + 8 + bin.size())) +
                      u32(std::uint32_t(json.size())) + "JSON" + json + u32(std::uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
    rt::ModelAsset a = rt::load_gltf(dir.write("tri.glb", glb));
    REQUIRE(a.meshes.size() == 1);
    CHECK(a.meshes[0].indices.size() == 3);
    CHECK(a.meshes[0].positions[1] == glm::vec3(2, 0, 0));
}
