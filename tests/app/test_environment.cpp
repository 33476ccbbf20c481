// Environment mapping (15.3) against ray-traced reflections, end to end through both renderers: the background,
// the mirror shader's parity with the truth on a lone mirror sphere (fig15_3), closed forms (a constant
// environment, a flat mirror, two facing mirrors), grazing reflections, and what a scene without mirrors costs.
// Images are small (<= 128 pixels); figures measured are printed with WARN so that they appear in the test log.
#include "core/effect_plan.h"
#include "core/scene_load.h"
#include "core/shading.h"
#include "core/shapes.h"
#include "raster/environment_map.h"
#include "raster/raster.h"
#include "raytrace/primary_rays.h"
#include "raytrace/raytrace.h"
#include "tests/app/shadow_scenes.h"
#include "tests/shared_data.h"

#include "tests/app/test_cubes.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace rt;
using namespace rt::test;

namespace {

std::uint64_t counter(const RenderResult& r, const std::string& name) {
    auto it = r.counters.find(name);
    return it == r.counters.end() ? 0 : it->second;
}

double pass_ms(const RenderResult& r, const std::string& name) {
    for (const PassTime& p : r.passes)
        if (p.name == name) return p.ms;
    return -1.0;
}

float mask_at(const Image& img, const std::string& name, std::size_t i) {
    auto it = img.aovs.find(name);
    return it == img.aovs.end() ? 0.0f : it->second.data[i];
}

// A cube map of 4-texel faces, face f filled with `colour(f)`.
template <class Colour>
CubeMap face_coloured_cube(Colour colour) {
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) faces[std::size_t(f)] = Image(4, 4, glm::vec4(colour(f), 1.0f));
    return cube_from_faces("test", faces);
}

Material mirror_material(glm::vec3 reflectance) {
    Material m;
    m.name = "mirror";
    m.mirror = true;
    m.reflectance = reflectance;
    return m;
}

// A camera at `eye` looking at the origin, square image of `size` pixels, no objects yet.
Scene camera_at(glm::vec3 eye, float fov_deg, int size) {
    Scene s = overhead_scene(eye, {0.0f, 0.0f, 0.0f}, fov_deg, size);
    s.camera.up = {0.0f, 1.0f, 0.0f};
    return s;
}

// A mirror sphere of radius 1 at the origin, `material` 1.
Scene mirror_sphere_scene(int size, glm::vec3 reflectance = glm::vec3(1.0f)) {
    Scene s = camera_at({0.0f, 0.3f, 3.4f}, 45.0f, size);
    s.materials.push_back(mirror_material(reflectance));
    add_object(s, make_sphere(1.0f, 96, 48, {1.0f, 1.0f}), glm::vec3(0.0f));
    s.meshes.back().material = 1;
    return s;
}

struct Renders {
    RenderResult raster, truth;
};

Renders render_both(const Scene& s) {
    EffectPlan plan = plan_effects(s);
    return {render_raster(s, plan), render_truth(s, plan)};
}

// Largest |truth - raster| / max(1, |truth|) of any RGB channel (absolute below radiance 1, relative above:
// an HDR map's sun reaches ~2000, where float spacing alone is 2.4e-4) over pixels inside the truth's mirror
// mask and outside its silhouette mask, where both renderers saw the same object; `count` receives how many
// such pixels there are.
float mirror_interior_error(const Renders& r, std::size_t& count) {
    const Image& t = r.truth.image;
    const Image& a = r.raster.image;
    float worst = 0.0f;
    count = 0;
    for (std::size_t i = 0; i < t.pixel_count(); ++i) {
        if (mask_at(t, "mirror", i) < 0.5f || mask_at(t, "silhouette", i) > 0.5f) continue;
        if (t.aovs.at("object_id").data[i] != a.aovs.at("object_id").data[i]) continue;
        ++count;
        for (int c = 0; c < 3; ++c) {
            float e = std::abs(t.rgba[i][c] - a.rgba[i][c]) / std::max(1.0f, std::abs(t.rgba[i][c]));
            worst = std::max(worst, e);
        }
    }
    return worst;
}

bool same_bits(const Image& a, const Image& b) {
    if (a.rgba.size() != b.rgba.size()) return false;
    if (std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) != 0) return false;
    for (const auto& [name, aov] : a.aovs) {
        auto it = b.aovs.find(name);
        if (it == b.aovs.end() || it->second.data != aov.data) return false;
    }
    return true;
}

} // namespace

