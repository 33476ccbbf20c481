// Ray differentials against closed forms: a plane perpendicular to the view with uv = world xy / size has
// duv/dx = pixel size / size exactly; a 1-texel-per-pixel mapping has lod 0; on a tilted plane the transferred
// derivative equals a central difference of the exact hit uv.
#include "core/texture.h"
#include "raytrace/hit.h"
#include "raytrace/primary_rays.h"
#include "raytrace/ray_differentials.h"
#include "truth_scenes.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <cstring>

using namespace rt;

namespace {

// World size of one pixel on the plane at distance d in front of the camera (square pixels).
double pixel_world(const Camera& c, double d) {
    return 2.0 * d * std::tan(glm::radians(double(c.fov_y_deg)) / 2.0) / double(c.height);
}

struct PlaneFixture {
    Scene scene;
    double distance = 4.0;
    double size = 0.0;  // world units per uv unit
    RayCamera camera;

    PlaneFixture(int width, int height, double uv_size) : scene(test::camera_scene(width, height, 50.0f)), size(uv_size) {
        double s = size;
        // u to the right, v downwards in the image (texture space has v = 0 at the top row).
        scene.meshes.push_back(test::square_z(100.0f, float(-distance), [s](float x, float y) {
            return glm::vec2(float(double(x) / s), float(-double(y) / s));
        }));
        camera = make_ray_camera(scene.camera);
    }

    SurfacePoint at_pixel(const EmbreeScene& embree, int x, int y) const {
        TracedRay ray = to_traced(pixel_center_ray(camera, x, y));
        RayHit hit = intersect1(embree, ray.origin, ray.direction, ray.t_near, ray.t_far);
        REQUIRE(hit.hit());
        RayDifferential rd = primary_ray_differential(primary_differentials(camera), ray);
        return surface_point(scene, ray, hit, &rd);
    }
};

} // namespace

TEST_CASE("duv/dx on a plane perpendicular to the view equals the per-pixel step", "[raytrace][differentials]") {
    PlaneFixture f(81, 61, 2.5);
    EmbreeScene embree(f.scene);
    double step = pixel_world(f.scene.camera, f.distance) / f.size;  // uv per pixel
    auto [x, y] = GENERATE(std::pair{40, 30}, std::pair{0, 0}, std::pair{80, 60}, std::pair{13, 47});
    SurfacePoint p = f.at_pixel(embree, x, y);
    CHECK(p.duv_dx.x == Approx(step).epsilon(1e-6));
    CHECK(p.duv_dx.y == Approx(0.0).margin(1e-9));
    CHECK(p.duv_dy.x == Approx(0.0).margin(1e-9));
    CHECK(p.duv_dy.y == Approx(step).epsilon(1e-6));
}

