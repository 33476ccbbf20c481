// Embree's hits against closed forms: a tessellated unit sphere (hit distance within the tessellation bound,
// normal close to the analytic one), a single triangle (barycentrics and interpolated uv), trace modes.
#include "raytrace/embree_scene.h"
#include "raytrace/hit.h"
#include "raytrace/primary_rays.h"
#include "truth_scenes.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <cstring>

using namespace rt;

namespace {

Scene sphere_scene(int segments, int rings) {
    Scene s = test::camera_scene(64, 64);
    s.meshes.push_back(test::unit_sphere(segments, rings));
    return s;
}

} // namespace

TEST_CASE("Embree hits on a tessellated unit sphere lie within the tessellation bound", "[raytrace][embree]") {
    const int segments = 256, rings = 128;
    Scene scene = sphere_scene(segments, rings);
    EmbreeScene embree(scene);
    REQUIRE(embree.triangle_count() == std::size_t(2 * segments * (rings - 1)));
    // The mesh lies between the spheres of radius r_min and 1 (truth_scenes.h): its first hit is between their
    // closed-form first hits. float rounding of t at distance ~3: a few 1e-7.
    const double r_min = test::sphere_min_radius(segments, rings);
    const double float_slack = 2e-6;
    // Normals: vertex normals of the hit cell and the analytic normal at the exact hit are all within one cell
    // diagonal of each other, sqrt(2) * 2 pi / N, plus the offset between the two hit points.
    const double max_normal_angle = 2.0 * 2.0 * glm::pi<double>() / double(segments);

    glm::dvec3 origin = GENERATE(glm::dvec3(0.0, 0.0, 3.0), glm::dvec3(2.0, 1.5, -1.0), glm::dvec3(-0.3, -2.5, 0.4));
    glm::dvec2 offset = GENERATE(glm::dvec2(0.0, 0.0), glm::dvec2(0.31, -0.17), glm::dvec2(-0.5, 0.45));
    // Aim at a point of the plane through the centre perpendicular to the line of sight (impact parameter |offset|).
    glm::dvec3 w = glm::normalize(-origin);
    glm::dvec3 a = glm::normalize(glm::cross(w, std::abs(w.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
    glm::dvec3 b = glm::cross(w, a);
    glm::dvec3 d = glm::normalize(offset.x * a + offset.y * b - origin);

    double t_outer = test::ray_sphere(origin, d, 1.0);
    double t_inner = test::ray_sphere(origin, d, r_min);
    REQUIRE(t_inner > 0.0);
    RayHit hit = intersect1(embree, glm::vec3(origin), glm::vec3(d), 0.0f, 1e30f);
    REQUIRE(hit.hit());
    CHECK(hit.mesh == 0u);
    CHECK(double(hit.t) >= t_outer - float_slack);
    CHECK(double(hit.t) <= t_inner + float_slack);

    glm::dvec3 exact_normal = glm::normalize(origin + t_outer * d);
    glm::vec3 n = interpolate_normal(hit_triangle(scene, hit), hit.u, hit.v);
    CHECK(glm::length(n) == Approx(1.0f).margin(1e-6));
    CHECK(glm::dot(glm::dvec3(n), exact_normal) >= std::cos(max_normal_angle));
}

TEST_CASE("A ray missing the tessellated sphere reports no hit", "[raytrace][embree]") {
    Scene scene = sphere_scene(64, 32);
    EmbreeScene embree(scene);
    CHECK_FALSE(intersect1(embree, {0.0f, 0.0f, 3.0f}, glm::normalize(glm::vec3(0.5f, 0.0f, -1.0f)), 0.0f, 1e30f).hit());
    // A hit beyond tfar is no hit.
    CHECK_FALSE(intersect1(embree, {0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, 1.5f).hit());
}

TEST_CASE("Barycentric interpolation of uv on a single triangle equals the closed form", "[raytrace][hit]") {
    Scene scene = test::camera_scene(8, 8);
    Mesh tri;
    tri.positions = {{-1.0f, -0.5f, -3.0f}, {1.5f, -0.25f, -2.5f}, {0.0f, 1.0f, -3.5f}};
    tri.uvs = {{0.1f, 0.9f}, {0.8f, 0.7f}, {0.3f, 0.05f}};
    tri.indices = {0, 1, 2};
    tri.object_id = 7;
    scene.meshes.push_back(tri);
    EmbreeScene embree(scene);

    // The point with weights (w0, w1, w2) = (1 - u - v, u, v).
    const double u = 0.3, v = 0.45, w0 = 1.0 - u - v;
    glm::dvec3 p[3] = {glm::dvec3(tri.positions[0]), glm::dvec3(tri.positions[1]), glm::dvec3(tri.positions[2])};
    glm::dvec3 target = w0 * p[0] + u * p[1] + v * p[2];
    glm::dvec2 uv_exact = w0 * glm::dvec2(tri.uvs[0]) + u * glm::dvec2(tri.uvs[1]) + v * glm::dvec2(tri.uvs[2]);
    glm::vec3 origin(0.2f, -0.1f, 0.5f);
    glm::vec3 dir = glm::vec3(glm::normalize(target - glm::dvec3(origin)));

    RayHit hit = intersect1(embree, origin, dir, 0.0f, 100.0f);
    REQUIRE(hit.hit());
    CHECK(hit.triangle == 0u);
    CHECK(hit.u == Approx(u).margin(1e-5));
    CHECK(hit.v == Approx(v).margin(1e-5));
    CHECK(double(hit.t) == Approx(glm::length(target - glm::dvec3(origin))).epsilon(1e-6));

    glm::vec2 uv = interpolate_uv(hit_triangle(scene, hit), hit.u, hit.v);
    CHECK(uv.x == Approx(uv_exact.x).margin(1e-5));
    CHECK(uv.y == Approx(uv_exact.y).margin(1e-5));
    // With Embree's own u, v the interpolation is exact up to float rounding.
    glm::dvec2 uv_embree = (1.0 - double(hit.u) - double(hit.v)) * glm::dvec2(tri.uvs[0]) +
                           double(hit.u) * glm::dvec2(tri.uvs[1]) + double(hit.v) * glm::dvec2(tri.uvs[2]);
    CHECK(uv.x == Approx(uv_embree.x).margin(1e-7));
    CHECK(uv.y == Approx(uv_embree.y).margin(1e-7));

    SurfacePoint sp = surface_point(scene, TracedRay{origin, dir, 0.0f, 100.0f}, hit, nullptr);
    CHECK(sp.position.x == Approx(target.x).margin(1e-5));
    CHECK(sp.position.y == Approx(target.y).margin(1e-5));
    CHECK(sp.position.z == Approx(target.z).margin(1e-5));
    CHECK(sp.object_id == 7);
    // No vertex normals: the geometric normal, turned towards the viewer (double-sided by default).
    glm::dvec3 ng = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    if (glm::dot(ng, glm::dvec3(origin) - target) < 0.0) ng = -ng;
    CHECK(glm::dot(glm::dvec3(sp.normal), ng) == Approx(1.0).margin(1e-6));
}

namespace {

// A unit sphere seen from the side in a 37x29 image: odd sizes leave partial packets at the right and bottom edges.
Scene sphere_37x29() {
    Scene scene = test::camera_scene(37, 29);
    scene.camera.eye = {0.3f, 0.2f, 3.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.meshes.push_back(test::unit_sphere(48, 24));
    return scene;
}

} // namespace

TEST_CASE("Every trace mode finds the same primary hits", "[raytrace][embree]") {
    Scene scene = sphere_37x29();
    EmbreeScene embree(scene);
    RayCamera camera = make_ray_camera(scene.camera);

    std::vector<RayHit> reference;
    std::uint64_t reference_count = trace_primary(embree, camera, {TraceMode::single, 32}, &reference);
    REQUIRE(reference_count > 0);
    REQUIRE(reference_count < reference.size());
    for (TraceMode mode : {TraceMode::packet8, TraceMode::packet16, TraceMode::stream}) {
        INFO(to_string(mode));
        std::vector<RayHit> hits;
        CHECK(trace_primary(embree, camera, {mode, 8}, &hits) == reference_count);
        REQUIRE(hits.size() == reference.size());
        int mismatches = 0;
        for (std::size_t i = 0; i < hits.size(); ++i) {
            bool same = hits[i].mesh == reference[i].mesh &&
                        (!hits[i].hit() || std::abs(hits[i].t - reference[i].t) <= 1e-5f * reference[i].t);
            mismatches += same ? 0 : 1;
        }
        CHECK(mismatches == 0);
        CHECK(trace_primary(embree, camera, {mode, 32}) == reference_count);  // counting without storing
    }
    // Pre-generated rays trace to the very same hits as rays generated per block.
    std::vector<RayHit> from_buffer;
    trace_rays(embree, generate_primary_rays(camera), 37, 29, {TraceMode::single, 32}, &from_buffer);
    CHECK(std::memcmp(from_buffer.data(), reference.data(), reference.size() * sizeof(RayHit)) == 0);
}

TEST_CASE("A tile's 4x4 packets filled in place trace the hits of the generic block path, bit for bit", "[raytrace][embree]") {
    // 37x29 with 32-pixel tiles: the second tile is 5 pixels wide and the last block row 1 pixel high, so the
    // in-place packets of trace_primary_tile (packet16) include clipped blocks with invalid lanes.
    Scene scene = sphere_37x29();
    EmbreeScene embree(scene);
    RayCamera camera = make_ray_camera(scene.camera);
    std::vector<TracedRay> rays = generate_primary_rays(camera);
    std::vector<RayHit> generic;  // gather_block() + trace_packet() on the same rays, image-wide
    std::uint64_t generic_count = trace_rays(embree, rays, 37, 29, {TraceMode::packet16, 32}, &generic);
    REQUIRE(generic_count > 0);
    REQUIRE(generic_count < generic.size());
    std::uint64_t count = 0;
    for (const Tile& tile : image_tiles(37, 29, 32)) {
        TileRays out;
        trace_primary_tile(embree, camera, TraceMode::packet16, tile, out);
        count += out.hit_count;
        REQUIRE(out.hits.size() == std::size_t(tile.width) * std::size_t(tile.height));
        int mismatches = 0;
        for (int y = 0; y < tile.height; ++y)
            for (int x = 0; x < tile.width; ++x) {
                std::size_t k = std::size_t(y) * std::size_t(tile.width) + std::size_t(x);
                std::size_t i = std::size_t(tile.y0 + y) * 37 + std::size_t(tile.x0 + x);
                mismatches += std::memcmp(&out.hits[k], &generic[i], sizeof(RayHit)) == 0 ? 0 : 1;
                mismatches += std::memcmp(&out.rays[k], &rays[i], sizeof(TracedRay)) == 0 ? 0 : 1;
            }
        CHECK(mismatches == 0);
    }
    CHECK(count == generic_count);
}

TEST_CASE("Rays through shared edges and vertices of a grid never slip through (robust mode)", "[raytrace][embree]") {
    // A grid whose vertices and edges lie exactly on pixel-centre rays: the camera's field of view spans the grid
    // and each cell is one pixel, offset by half a pixel. Embree's default (non-robust) mode misses a few percent
    // of these pixels; RTC_SCENE_FLAG_ROBUST misses none, which is why the truth uses it.
    const int n = 64;
    Scene scene = test::camera_scene(n, n, float(2.0 * std::atan(0.5) * 180.0 / glm::pi<double>()));
    Mesh grid = test::grid_z(float(n + 1) / float(n), -1.0f, n + 1);
    scene.meshes.push_back(grid);
    EmbreeScene embree(scene);  // default BvhOptions: the truth's
    RayCamera camera = make_ray_camera(scene.camera);
    for (TraceMode mode : {TraceMode::single, TraceMode::packet8, TraceMode::packet16, TraceMode::stream}) {
        INFO(to_string(mode));
        CHECK(trace_primary(embree, camera, {mode, 32}) == std::uint64_t(n * n));
    }
}

TEST_CASE("Embree errors become exceptions", "[raytrace][embree]") {
    Scene scene = test::camera_scene(8, 8);
    Mesh bad;
    bad.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    bad.indices = {0, 1, 5};  // out of range: our invariant, checked before Embree sees it
    scene.meshes.push_back(bad);
    CHECK_THROWS_AS(EmbreeScene(scene), std::logic_error);

    EmbreeDevice device;
    RTCGeometry geom = rtcNewGeometry(device.handle(), RTCGeometryType(12345));  // Embree reports an invalid argument
    CHECK(geom == nullptr);
    CHECK_THROWS_AS(device.check("a test"), EmbreeError);
    CHECK_NOTHROW(device.check("after the error was reported"));
}