TEST_CASE("The environment is both renderers' background with alpha 0 and costs no reflection rays",
          "[environment]") {
    Scene s = camera_at({0.0f, 0.0f, 3.0f}, 60.0f, 48);
    s.environment.cube = direction_cube(16);
    s.environment.intensity = 2.0f;
    EffectPlan plan = plan_effects(s);
    CHECK(plan.environment);
    CHECK_FALSE(plan.reflection);
    Renders r = render_both(s);
    // The same direction per pixel (core/camera_rays.h) and the same lookup: the same bits.
    CHECK(std::memcmp(r.raster.image.rgba.data(), r.truth.image.rgba.data(),
                      r.truth.image.rgba.size() * sizeof(glm::vec4)) == 0);
    for (const glm::vec4& p : r.truth.image.rgba) CHECK(p.a == 0.0f);
    // The centre pixel looks along -z: 2 * (0.5, 0.5, 0) there.
    glm::vec4 centre = r.truth.image.at(24, 24);
    CHECK(centre.r == Approx(1.0f).margin(0.05));
    CHECK(centre.b == Approx(0.0f).margin(0.05));
    CHECK(counter(r.truth, "rays.reflection") == 0);
    CHECK(pass_ms(r.truth, "reflection_rays") < 0.0);  // no such pass
    CHECK(r.truth.image.aovs.count("mirror") == 0);
}

TEST_CASE("A scene without mirrors traces no reflection rays", "[environment]") {
    Scene s = camera_at({0.0f, 0.3f, 3.4f}, 45.0f, 32);
    add_object(s, make_sphere(1.0f, 32, 16, {1.0f, 1.0f}), glm::vec3(0.0f));
    s.lights.push_back(Light{});
    s.environment.cube = direction_cube(8);
    Renders r = render_both(s);
    CHECK_FALSE(plan_effects(s).reflection);
    CHECK(counter(r.truth, "rays.reflection") == 0);
    CHECK(r.truth.image.aovs.count("mirror") == 0);
    // The same scene without its environment: the background colour, as before.
    s.environment = Environment{};
    s.background = {0.1f, 0.2f, 0.3f};
    Renders plain = render_both(s);
    CHECK(plain.raster.image.at(0, 0) == glm::vec4(0.1f, 0.2f, 0.3f, 0.0f));
    CHECK(plain.truth.image.at(0, 0) == glm::vec4(0.1f, 0.2f, 0.3f, 0.0f));
}

TEST_CASE("A mirror sphere in a constant environment is reflectance times its colour in both renderers",
          "[environment][mirror]") {
    Scene s = mirror_sphere_scene(40, {0.9f, 0.5f, 0.25f});
    s.environment.cube = face_coloured_cube([](int) { return glm::vec3(0.8f, 0.6f, 0.4f); });
    s.environment.intensity = 1.5f;
    REQUIRE(plan_effects(s).reflection);
    Renders r = render_both(s);
    glm::vec3 expected = glm::vec3(0.9f, 0.5f, 0.25f) * glm::vec3(0.8f, 0.6f, 0.4f) * 1.5f;
    std::size_t mirrors = 0;
    for (std::size_t i = 0; i < r.truth.image.pixel_count(); ++i) {
        if (mask_at(r.truth.image, "mirror", i) < 0.5f) continue;
        ++mirrors;
        for (int c = 0; c < 3; ++c) CHECK(r.truth.image.rgba[i][c] == Approx(expected[c]).epsilon(1e-5));
    }
    for (std::size_t i = 0; i < r.raster.image.pixel_count(); ++i)
        if (r.raster.image.aovs.at("object_id").data[i] == 0.0f)
            for (int c = 0; c < 3; ++c) CHECK(r.raster.image.rgba[i][c] == Approx(expected[c]).epsilon(1e-5));
    CHECK(mirrors > 200);
    CHECK(counter(r.truth, "rays.reflection") == mirrors);  // one reflected ray per mirror pixel, all escape
}

