// 15.1 in the truth: its masks texture_minified and texture_magnified, and its reference texture filter. On a
// plane perpendicular to the view the footprint is the same at every pixel and known in closed form (texels per
// pixel step), and its pixels' edges fall on texel edges; on a tilted plane the masks split where the footprint
// crosses one texel.
#include "core/effect_plan.h"
#include "core/shading.h"
#include "core/texture.h"
#include "raytrace/hit.h"
#include "raytrace/raytrace.h"
#include "raytrace/texture_masks.h"
#include "truth_scenes.h"

#include <catch2/catch.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

using namespace rt;

namespace {

// A plane at z = -4 filling the 64 x 64 view, uv = world xy / uv_size, textured with a 64-texel checkerboard.
Scene textured_plane(double texels_per_pixel, bool textured = true) {
    Scene s = test::camera_scene(64, 64, 50.0f);
    s.textures.push_back(make_checkerboard("checks", 64, 8, glm::vec4(1.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
    if (textured) s.materials[0].diffuse_texture = 0;
    const double pixel_world = 2.0 * 4.0 * std::tan(glm::radians(25.0)) / 64.0;
    const double uv_size = 64.0 * pixel_world / texels_per_pixel;  // world units per uv unit
    s.meshes.push_back(test::square_z(100.0f, -4.0f, [uv_size](float x, float y) {
        return glm::vec2(float(double(x) / uv_size), float(-double(y) / uv_size));
    }));
    return s;
}

double mask_sum(const Image& img, const char* name) {
    double sum = 0.0;
    for (float v : img.aovs.at(name).data) sum += v;
    return sum;
}

} // namespace

TEST_CASE("a plane seen at 2 texels per pixel is minified everywhere, at 0.5 magnified", "[raytrace][texture_masks]") {
    const double texels_per_pixel = GENERATE(2.0, 0.5);
    const Scene s = textured_plane(texels_per_pixel);
    const RenderResult r = render_truth(s, plan_effects(s));
    const std::vector<float>& rho = r.image.aovs.at("texel_footprint").data;
    CHECK(rho[32 * 64 + 32] == Approx(texels_per_pixel).epsilon(1e-5));
    CHECK(rho[0] == Approx(texels_per_pixel).epsilon(1e-5));
    const double all = 64.0 * 64.0;
    CHECK(mask_sum(r.image, "texture_minified") == (texels_per_pixel > 1.0 ? all : 0.0));
    CHECK(mask_sum(r.image, "texture_magnified") == (texels_per_pixel > 1.0 ? 0.0 : all));
}

TEST_CASE("no texture in the plan: no footprint AOV and no texture masks", "[raytrace][texture_masks]") {
    const Scene s = textured_plane(2.0, false);
    const RenderResult r = render_truth(s, plan_effects(s));
    CHECK(r.image.aovs.count("texel_footprint") == 0);
    CHECK(r.image.aovs.count("texture_minified") == 0);
}

TEST_CASE("the masks split a footprint map at one texel and leave untextured pixels out", "[raytrace][texture_masks]") {
    Image img(4, 1);
    img.add_aov("texel_footprint", {"rho"}, 0.0f).data = {0.0f, 0.5f, 1.0f, 3.0f};
    add_texture_masks(img);
    CHECK(img.aovs.at("texture_minified").data == std::vector<float>{0.0f, 0.0f, 0.0f, 1.0f});
    CHECK(img.aovs.at("texture_magnified").data == std::vector<float>{0.0f, 1.0f, 1.0f, 0.0f});
}

TEST_CASE("a footprint is 0 on an untextured surface and 2^lod on a textured one", "[raytrace][texture_masks]") {
    Scene s = textured_plane(1.0);
    SurfacePoint p;
    p.duv_dx = glm::vec2(4.0f / 64.0f, 0.0f);
    p.duv_dy = glm::vec2(0.0f, 1.0f / 64.0f);
    CHECK(texel_footprint(s, p) == Approx(4.0f));  // 4 texels per step in x
    s.materials[0].diffuse_texture = -1;
    CHECK(texel_footprint(s, p) == 0.0f);
}

TEST_CASE("a textured hit carries its footprint's lod, which the footprint AOV and the albedo take as given",
          "[raytrace][texture_masks]") {
    Scene s = textured_plane(2.0);
    EmbreeScene embree(s);
    RayCamera camera = make_ray_camera(s.camera);
    TracedRay ray = to_traced(pixel_center_ray(camera, 32, 32));
    RayHit hit = intersect1(embree, ray.origin, ray.direction, ray.t_near, ray.t_far);
    REQUIRE(hit.hit());
    RayDifferential rd = primary_ray_differential(primary_differentials(camera), ray);
    SurfacePoint p = surface_point(s, ray, hit, &rd);
    CHECK(p.diffuse_lod == texture_lod(s.textures[0], p.duv_dx, p.duv_dy));
    CHECK(p.diffuse_lod == Approx(1.0f).margin(1e-5));  // 2 texels per pixel step
    SurfacePoint fresh = p;
    fresh.diffuse_lod = SurfacePoint::no_lod;  // computed from the footprint: the same values
    CHECK(texel_footprint(s, p) == texel_footprint(s, fresh));
    CHECK(diffuse_albedo(s, p) == diffuse_albedo(s, fresh));
    fresh.diffuse_lod = 3.0f;  // a given lod is taken as it is
    CHECK(texel_footprint(s, fresh) == 8.0f);
    s.materials[0].diffuse_texture = -1;
    CHECK(std::isnan(surface_point(s, ray, hit, &rd).diffuse_lod));  // no diffuse texture, no lod
}

TEST_CASE("the reference filter: a pixel over 2 x 2 checks is their mean, whatever the material's filter",
          "[raytrace][texture_reference]") {
    // 16 texels per pixel with 8-texel checks, pixel edges on texel edges: every pixel covers exactly two white
    // and two black checks, so the reference is the plane shaded with diffuse 0.5, bit for bit.
    Scene s = textured_plane(16.0);
    s.truth.texture_filter = TruthTextureFilter::reference;
    s.materials[0].sampler.filter = GENERATE(Filter::nearest, Filter::bilinear, Filter::trilinear);
    const RenderResult r = render_truth(s, plan_effects(s));
    Scene grey = textured_plane(16.0, false);
    grey.materials[0].diffuse = glm::vec3(0.5f);
    const RenderResult g = render_truth(grey, plan_effects(grey));
    REQUIRE(r.image.width == g.image.width);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) REQUIRE(glm::vec3(r.image.at(x, y)) == glm::vec3(g.image.at(x, y)));
}

TEST_CASE("the reference filter keeps every check of a pixel-sized checkerboard; match aliases or blurs it",
          "[raytrace][texture_reference]") {
    // 8 texels per pixel: each pixel covers exactly one check, so the reference alternates the checks' colours
    // pixel by pixel, exactly; trilinear (match) reads level 3, where each texel is one whole check, too.
    Scene s = textured_plane(8.0);
    s.truth.texture_filter = TruthTextureFilter::reference;
    const RenderResult r = render_truth(s, plan_effects(s));
    const float lit = r.image.at(32, 32).r, other = r.image.at(33, 32).r;
    CHECK(lit != other);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) REQUIRE(r.image.at(x, y).r == ((x + y) % 2 == 0 ? lit : other));
    CHECK(std::min(lit, other) == 0.0f);  // the black check: ambient light times k_d = 0
}
