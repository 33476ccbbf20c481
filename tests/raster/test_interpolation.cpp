// Varyings across a plane receding from the camera (section 15.1 / 13.3): perspective-correct interpolation
// matches the exact hit point of each pixel's ray; affine interpolation gives the screen-linear value instead.
#include "core/camera_rays.h"
#include "raster/interpolate.h"
#include "raster/raster.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

using namespace rt;

namespace {

// A triangle on the floor y = -1 from 2 to 20 units ahead, u = world x, v = -world z, wholly in view.
Scene receding_floor(Interpolation mode) {
    Scene s = test::flat_scene(128);
    s.camera.eye = {0.0f, 0.0f, 0.0f};
    s.camera.target = {0.0f, 0.0f, -1.0f};
    s.camera.fov_y_deg = 60.0f;
    s.camera.far = 100.0f;
    s.raster.interpolation = mode;
    std::vector<glm::vec3> p = {{-1.0f, -1.0f, -2.0f}, {1.0f, -1.0f, -2.0f}, {0.0f, -1.0f, -20.0f}};
    test::add_mesh(s, p, 1, {{-1.0f, 2.0f}, {1.0f, 2.0f}, {0.0f, 20.0f}});
    return s;
}

// The exact point of the floor y = -1 seen through pixel (x, y)'s centre (the ray tracer's ray).
glm::dvec3 floor_hit(const Scene& s, int x, int y) {
    glm::dmat4 inv = glm::inverse(glm::dmat4(view_projection(s.camera)));
    PrimaryRay ray = primary_ray(s.camera, inv, pixel_to_ndc(x + 0.5, y + 0.5, s.camera.width, s.camera.height));
    double t = (-1.0 - ray.origin.y) / ray.direction.y;
    return ray.origin + t * ray.direction;
}

// Screen-linear interpolation of the vertices' uv at pixel (x, y)'s centre (the affine closed form).
glm::dvec2 screen_linear_uv(const Scene& s, int x, int y) {
    const Mesh& m = s.meshes[0];
    glm::dmat4 vp(view_projection(s.camera));
    glm::dvec2 w[3];
    for (int i = 0; i < 3; ++i) {
        glm::dvec4 c = vp * glm::dvec4(glm::dvec3(m.positions[std::size_t(i)]), 1.0);
        w[i] = {(c.x / c.w + 1.0) * 0.5 * s.camera.width, (1.0 - c.y / c.w) * 0.5 * s.camera.height};
    }
    glm::dvec2 p(x + 0.5, y + 0.5);
    auto cross = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
    double area = cross(w[0], w[1], w[2]);
    double b0 = cross(w[1], w[2], p) / area, b1 = cross(w[2], w[0], p) / area, b2 = cross(w[0], w[1], p) / area;
    return b0 * glm::dvec2(m.uvs[0]) + b1 * glm::dvec2(m.uvs[1]) + b2 * glm::dvec2(m.uvs[2]);
}

struct Errors {
    double perspective = 0.0;  // max |uv - exact hit's uv| over covered pixels
    double affine = 0.0;       // max |uv - screen-linear uv|
    double depth = 0.0;        // max relative |depth - exact eye depth|
    int covered = 0;
};

Errors measure(const Scene& s, const Image& img) {
    Errors e;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            if (img.at(x, y).a != 1.0f) continue;
            ++e.covered;
            glm::dvec2 uv(test::aov(img, "uv", x, y, 0), test::aov(img, "uv", x, y, 1));
            glm::dvec3 hit = floor_hit(s, x, y);
            glm::dvec2 exact(hit.x, -hit.z);
            e.perspective = std::max(e.perspective, glm::length(uv - exact));
            e.affine = std::max(e.affine, glm::length(uv - screen_linear_uv(s, x, y)));
            e.depth = std::max(e.depth, std::abs(test::aov(img, "depth", x, y) + hit.z) / -hit.z);
        }
    }
    return e;
}

} // namespace