TEST_CASE("A flat mirror facing the camera reflects the environment along (d.x, d.y, -d.z)", "[environment][mirror]") {
    Scene s = camera_at({0.0f, 0.0f, 3.0f}, 40.0f, 32);
    s.materials.push_back(mirror_material(glm::vec3(1.0f)));
    add_object(s, make_plane({20.0f, 20.0f}, {1.0f, 1.0f}, 1), glm::vec3(0.0f), {90.0f, 0.0f, 0.0f});  // z = 0, facing +z
    s.meshes.back().material = 1;
    s.environment.cube = direction_cube(32);
    Renders r = render_both(s);
    RayCamera camera = make_ray_camera(s.camera);
    float worst_truth = 0.0f, worst_raster = 0.0f;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            glm::vec3 d(glm::normalize(pixel_center_ray(camera, x, y).direction));
            glm::vec3 expected(sample_cube(s.environment.cube, {d.x, d.y, -d.z}, Filter::bilinear, 0));
            for (int c = 0; c < 3; ++c) {
                worst_truth = std::max(worst_truth, std::abs(r.truth.image.at(x, y)[c] - expected[c]));
                worst_raster = std::max(worst_raster, std::abs(r.raster.image.at(x, y)[c] - expected[c]));
            }
        }
    WARN("flat mirror: max |truth - closed form| " << worst_truth << ", max |raster - closed form| " << worst_raster);
    CHECK(worst_truth < 1e-4f);
    CHECK(worst_raster < 1e-4f);
}

TEST_CASE("Grazing reflections give unit finite directions", "[environment][mirror]") {
    glm::vec3 n(0.0f, 1.0f, 0.0f);
    for (float angle_from_plane : {0.0f, 1e-7f, 1e-4f, 0.01f, 1.0f}) {
        glm::vec3 d = glm::normalize(glm::vec3(1.0f, -std::sin(angle_from_plane), 0.0f));
        glm::vec3 r = mirror_reflect(d, n);
        CHECK(std::abs(glm::length(r) - 1.0f) < 1e-6f);
        CHECK(r.y >= 0.0f);
        CHECK(std::isfinite(r.x));
    }
    // Along the normal, against it, and degenerate inputs.
    CHECK(mirror_reflect({0.0f, -1.0f, 0.0f}, n) == glm::vec3(0.0f, 1.0f, 0.0f));
    CHECK(glm::length(mirror_reflect({0.0f, 1.0f, 0.0f}, n)) == Approx(1.0f));
    CHECK(mirror_reflect(glm::vec3(0.0f), n) == n);
    CHECK(mirror_reflect(glm::vec3(NAN, 0.0f, 0.0f), n) == n);
    // The raster side's v for a point at the eye falls back to n.
    CHECK(raster::mirror_direction(glm::vec3(1.0f), n, glm::vec3(1.0f)) == n);
    glm::vec3 g = raster::mirror_direction({0.0f, 0.0f, 0.0f}, n, {-100.0f, 1e-5f, 0.0f});
    CHECK(glm::length(g) == Approx(1.0f));
    // A sphere seen at its rim: every pixel finite in both renderers.
    Scene s = mirror_sphere_scene(64);
    s.environment.cube = direction_cube(16);
    Renders r = render_both(s);
    CHECK(all_finite(r.raster.image));
    CHECK(all_finite(r.truth.image));
}

TEST_CASE("Two facing mirrors are bounded by max_depth and deterministic", "[environment][mirror]") {
    // Mirrors at z = -1 (facing +z) and z = +1 (facing -z), 100 wide; the camera between them looks along -z
    // with a narrow field, so every path bounces between them until its depth runs out: black, and exactly
    // max_depth - 1 reflected rays per pixel.
    const int size = 24;
    Scene s = camera_at({0.0f, 0.0f, 0.0f}, 20.0f, size);
    s.camera.target = {0.0f, 0.0f, -1.0f};
    s.materials.push_back(mirror_material(glm::vec3(0.5f)));
    add_object(s, make_plane({100.0f, 100.0f}, {1.0f, 1.0f}, 1), {0.0f, 0.0f, -1.0f}, {90.0f, 0.0f, 0.0f});
    add_object(s, make_plane({100.0f, 100.0f}, {1.0f, 1.0f}, 1), {0.0f, 0.0f, 1.0f}, {-90.0f, 0.0f, 0.0f});
    for (Mesh& m : s.meshes) m.material = 1;
    s.environment.cube = face_coloured_cube([](int) { return glm::vec3(1.0f); });
    for (int depth : {1, 2, 4, 9}) {
        s.truth.max_depth = depth;
        RenderResult one, two;
        {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
            one = render_truth(s, plan_effects(s));
        }
        {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
            two = render_truth(s, plan_effects(s));
        }
        CHECK(same_bits(one.image, two.image));
        CHECK(all_finite(one.image));
        CHECK(counter(one, "rays.reflection") == std::uint64_t(depth - 1) * size * size);
        for (const glm::vec4& p : one.image.rgba) CHECK(glm::vec3(p) == glm::vec3(0.0f));
    }
}

