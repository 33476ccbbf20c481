// Wavefront OBJ loading (core/obj_load.h): uv orientation, MTL materials and textures, flat normals,
// triangulation, relative indices, an OBJ object in a JSON scene and an OBJ file as the scene; broken files
// written here (indices out of range, infinite numbers, a device as material library, no faces, unknown formats).
#include "core/error.h"
#include "core/image_io.h"
#include "core/obj_load.h"
#include "core/scene_load.h"
#include "tests/core/temp_dir.h"

#include <catch2/catch.hpp>

using Catch::Contains;
using rt::test::TempDir;

namespace {

// A 2 x 2 quad at y = 0 with texture coordinates and a normal (object "ground", material "checks", a 4 x 4 PNG),
// and a triangle in z = 0 without normals (object "tri", material "red").
std::string write_model(const TempDir& dir) {
    rt::write_image(dir.file("tex.png"), rt::Image(4, 4, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
    dir.write("model.mtl", "newmtl checks\nKd 1 1 1\nmap_Kd tex.png\n"
                           "newmtl red\nKd 0.8 0.1 0.1\nKs 0.2 0.3 0.4\nNs 16\n");
    return dir.write("model.obj", "mtllib model.mtl\n"
                                  "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\n"
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 1 0\n"
                                  "o ground\nusemtl checks\nf 4/1/1 3/2/1 2/3/1 1/4/1\n"
                                  "o tri\nusemtl red\nf -3 -2 -1\n");
}

const rt::Mesh& mesh_named(const rt::ModelAsset& a, const std::string& name) {
    for (const rt::Mesh& m : a.meshes)
        if (m.name == name) return m;
    FAIL("no mesh named " << name);
    throw std::logic_error("unreachable");
}

std::string obj_error(const std::string& path) {
    try {
        rt::load_obj(path);
    } catch (const rt::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("OBJ: meshes per object and material, v flipped to the top-row origin, MTL colours and textures", "[core][obj]") {
    TempDir dir;
    const rt::ModelAsset a = rt::load_obj(write_model(dir));
    REQUIRE(a.meshes.size() == 2);
    const rt::Mesh& ground = mesh_named(a, "ground");
    CHECK(ground.indices.size() == 6);  // the quad, fan-triangulated
    CHECK(ground.positions.size() == 4);  // corners shared: each has one position, normal and uv
    for (std::size_t i = 0; i < ground.positions.size(); ++i) {
        const glm::vec3 p = ground.positions[i];
        // f 4/1 3/2 2/3 1/4: v4 (-1, 0, 1) has vt (0, 0), the image's bottom-left, our uv (0, 1)
        if (p == glm::vec3(-1, 0, 1)) CHECK(ground.uvs[i] == glm::vec2(0.0f, 1.0f));
        if (p == glm::vec3(1, 0, -1)) CHECK(ground.uvs[i] == glm::vec2(1.0f, 0.0f));  // vt (1, 1)
        CHECK(ground.normals[i] == glm::vec3(0.0f, 1.0f, 0.0f));
    }
    REQUIRE(ground.material >= 0);
    const rt::Material& checks = a.materials[std::size_t(ground.material)];
    CHECK(checks.name == "checks");
    REQUIRE(checks.diffuse_texture == 0);
    CHECK(a.textures[0].levels[0].width == 4);
    const rt::Mesh& tri = mesh_named(a, "tri");
    CHECK(tri.positions.size() == 3);
    for (const glm::vec3& n : tri.normals) CHECK(n == glm::vec3(0.0f, 0.0f, 1.0f));  // flat: counter-clockwise from +z
    const rt::Material& red = a.materials[std::size_t(tri.material)];
    CHECK(red.diffuse == glm::vec3(0.8f, 0.1f, 0.1f));
    CHECK(red.specular == glm::vec3(0.2f, 0.3f, 0.4f));
    CHECK(red.shininess == 16.0f);
    CHECK(red.diffuse_texture == -1);
}

TEST_CASE("OBJ: as an object of a JSON scene and as the whole scene", "[core][obj]") {
    TempDir dir;
    write_model(dir);
    const std::string scene = dir.write("scene.json", R"({"objects": [{"name": "m", "type": "obj", "file": "model.obj",
        "translate": [0, 2, 0]}], "lights": [{"name": "sun", "type": "directional", "direction": [0, -1, 0]}]})");
    const rt::Scene s = rt::load_scene(scene);
    REQUIRE(s.meshes.size() == 2);
    CHECK(s.materials[std::size_t(s.meshes[0].material)].name == "m/checks");
    CHECK(s.meshes[0].positions[0].y == 2.0f);
    const rt::Scene whole = rt::load_scene(dir.file("model.obj"));
    CHECK(whole.meshes.size() == 2);
    CHECK(whole.lights.size() == 1);  // the headlight at the eye
    CHECK(whole.lights[0].name == "headlight");
    CHECK(whole.camera.target == glm::vec3(0.0f, 0.5f, 0.0f));  // the bounds' centre, framed from +z
}

TEST_CASE("OBJ: broken files are input errors naming the file and what is wrong", "[core][obj]") {
    TempDir dir;
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    CHECK_THAT(obj_error(dir.write("a.obj", tri + "f 1 2 9\n")), Contains("shapes.0.faces.0") && Contains("vertex index 9"));
    CHECK_THAT(obj_error(dir.write("b.obj", tri + "vt 0 0\nf 1/1 2/5 3/1\n")), Contains("texture coordinate index 5"));
    CHECK_THAT(obj_error(dir.write("c.obj", "v 1e400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")), Contains("v: element 0 is not finite"));
    // The third vt's u: coordinate 4 of two per element, element 2.
    CHECK_THAT(obj_error(dir.write("c2.obj", tri + "vt 0 0\nvt 1 0\nvt 1e400 1\nf 1/1 2/2 3/3\n")),
               Contains("vt: element 2 is not finite"));
    CHECK_THAT(obj_error(dir.write("d.obj", "mtllib /dev/zero\n" + tri + "f 1 2 3\n")),
               Contains("mtllib") && Contains("not a regular file"));
    CHECK_THAT(obj_error(dir.write("e.obj", tri)), Contains("no triangles"));
    dir.write("f.mtl", "newmtl m\nmap_Kd missing.png\n");
    CHECK_THAT(obj_error(dir.write("f.obj", "mtllib f.mtl\n" + tri + "usemtl m\nf 1 2 3\n")),
               Contains("materials.0.map_Kd") && Contains("missing.png"));
    CHECK_THAT(obj_error(dir.file("absent.obj")), Contains("no such file"));
}

TEST_CASE("a scene file of an unknown format says which formats are read", "[core][obj]") {
    TempDir dir;
    const std::string ply = dir.write("model.ply", "ply\nformat ascii 1.0\n");
    try {
        rt::load_scene(ply);
        FAIL("no error");
    } catch (const rt::InputError& e) {
        CHECK_THAT(std::string(e.what()), Contains("unknown scene format '.ply'") && Contains(".gltf") && Contains(".obj") &&
                                              Contains(".json"));
    }
}