TEST_CASE("perspective-correct uv equals the exact hit point's, affine uv is the screen-linear value", "[raster][interpolation]") {
    Scene persp = receding_floor(Interpolation::perspective);
    Scene affine = receding_floor(Interpolation::affine);
    Image ip = render_raster(persp, plan_effects(persp)).image;
    Image ia = render_raster(affine, plan_effects(affine)).image;
    Errors ep = measure(persp, ip);
    Errors ea = measure(affine, ia);
    REQUIRE(ep.covered > 500);
    CHECK(ep.covered == ea.covered);
    CHECK(ep.perspective < 2e-4 * 20.0);  // float varyings, v up to 20
    CHECK(ea.affine < 2e-4 * 20.0);
    // The two differ by a lot: the chapter's warning.
    CHECK(ea.perspective > 2.0);
    CHECK(ep.affine > 2.0);
    // Depth is right in both modes (z_ndc and 1/w are affine in screen space), up to the snapping of the
    // vertices to 1/256 pixel.
    CHECK(ep.depth < 2e-4);
    CHECK(ea.depth < 2e-4);
    INFO("max errors: perspective " << ep.perspective << ", affine " << ea.affine << ", depth " << ep.depth);
    CHECK(ep.perspective < 1e-2);
}

TEST_CASE("a pixel at a known NDC has u and v in closed form", "[raster][interpolation]") {
    Scene s = receding_floor(Interpolation::perspective);
    Image img = render_raster(s, plan_effects(s)).image;
    // Pixel (64, 100): ndc = (2 * 64.5 / 128 - 1, 1 - 2 * 100.5 / 128); the ray (ndc.x a t, ndc.y t, -1) with
    // t = tan 30 degrees meets y = -1 at distance d = 1 / (-ndc.y t): u = ndc.x t d, v = d.
    double t = std::tan(glm::radians(30.0));
    double nx = 2.0 * 64.5 / 128.0 - 1.0, ny = 1.0 - 2.0 * 100.5 / 128.0;
    double d = 1.0 / (-ny * t);
    REQUIRE(img.at(64, 100).a == 1.0f);
    CHECK(test::aov(img, "uv", 64, 100, 0) == Approx(nx * t * d).margin(1e-4));
    CHECK(test::aov(img, "uv", 64, 100, 1) == Approx(d).epsilon(1e-5));
    CHECK(test::aov(img, "depth", 64, 100) == Approx(d).epsilon(1e-5));
}

TEST_CASE("varying weights stay finite where the reciprocal of the weights' sum overflows", "[raster][interpolation]") {
    using raster::varying_weights;
    // A pixel at corner 0, whose 1/w is so small that sum b_i / w_i is subnormal: 1 / sum overflows, and the
    // weights are the quotients q_i / sum instead, here exactly corner 0's.
    glm::dvec3 b{1.0, 0.0, 0.0}, inv_w{1e-310, 1.0, 1.0};
    REQUIRE(std::isinf(1.0 / 1e-310));
    glm::dvec3 w = varying_weights(b, inv_w, Interpolation::perspective);
    CHECK(w.x == 1.0);
    CHECK(w.y == 0.0);
    CHECK(w.z == 0.0);
    // The ordinary case: the weights are q_i times the eye depth 1 / sum, which sum to 1 up to rounding.
    glm::dvec3 v = varying_weights({0.25, 0.25, 0.5}, {1.0, 0.5, 0.25}, Interpolation::perspective);
    double sum = 0.25 * 1.0 + 0.25 * 0.5 + 0.5 * 0.25;  // 0.5, exact
    CHECK(v.x == 0.25 / sum);
    CHECK(v.y == 0.125 / sum);
    CHECK(v.z == 0.125 / sum);
    CHECK(raster::eye_depth({0.25, 0.25, 0.5}, {1.0, 0.5, 0.25}) == 2.0);
    // Beyond the horizon (sum <= 0) the screen barycentrics themselves.
    glm::dvec3 h = varying_weights({2.0, -1.0, 0.0}, {1.0, 3.0, 1.0}, Interpolation::perspective);
    CHECK(h == glm::dvec3(2.0, -1.0, 0.0));
}

TEST_CASE("a triangle whose area's reciprocal overflows takes the snapped vertices' barycentrics", "[raster][interpolation]") {
    raster::TriangleSetup s;
    s.area = 1e-310;
    s.inv_area = 1.0 / s.area;
    CHECK_FALSE(s.usable());
    s.area = 0.5, s.inv_area = 2.0;
    CHECK(s.usable());
}