TEST_CASE("fig15_3: raster and truth agree on the mirror sphere away from its silhouette", "[environment][mirror]") {
    if (!have_shared_data("envmaps/venice_sunset_1k.hdr") || !have_shared_data("envmaps/WavyLinesCube.exr")) return;
    std::vector<Override> sets{parse_override("camera.width=128"), parse_override("camera.height=128")};
    Scene s = load_scene(source_dir("scenes/fig15_3_environment_mirror.json"), sets);
    EffectPlan plan = plan_effects(s);
    REQUIRE(plan.environment);
    REQUIRE(plan.reflection);
    Renders exact = render_both(s);
    // The truth with the raster's cube map (15.3 approximate): what remains is the reflection's own difference.
    LentToTruth cube;
    cube.environment = Evaluator::approx;
    Renders r{exact.raster, render_truth(s, plan, cube)};
    std::size_t count = 0;
    float worst = mirror_interior_error(r, count);
    // What remains: both renderers reflect the same interpolated normal about the same view direction and read
    // the same texels; they differ by float rounding of the position (interpolated vs. on the ray), the
    // normal's interpolation weights, and so the lookup coordinate, which bilinear filtering turns into a
    // colour difference proportional to the local texel gradient (the sun reaches radiance ~2000). Measured:
    // 5.8e-5 at 128x128 (1.1e-4 at 256x256); 1.7e-4 with WavyLinesCube's sharp lines (3.8e-4 at 256x256).
    WARN("fig15_3 at 128x128: " << count << " interior mirror pixels, max |truth - raster| / max(1, truth) " << worst
                                << ", rays.reflection " << counter(r.truth, "rays.reflection"));
    CHECK(count > 3000);
    CHECK(worst < 1e-3f);
    // One reflected ray per mirror pixel, a few more where a ray leaving the rim (whose interpolated normal
    // tilts away from the facet) meets the sphere again; never more than max_depth - 1 per pixel.
    const std::vector<float>& mirror = r.truth.image.aovs.at("mirror").data;
    auto mirror_pixels = std::uint64_t(std::count_if(mirror.begin(), mirror.end(), [](float m) { return m > 0.5f; }));
    CHECK(counter(r.truth, "rays.reflection") >= mirror_pixels);
    CHECK(counter(r.truth, "rays.reflection") <= std::uint64_t(s.truth.max_depth - 1) * mirror_pixels);
    // Background pixels: the same bits.
    for (std::size_t i = 0; i < r.truth.image.pixel_count(); ++i)
        if (r.truth.image.rgba[i].a == 0.0f && r.raster.image.rgba[i].a == 0.0f)
            REQUIRE(r.truth.image.rgba[i] == r.raster.image.rgba[i]);
    // The truth itself reads the 1k panorama, not the 256-texel cube resampled from it: the cube's blur of the
    // sun (radiance ~2000) is the environment's own error, and it dominates the mirror's.
    std::size_t exact_count = 0;
    float worst_exact = mirror_interior_error(exact, exact_count);
    WARN("fig15_3 at 128x128, the truth reading the panorama: max |truth - raster| / max(1, truth) " << worst_exact);
    CHECK(exact_count == count);
    CHECK(worst_exact > 100.0f * worst);
    CHECK(std::isfinite(worst_exact));
    // The same with OpenEXR's seam-test cube strip (values in [0, 1]).
    sets.push_back(parse_override("environment.image=../../shared/data/envmaps/WavyLinesCube.exr"));
    sets.push_back(parse_override("environment.size=0"));
    Renders wavy = render_both(load_scene(source_dir("scenes/fig15_3_environment_mirror.json"), sets));
    float worst_wavy = mirror_interior_error(wavy, count);  // a strip at its own size is its own exact lookup
    WARN("fig15_3 with WavyLinesCube at 128x128: max |truth - raster| / max(1, truth) " << worst_wavy);
    CHECK(worst_wavy < 1e-3f);
}

TEST_CASE("A mirror sphere in an environment renders the same bits with 1 and 2 threads", "[environment][mirror]") {
    Scene s = mirror_sphere_scene(48, {0.9f, 0.9f, 0.9f});
    s.environment.cube = direction_cube(16);
    auto with_threads = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        return render_both(s);
    };
    Renders one = with_threads(1), two = with_threads(2);
    CHECK(same_bits(one.raster.image, two.raster.image));
    CHECK(same_bits(one.truth.image, two.truth.image));
    CHECK(counter(one.truth, "rays.reflection") == counter(two.truth, "rays.reflection"));
}