TEST_CASE("A 1-texel-per-pixel mapping has lod 0, 2 texels per pixel lod 1", "[raytrace][differentials]") {
    const int resolution = 64;
    Texture tex = make_checkerboard("checks", resolution, 8, glm::vec4(1.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    Scene probe = test::camera_scene(65, 65, 50.0f);
    double texel_world = pixel_world(probe.camera, 4.0);
    double texels_per_pixel = GENERATE(1.0, 2.0, 0.5);
    // uv size of the texture in world units: `resolution` texels, each texel_world / texels_per_pixel wide.
    PlaneFixture f(65, 65, double(resolution) * texel_world / texels_per_pixel);
    EmbreeScene embree(f.scene);
    SurfacePoint p = f.at_pixel(embree, 32, 32);
    CHECK(texture_lod(tex, p.duv_dx, p.duv_dy) == Approx(std::log2(texels_per_pixel)).margin(1e-5));
}

TEST_CASE("On a tilted plane the transferred derivative is the exact derivative of the hit uv", "[raytrace][differentials]") {
    // Plane through (0, 0, -4) tilted 60 degrees about x; uv = world (x, z) / 2. Perspective makes uv a
    // non-affine function of the pixel position, so only the exact derivative matches a central difference.
    Scene scene = test::camera_scene(64, 48, 50.0f);
    Mesh m;
    double angle = glm::radians(60.0);
    glm::dvec3 n(0.0, std::cos(angle), std::sin(angle));  // normal, towards the camera
    glm::dvec3 tu(1.0, 0.0, 0.0), tv = glm::cross(n, tu);
    glm::dvec3 c(0.0, 0.0, -4.0);
    for (auto [a, b] : {std::pair{-20.0, -20.0}, std::pair{20.0, -20.0}, std::pair{20.0, 20.0}, std::pair{-20.0, 20.0}}) {
        glm::dvec3 p = c + a * tu + b * tv;
        m.positions.push_back(glm::vec3(p));
        m.uvs.push_back(glm::vec2(float(p.x / 2.0), float(p.z / 2.0)));
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(m);
    EmbreeScene embree(scene);
    RayCamera camera = make_ray_camera(scene.camera);

    // Exact uv of the point where the ray through image point (px, py) meets the plane, in double.
    auto uv_at = [&](double px, double py) {
        PrimaryRay r = pixel_ray(camera, px, py);
        double t = glm::dot(n, c - r.origin) / glm::dot(n, r.direction);
        glm::dvec3 p = r.origin + t * r.direction;
        return glm::dvec2(p.x / 2.0, p.z / 2.0);
    };
    auto [x, y] = GENERATE(std::pair{32, 24}, std::pair{5, 40}, std::pair{60, 30});
    TracedRay ray = to_traced(pixel_center_ray(camera, x, y));
    RayHit hit = intersect1(embree, ray.origin, ray.direction, ray.t_near, ray.t_far);
    REQUIRE(hit.hit());
    RayDifferential rd = primary_ray_differential(primary_differentials(camera), ray);
    SurfacePoint p = surface_point(scene, ray, hit, &rd);
    const double h = 1e-3;
    double px = x + 0.5, py = y + 0.5;
    glm::dvec2 ddx = (uv_at(px + h, py) - uv_at(px - h, py)) / (2.0 * h);
    glm::dvec2 ddy = (uv_at(px, py + h) - uv_at(px, py - h)) / (2.0 * h);
    CHECK(p.duv_dx.x == Approx(ddx.x).epsilon(1e-4).margin(1e-8));
    CHECK(p.duv_dx.y == Approx(ddx.y).epsilon(1e-4).margin(1e-8));
    CHECK(p.duv_dy.x == Approx(ddy.x).epsilon(1e-4).margin(1e-8));
    CHECK(p.duv_dy.y == Approx(ddy.y).epsilon(1e-4).margin(1e-8));
    // ...and differs from the one-pixel forward difference the rasterizer's quads take (the measured error).
    glm::dvec2 forward = uv_at(px, py + 1.0) - uv_at(px, py);
    CHECK(std::abs(forward.y - double(p.duv_dy.y)) > 1e-3 * std::abs(forward.y));
}

TEST_CASE("The unit-depth primary direction is affine: its pixel-step derivative is the same everywhere", "[raytrace][differentials]") {
    Scene s = test::camera_scene(97, 55, 70.0f);
    s.camera.eye = {1.0f, 2.0f, 3.0f};
    s.camera.target = {-0.5f, 0.2f, -1.0f};
    RayCamera camera = make_ray_camera(s.camera);
    PrimaryDifferentials d = primary_differentials(camera);
    glm::dvec3 axis = glm::normalize(glm::dvec3(s.camera.target) - glm::dvec3(s.camera.eye));
    auto unit_depth = [&](int x, int y) {
        glm::dvec3 dir = pixel_center_ray(camera, x, y).direction;
        return dir / glm::dot(dir, axis);
    };
    for (auto [x, y] : {std::pair{0, 0}, std::pair{96, 0}, std::pair{3, 54}, std::pair{95, 53}}) {
        // float view-projection matrix: affine up to its rounding, ~1e-7 of a pixel step
        CHECK(glm::length(unit_depth(x + 1, y) - unit_depth(x, y) - d.dD_dx) <= 1e-6 * glm::length(d.dD_dx));
        CHECK(glm::length(unit_depth(x, y + 1) - unit_depth(x, y) - d.dD_dy) <= 1e-6 * glm::length(d.dD_dy));
    }
    CHECK(glm::dot(d.dD_dx, axis) == Approx(0.0).margin(1e-12));
}

TEST_CASE("A hit's surface from its triangle's cached facts is the one computed afresh, bit for bit", "[raytrace][differentials]") {
    // A textured 8x8 grid (128 triangles: more than the cache's slots, so entries are replaced) seen obliquely
    // from two eyes, so that the plane offset is recomputed when the origin changes.
    Scene scene = test::camera_scene(48, 36, 60.0f);
    Mesh grid = test::grid_z(6.0f, -3.0f, 8);
    for (const glm::vec3& p : grid.positions) grid.uvs.push_back(glm::vec2(p.x / 6.0f + 0.5f, p.y / 6.0f));
    scene.meshes.push_back(grid);
    EmbreeScene embree(scene);
    TriangleCache cache;
    std::size_t compared = 0;
    for (glm::vec3 eye : {glm::vec3(0.3f, 0.2f, 0.0f), glm::vec3(-1.0f, 0.5f, 1.0f)}) {
        scene.camera.eye = eye;
        RayCamera camera = make_ray_camera(scene.camera);
        PrimaryDifferentials d = primary_differentials(camera);
        for (int y = 0; y < scene.camera.height; ++y)
            for (int x = 0; x < scene.camera.width; ++x) {
                TracedRay ray = to_traced(pixel_center_ray(camera, x, y));
                RayHit hit = intersect1(embree, ray.origin, ray.direction, ray.t_near, ray.t_far);
                if (!hit.hit()) continue;
                RayDifferential rd = primary_ray_differential(d, ray);
                SurfaceHit fresh = surface_hit(scene, ray, hit, &rd, true);
                SurfaceHit cached;
                cached.point.duv_dx = glm::vec2(7.0f);  // stale values are overwritten
                surface_hit(scene, cache.facts(scene, hit), ray, hit, &rd, true, cached);
                CHECK(std::memcmp(&fresh.point, &cached.point, sizeof(SurfacePoint)) == 0);
                CHECK(fresh.geometric_normal == cached.geometric_normal);
                SurfaceHit primary;
                primary_surface_hit(scene, cache.facts(scene, hit), &d, ray, hit, true, primary);
                CHECK(std::memcmp(&fresh.point, &primary.point, sizeof(SurfacePoint)) == 0);
                SurfaceHit plain = surface_hit(scene, ray, hit, nullptr, false);  // no footprint, no normal
                surface_hit(scene, cache.facts(scene, hit), ray, hit, nullptr, false, cached);
                CHECK(std::memcmp(&plain.point, &cached.point, sizeof(SurfacePoint)) == 0);
                CHECK(cached.geometric_normal == glm::vec3(0.0f));
                // The paired steps against the scalar transfer and barycentric derivative.
                HitTriangle tri = hit_triangle(scene, hit);
                glm::dvec3 ng = geometric_normal(tri);
                SurfaceDifferential dP = transfer_to_plane(rd, tri.p[0], ng);
                EdgeGram gram = edge_gram(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]);
                BarycentricSteps steps = barycentric_steps(rd, glm::dot(ng, tri.p[0] - rd.origin), ng, gram);
                CHECK(steps.dx == barycentric_derivative(gram, dP.dP_dx));
                CHECK(steps.dy == barycentric_derivative(gram, dP.dP_dy));
                ++compared;
            }
    }
    CHECK(compared > 2000);
}

TEST_CASE("A FootprintBatch gives every hit primary_footprint()'s footprint, bit for bit", "[raytrace][differentials]") {
    // The oblique textured grid above; the hits go into batches of every length, so that partial batches of
    // fewer than eight hits (lanes padded) are flushed too. Eight lanes where the CPU has them, else one by one.
    Scene scene = test::camera_scene(40, 30, 60.0f);
    scene.camera.eye = glm::vec3(-1.0f, 0.5f, 1.0f);
    Mesh grid = test::grid_z(6.0f, -3.0f, 8);
    for (const glm::vec3& p : grid.positions) grid.uvs.push_back(glm::vec2(p.x / 6.0f + 0.5f, p.y / 6.0f));
    scene.meshes.push_back(grid);
    EmbreeScene embree(scene);
    RayCamera camera = make_ray_camera(scene.camera);
    PrimaryDifferentials d = primary_differentials(camera);
    TriangleCache cache;
    std::vector<SurfaceHit> expected, batched;
    for (int y = 0; y < scene.camera.height; ++y)
        for (int x = 0; x < scene.camera.width; ++x) {
            TracedRay ray = to_traced(pixel_center_ray(camera, x, y));
            RayHit hit = intersect1(embree, ray.origin, ray.direction, ray.t_near, ray.t_far);
            if (!hit.hit()) continue;
            SurfaceHit h;
            surface_hit_base(scene, cache.facts(scene, hit), ray, hit, false, h);
            batched.push_back(h);
            primary_footprint(d, cache.facts(scene, hit), h);
            expected.push_back(h);
        }
    REQUIRE(expected.size() > 800);
    std::size_t k = 0, differing = 0;
    for (std::size_t length = 1; k < batched.size(); ++length) {
        FootprintBatch batch(d);
        for (std::size_t end = std::min(batched.size(), k + length); k < end; ++k)
            batch.add(cache.facts(scene, batched[k].hit), batched[k]);
        batch.flush();
    }
    for (std::size_t i = 0; i < batched.size(); ++i) {
        const SurfacePoint &a = expected[i].point, &b = batched[i].point;
        bool same = std::memcmp(&a.duv_dx, &b.duv_dx, sizeof(a.duv_dx)) == 0 &&
                    std::memcmp(&a.duv_dy, &b.duv_dy, sizeof(a.duv_dy)) == 0;
        differing += same ? 0 : 1;
    }
    CHECK(differing == 0);
    CHECK(expected[0].point.duv_dx != glm::vec2(0.0f));
}

TEST_CASE("A NormalBatch gives every hit interpolate_normal()'s normal, bit for bit", "[raytrace][differentials]") {
    // A coarse sphere with vertex normals seen whole; batches of every length, so partial batches are flushed.
    Scene scene = test::camera_scene(40, 30, 60.0f);
    Mesh sphere = test::unit_sphere(12, 6);
    for (glm::vec3& p : sphere.positions) p.z -= 2.5f;
    scene.meshes.push_back(sphere);
    EmbreeScene embree(scene);
    RayCamera camera = make_ray_camera(scene.camera);
    TriangleCache cache;
    std::vector<SurfaceHit> expected, batched;
    std::vector<RayHit> hits;
    std::vector<TracedRay> rays;
    for (int y = 0; y < scene.camera.height; ++y)
        for (int x = 0; x < scene.camera.width; ++x) {
            TracedRay ray = to_traced(pixel_center_ray(camera, x, y));
            RayHit hit = intersect1(embree, ray.origin, ray.direction, ray.t_near, ray.t_far);
            if (!hit.hit()) continue;
            rays.push_back(ray), hits.push_back(hit);
            expected.emplace_back();
            surface_hit_base(scene, cache.facts(scene, hit), ray, hit, true, expected.back());
            CHECK(expected.back().point.normal == interpolate_normal(hit_triangle(scene, hit), hit.u, hit.v));
        }
    REQUIRE(hits.size() > 300);
    batched.resize(hits.size());
    std::size_t k = 0, differing = 0;
    for (std::size_t length = 1; k < hits.size(); ++length) {
        NormalBatch normals;
        for (std::size_t end = std::min(hits.size(), k + length); k < end; ++k)
            surface_hit_base(scene, cache.facts(scene, hits[k]), rays[k], hits[k], true, batched[k], &normals);
        normals.flush();
    }
    for (std::size_t i = 0; i < hits.size(); ++i)
        differing += std::memcmp(&expected[i].point, &batched[i].point, sizeof(SurfacePoint)) == 0 ? 0 : 1;
    CHECK(differing == 0);
}
