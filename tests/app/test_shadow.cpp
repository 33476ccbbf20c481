// Shadow mapping (15.5.2) against ray-traced shadows, end to end through run_comparison: the plan and its
// counters, acne, peter-panning, resolution, hard cases, a closed-form shadow, robustness far from the origin,
// and the glTF shadow samples. Images are small (<= 160 pixels) to keep the suite fast; figures measured are
// printed with WARN so that they appear in the test log.
#include "app/comparison.h"
#include "core/scene_load.h"
#include "raytrace/raytrace.h"
#include "tests/app/run_command.h"
#include "tests/app/shadow_scenes.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <sstream>

namespace fs = std::filesystem;
using namespace rt;
using namespace rt::test;

namespace {

double pass_ms(const RenderResult& r, const std::string& name) {
    for (const PassTime& p : r.passes)
        if (p.name == name) return p.ms;
    return -1.0;
}

// A plane of size x size at y = 0 seen from straight above, covering the whole image.
Scene ground_only(int pixels, float size = 8.0f) {
    Scene s = overhead_scene({0.0f, 5.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, pixels);
    add_object(s, make_plane({size, size}, {1.0f, 1.0f}, 1), glm::vec3(0.0f));
    return s;
}

// The plane lit by a directional light at `angle_deg` from its normal (15.5.2's acne case).
Scene grazing_scene(float angle_deg) {
    Scene s = ground_only(128);
    float a = glm::radians(angle_deg);
    s.lights.push_back(shadow_light(LightType::directional, {}, {-std::sin(a), -std::cos(a), 0.0f}, 3.0f));
    return s;
}

double acne_percent(const Scene& s) {
    Comparison c = run_comparison(s);
    return 100.0 * double(falsely_shadowed(c.truth.image, c.raster.image, 0.01f)) / double(covered(c.truth.image));
}

// A thin wall (0.05 x 1 x 2) on the ground, lit from +x at 30 degrees of elevation: its shadow falls on -x.
Scene wall_scene(float bias) {
    Scene s = overhead_scene({-1.0f, 6.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, 30.0f, 160);
    add_object(s, make_plane({8.0f, 8.0f}, {1.0f, 1.0f}, 1), glm::vec3(0.0f));
    add_object(s, make_box({0.05f, 1.0f, 2.0f}, {1.0f, 1.0f}, 1), {0.0f, 0.5f, 0.0f});
    float e = glm::radians(30.0f);
    s.lights.push_back(shadow_light(LightType::directional, {}, {-std::cos(e), -std::sin(e), 0.0f}, 3.0f));
    s.lights[0].shadow.bias = bias;
    return s;
}

// Peter-panning gap, pixels: along the middle row, from the first pixel (coming from the wall) the truth has in
// shadow, how many consecutive pixels the raster lights.
int peter_panning_gap(const Comparison& c) {
    const Image& t = c.truth.image;
    const Aov& mask = t.aovs.at("shadow");
    int y = t.height / 2, x = t.width - 1;
    while (x >= 0 && mask.data[t.index(x, y)] < 0.5f) --x;
    int gap = 0;
    for (; x >= 0 && mask.data[t.index(x, y)] > 0.5f; --x, ++gap)
        if (luminance(c.raster.image.at(x, y)) < luminance(t.at(x, y)) + 0.05f) break;
    return gap;
}

// A sphere of radius r at height h above the ground under a spot light straight above at height H.
Scene sphere_over_plane(LightType type, int pixels) {
    Scene s = overhead_scene({0.0f, 10.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 14.0f, pixels);
    add_object(s, make_plane({6.0f, 6.0f}, {1.0f, 1.0f}, 1), glm::vec3(0.0f));
    add_object(s, make_sphere(0.5f, 256, 128, {1.0f, 1.0f}), {0.0f, 1.5f, 0.0f});
    s.lights.push_back(shadow_light(type, {0.3f, 4.0f, 0.2f}, {-0.05f, -1.0f, -0.03f}, 16.0f));
    s.lights[0].outer_cone_deg = 40.0f;
    s.lights[0].inner_cone_deg = 35.0f;
    return s;
}

} // namespace

TEST_CASE("shadows: a scene without shadow-casting lights runs no shadow pass and casts no shadow rays",
          "[shadow][plan]") {
    Scene s = sphere_over_plane(LightType::point, 32);
    s.lights[0].cast_shadows = false;
    Comparison c = run_comparison(s);
    CHECK_FALSE(c.plan.shadow);
    CHECK(c.raster.counters.count("passes.shadow") == 0);
    CHECK(pass_ms(c.raster, "shadow") < 0.0);
    CHECK(c.truth.counters.count("rays.shadow") == 0);
    CHECK(c.truth.image.aovs.count("shadow") == 0);
    CHECK(c.raster.side_images.empty());

    s.lights[0].cast_shadows = true;  // the same scene with shadows: 6 cube faces, one ray per lit hit
    Comparison d = run_comparison(s);
    CHECK(d.plan.shadow);
    CHECK(d.plan.names() == std::vector<std::string>{"shadow"});
    CHECK(d.raster.counters.at("passes.shadow") == 6);
    CHECK(d.truth.counters.at("rays.shadow") > 0);
    CHECK(d.truth.counters.at("rays.shadow") <= d.truth.counters.at("rays.hit"));
    CHECK(d.raster.side_images.at("shadow_map_0_sun").width == 6 * 1024);  // faces side by side
    CHECK(d.mask_metrics.count("shadow") == 1);
    CHECK(d.mask_metrics.count("shadow_boundary") == 1);
}

TEST_CASE("shadows: no geometry means no shadow effect", "[shadow][plan]") {
    Scene s = overhead_scene({0.0f, 5.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 8);
    s.lights.push_back(shadow_light(LightType::point, {0.0f, 3.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 1.0f));
    CHECK_FALSE(plan_effects(s).shadow);
}

TEST_CASE("shadows: acne at 85 degrees, default tolerance vs zero bias", "[shadow][acne]") {
    Scene s = grazing_scene(85.0f);
    double with_default = acne_percent(s);
    s.lights[0].shadow.bias = 0.0f;
    s.lights[0].shadow.slope_bias = 0.0f;
    s.lights[0].shadow.normal_offset = 0.0f;
    s.lights[0].shadow.filter = ShadowFilter::none;
    double with_zero = acne_percent(s);
    WARN("acne at 85 deg (falsely shadowed % of the plane): default tolerance " << with_default << ", zero bias "
                                                                               << with_zero);
    CHECK(with_default < 0.1);
    CHECK(with_zero > 10.0);
}

TEST_CASE("shadows: the default tolerance is acne-free at every angle up to 85 degrees and with every filter",
          "[shadow][acne]") {
    for (float angle : {0.0f, 30.0f, 60.0f, 80.0f, 85.0f})
        for (ShadowFilter f : {ShadowFilter::none, ShadowFilter::pcf, ShadowFilter::bilinear}) {
            Scene s = grazing_scene(angle);
            s.camera.width = s.camera.height = 48;
            s.lights[0].shadow.filter = f;
            INFO("angle " << angle << " filter " << int(f));
            CHECK(acne_percent(s) < 0.1);
        }
}

TEST_CASE("shadows: peter-panning gap grows with the bias", "[shadow][peter-panning]") {
    std::ostringstream table;
    std::vector<int> gaps;
    for (float bias : {0.0f, 0.05f, 0.1f, 0.2f, 0.4f, 0.8f}) {
        Comparison c = run_comparison(wall_scene(bias));
        gaps.push_back(peter_panning_gap(c));
        table << " bias " << bias << ": " << gaps.back() << " px;";
    }
    WARN("peter-panning gap (pixels of 0.02 units at the shadow's start, wall 0.05 thick, light at 30 deg):"
         << table.str());
    for (std::size_t i = 1; i < gaps.size(); ++i) CHECK(gaps[i] >= gaps[i - 1]);
    CHECK(gaps.front() <= 1);
    CHECK(gaps.back() > gaps[2] + 10);
    // closed form: falsely lit while (s + 0.05) / cos 30 < tolerance, s the distance from the wall: at bias 0.8
    // (plus ~0.04 slope term) s < 0.68, i.e. ~34 pixels of 0.02.
    CHECK(gaps.back() == Approx(34).margin(5));
}

TEST_CASE("shadows: shadow-boundary error falls as the map grows from 256 to 4096", "[shadow][resolution]") {
    std::ostringstream table;
    std::vector<double> errors;
    for (int size : {256, 512, 1024, 2048, 4096}) {
        Scene s = sphere_over_plane(LightType::spot, 96);
        s.lights[0].shadow.map_size = size;
        Comparison c = run_comparison(s);
        errors.push_back(c.mask_metrics.at("shadow_boundary").mae);
        table << "\n  map " << size << ": boundary MAE " << errors.back() << ", raster shadow pass "
              << pass_ms(c.raster, "shadow") << " ms, truth shadow rays " << pass_ms(c.truth, "shadow_rays")
              << " ms (" << c.truth.counters.at("rays.shadow") << " rays)";
    }
    WARN("shadow-boundary error and cost vs map size (96x96 image, spot light):" << table.str());
    for (std::size_t i = 1; i < errors.size(); ++i) CHECK(errors[i] <= errors[i - 1] * 1.1 + 1e-4);
    CHECK(errors.back() < 0.5 * errors.front());
}

TEST_CASE("shadows: the truth's hard shadow of a sphere on a plane is the closed-form disk", "[shadow][truth]") {
    // Point light at L = (0, 4, 0), sphere centre C = (0, 1.5, 0): the shadow cone's half angle is
    // asin(r / |L - C|) and the shadow on y = 0 a disk of radius R = 4 tan(asin(r / 2.5)) about the origin.
    // The tessellated sphere lies between radius r_min = cos^2(pi / 256) r and r (truth_scenes.h).
    Scene s = overhead_scene({0.0f, 10.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 14.0f, 128);
    add_object(s, make_plane({6.0f, 6.0f}, {1.0f, 1.0f}, 1), glm::vec3(0.0f));
    add_object(s, make_sphere(0.5f, 256, 128, {1.0f, 1.0f}), {0.0f, 1.5f, 0.0f});
    s.lights.push_back(shadow_light(LightType::point, {0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 16.0f));
    RenderResult truth = render_truth(s, plan_effects(s));
    auto radius = [](double r) { return 4.0 * std::tan(std::asin(r / 2.5)); };
    double r_out = radius(0.5), r_in = radius(0.5 * std::pow(std::cos(glm::pi<double>() / 256.0), 2.0));
    glm::dmat4 inv = glm::inverse(glm::dmat4(view_projection(s.camera)));
    const Aov& mask = truth.image.aovs.at("shadow");
    int checked = 0, wrong = 0;
    double pixel = 2.0 * 10.0 * std::tan(glm::radians(7.0)) / 128.0;  // width of a pixel on the plane
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            if (truth.image.aovs.at("object_id").data[truth.image.index(x, y)] != 0.0f) continue;  // the plane only
            glm::dvec4 far = inv * glm::dvec4(2.0 * (x + 0.5) / 128.0 - 1.0, 1.0 - 2.0 * (y + 0.5) / 128.0, 1.0, 1.0);
            glm::dvec3 d = glm::dvec3(far) / far.w - glm::dvec3(s.camera.eye);
            glm::dvec3 p = glm::dvec3(s.camera.eye) + d * (-double(s.camera.eye.y) / d.y);
            double rho = std::hypot(p.x, p.z);
            if (rho > r_in - 0.01 * pixel && rho < r_out + 0.01 * pixel) continue;  // the tessellation's band
            bool expected = rho < r_in;
            ++checked;
            if ((mask.data[truth.image.index(x, y)] > 0.5f) != expected) ++wrong;
        }
    INFO("disk radius " << r_out << ", pixels checked " << checked);
    CHECK(checked > 5000);
    CHECK(wrong == 0);
}

TEST_CASE("shadows: the truth shades the same far from the origin (scene translated by 1e4)", "[shadow][truth]") {
    Scene s = wall_scene(0.002f);
    s.lights[0].type = LightType::point;  // a light with a position, translated too
    s.lights[0].position = {3.0f, 2.0f, 0.5f};
    s.camera.width = s.camera.height = 96;
    Scene moved = s;
    glm::vec3 offset(1e4f, 1e4f, -1e4f);
    for (Mesh& m : moved.meshes)
        for (glm::vec3& p : m.positions) p += offset;
    moved.camera.eye += offset, moved.camera.target += offset, moved.lights[0].position += offset;
    RenderResult a = render_truth(s, plan_effects(s)), b = render_truth(moved, plan_effects(moved));
    const Aov &ma = a.image.aovs.at("shadow"), &mb = b.image.aovs.at("shadow");
    std::size_t differ = 0, shadowed = 0, self_shadowed = 0;
    for (std::size_t i = 0; i < ma.data.size(); ++i) {
        differ += ma.data[i] != mb.data[i];
        shadowed += ma.data[i] > 0.5f;
    }
    // self-shadowing would darken the lit ground: the ground lit in `s` must be lit in `moved` too
    for (std::size_t i = 0; i < ma.data.size(); ++i)
        self_shadowed += (ma.data[i] < 0.5f && mb.data[i] > 0.5f && a.image.rgba[i].a == 1.0f);
    INFO("shadowed " << shadowed << ", differ " << differ << ", newly shadowed " << self_shadowed);
    CHECK(shadowed > 500);
    CHECK(double(differ) < 0.01 * double(ma.data.size()));  // float spacing at 1e4 moves the edges by < 1 px
    CHECK(double(self_shadowed) < 0.005 * double(ma.data.size()));
}

TEST_CASE("shadows: hard cases stay finite with bounded error", "[shadow][hard]") {
    SECTION("objects outside the spot light's frustum") {
        Scene s = sphere_over_plane(LightType::spot, 64);
        s.lights[0].outer_cone_deg = 8.0f, s.lights[0].inner_cone_deg = 6.0f;  // the sphere's edge and most
        add_object(s, make_box({0.5f, 0.5f, 0.5f}, {1.0f, 1.0f}, 1), {2.0f, 0.25f, 2.0f});  // of the plane outside
        Comparison c = run_comparison(s);
        CHECK(all_finite(c.raster.image));
        CHECK(c.metrics.nonfinite == 0);
        CHECK(c.metrics.percent_over < 5.0);
    }
    SECTION("a point light inside the scene's bounds, casters around it: cube-face seams") {
        Scene s = overhead_scene({-1.2f, 2.3f, 0.3f}, {1.0f, 0.0f, -0.4f}, 100.0f, 96);  // under the table top
        add_object(s, make_plane({12.0f, 12.0f}, {1.0f, 1.0f}, 1), glm::vec3(0.0f));
        add_object(s, make_box({6.0f, 0.2f, 6.0f}, {1.0f, 1.0f}, 4), {0.0f, 2.5f, 0.0f});  // a table above the light
        for (int i = 0; i < 4; ++i)  // its legs, one on each diagonal (where three cube faces meet)
            add_object(s, make_box({0.2f, 2.4f, 0.2f}, {1.0f, 1.0f}, 1),
                       {i & 1 ? 0.8f : -0.8f, 1.2f, i & 2 ? 0.8f : -0.8f});
        s.lights.push_back(shadow_light(LightType::point, {0.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 6.0f));
        Comparison c = run_comparison(s);
        CHECK(c.raster.counters.at("passes.shadow") == 6);
        CHECK(all_finite(c.raster.image));
        const Aov& band = c.truth.image.aovs.at("shadow_boundary");
        std::size_t false_dark = 0;  // falsely shadowed away from the shadows' edges: acne or seams
        for (std::size_t i = 0; i < band.data.size(); ++i)
            false_dark += band.data[i] < 0.5f && c.truth.image.rgba[i].a == 1.0f &&
                          luminance(c.raster.image.rgba[i]) < luminance(c.truth.image.rgba[i]) - 0.02f;
        double percent = 100.0 * double(false_dark) / double(covered(c.truth.image));
        WARN("point light inside the scene's bounds (cube seams): falsely shadowed off the shadow edges "
             << percent << "%, shadow pixels " << c.mask_metrics.at("shadow").pixels << ", over 1e-3: "
             << c.metrics.percent_over << "%");
        CHECK(c.mask_metrics.at("shadow").pixels > 500);
        CHECK(percent < 0.5);
        CHECK(c.mask_metrics.at("shadow").mae < 0.05);
    }
    SECTION("a near plane that cuts through a caster") {
        Scene s = sphere_over_plane(LightType::point, 64);
        s.lights[0].shadow.near = 2.6f;  // the light is ~2.5 from the sphere's centre: its top half is clipped
        Comparison c = run_comparison(s);
        CHECK(all_finite(c.raster.image));
        CHECK(c.metrics.nonfinite == 0);
        CHECK(c.metrics.percent_over < 20.0);  // bounded: the clipped part of the caster casts nothing
    }
}

TEST_CASE("shadows: the glTF samples ShadowsSpot and ShadowsDirectional load and compare", "[shadow][gltf]") {
    for (const char* file : {"gltf/ShadowsSpot/glTF/shadows-spot.gltf", "gltf/ShadowsDirectional/glTF/shadows-directional.gltf"}) {
        if (!have_shared_data(file)) continue;
        INFO(file);
        Scene s = load_scene(shared_data(file), {{"camera.width", "192"}, {"camera.height", "108"}});
        REQUIRE(s.lights.size() == 1);
        CHECK(s.lights[0].cast_shadows);
        CHECK(s.lights[0].type == (std::string(file).find("Spot") != std::string::npos ? LightType::spot
                                                                                       : LightType::directional));
        bool spot = std::string(file).find("Spot") != std::string::npos;
        // ShadowsSpot's light sits inside its alpha-blended gizmo cone, which must not block it
        CHECK(all_meshes_cast_shadows(s) == !spot);
        Comparison c = run_comparison(s);
        CHECK(c.plan.shadow);
        CHECK(c.raster.counters.at("passes.shadow") == 1);
        CHECK(c.truth.counters.at("rays.shadow") > 0);
        CHECK(c.mask_metrics.at("shadow").pixels > 40);
        CHECK(c.metrics.nonfinite == 0);
        WARN(file << ": shadow pixels " << c.mask_metrics.at("shadow").pixels << ", MAE all " << c.metrics.mae
                  << ", in shadow " << c.mask_metrics.at("shadow").mae << ", boundary "
                  << c.mask_metrics.at("shadow_boundary").mae << "; shadow pass " << pass_ms(c.raster, "shadow")
                  << " ms, shadow rays " << pass_ms(c.truth, "shadow_rays") << " ms");
        CHECK(c.mask_metrics.at("shadow").percent_over < 10.0);
    }
}

TEST_CASE("shadows: fig15_11 runs end to end, writes the shadow map, and a bad map size exits 4",
          "[shadow][app][e2e]") {
    fs::path dir = temp_dir("shadow-e2e");
    CommandResult r = run_rastertruth("run fig15_11_shadow_mapping -o " + (dir / "out").string() +
                                          " --set camera.width=96 --set camera.height=96"
                                          " --set lights.0.shadow.map_size=256 --repeat 2",
                                      dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(dir / "out" / "shadow_map_0_lamp.exr"));
    std::string report = slurp(dir / "out" / "report.json");
    CHECK(report.find("\"passes.shadow\": 6") != std::string::npos);
    CHECK(report.find("\"rays.shadow\"") != std::string::npos);
    CHECK(report.find("\"shadow_boundary\"") != std::string::npos);
    CHECK(slurp(dir / "out" / "report.html").find("Shadow mapping (section 15.5.2") != std::string::npos);
    // The truth's shadow_rays time is a share of the primary pass's thread time: labelled so in JSON and HTML.
    const nlohmann::json shadow_rays =
        nlohmann::json::parse(report)["renderers"]["truth"]["time_stats"]["passes"]["shadow_rays"];
    CHECK(shadow_rays["estimate"] == true);
    CHECK(shadow_rays["note"].get<std::string>().find("primary_rays") != std::string::npos);
    CHECK(shadow_rays["samples"].size() == 2);
    CHECK(slurp(dir / "out" / "report.html").find("<strong>estimate</strong>") != std::string::npos);

    CommandResult bad = run_rastertruth("run fig15_11_shadow_mapping -o " + (dir / "bad").string() +
                                            " --set lights.0.shadow.map_size=3",
                                        dir);
    CHECK(bad.exit_code == 4);
    CHECK(bad.err.find("lights.0.shadow.map_size") != std::string::npos);
}
