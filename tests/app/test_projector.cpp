// Projector texture mapping (15.4) against its ground truth, end to end through run_comparison: the plan and its
// counters, a projected ramp against the closed form, per-fragment against per-vertex division, occlusion, and
// the hard cases (w_t = 0 at a vertex, a triangle across the projector's plane, grazing, the projector inside an
// object, thread-count independence). Images are small (<= 128 pixels); figures measured are printed with WARN.
#include "app/comparison.h"
#include "core/camera_rays.h"
#include "core/projector.h"
#include "core/scene_load.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "app/sweep/truth_config.h"
#include "tests/app/run_command.h"
#include "tests/app/shadow_scenes.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>

using namespace rt;
using namespace rt::test;

namespace {

// Error over the pixels of `mask` (truth AOV) that are not on a silhouette: RMSE and max of the RGB channels.
struct MaskedError {
    double rmse = 0.0, max = 0.0, mean = 0.0;
    std::size_t pixels = 0;
};

MaskedError masked_error(const Comparison& c, const std::string& mask) {
    const Image& t = c.truth.image;
    const Aov& m = t.aovs.at(mask);
    const Aov& silhouette = t.aovs.at("silhouette");
    MaskedError e;
    double sum2 = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < t.pixel_count(); ++i) {
        if (m.data[i] < 0.5f || silhouette.data[i] > 0.5f) continue;
        for (int k = 0; k < 3; ++k) {
            double d = std::abs(double(t.rgba[i][k]) - double(c.raster.image.rgba[i][k]));
            sum2 += d * d, sum += d, e.max = std::max(e.max, d);
        }
        ++e.pixels;
    }
    if (e.pixels) e.rmse = std::sqrt(sum2 / (3.0 * double(e.pixels))), e.mean = sum / (3.0 * double(e.pixels));
    return e;
}

std::size_t mask_count(const Image& truth, const std::string& mask) {
    const Aov& m = truth.aovs.at(mask);
    return std::size_t(std::count_if(m.data.begin(), m.data.end(), [](float v) { return v > 0.5f; }));
}

double pass_ms(const RenderResult& r, const std::string& name) {
    for (const PassTime& p : r.passes)
        if (p.name == name) return p.ms;
    return -1.0;
}

Scene builtin(const std::string& name, int pixels, std::vector<Override> more = {}) {
    more.push_back({"camera.width", std::to_string(pixels)});
    more.push_back({"camera.height", std::to_string(pixels)});
    return load_scene(std::string(RT_SOURCE_DIR) + "/scenes/" + name + ".json", more);
}

Projector projector(glm::vec3 position, glm::vec3 target, float fov_deg, int image) {
    Projector p;
    p.name = "slide";
    p.position = position;
    p.target = target;
    p.fov_y_deg = fov_deg;
    p.image = image;
    p.intensity = 20.0f;
    return p;
}

// A ramp slide: texel (i, j) = ((i + 0.5) / n, (j + 0.5) / n, 1), j from the top row. Bilinear filtering
// reproduces a linear ramp exactly, so R / B = texture u = x_t and G / B = texture v = 1 - y_t at every point
// at least half a texel inside the image.
Texture ramp_texture(int n) {
    Image img(n, n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            img.at(i, j) = glm::vec4((float(i) + 0.5f) / float(n), (float(j) + 0.5f) / float(n), 1.0f, 1.0f);
    return make_texture("ramp", img);
}

// The plane z = 0 (two triangles, 4 x 4), seen straight on from (0, 0, 4) with a 40-degree field of view,
// lit only by a projector at (-3, 1, 3) aimed at the origin (45 degrees off the plane's normal, close: strong
// perspective), projecting the ramp.
Scene ramp_scene(int pixels) {
    Scene s = overhead_scene({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, pixels);
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.ambient = glm::vec3(0.0f);
    s.materials[0].diffuse = glm::vec3(1.0f);
    s.textures.push_back(ramp_texture(64));
    add_object(s, make_plane({4.0f, 4.0f}, {1.0f, 1.0f}, 1), glm::vec3(0.0f), {90.0f, 0.0f, 0.0f});
    s.projectors.push_back(projector({-3.0f, 1.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 50.0f, 0));
    return s;
}

// The analytic (x_t, y_t) of pixel (x, y) of ramp_scene: the camera ray meets z = 0 at 4 * ndc * tan(20 deg),
// mapped through the projector's frame (built here from its definition, not from core/projector.cpp).
glm::dvec2 analytic_st(const Scene& s, int x, int y) {
    double t = std::tan(glm::radians(20.0));
    glm::dvec2 ndc = pixel_to_ndc(x + 0.5, y + 0.5, s.camera.width, s.camera.height);
    glm::dvec3 point(4.0 * ndc.x * t, 4.0 * ndc.y * t, 0.0);
    const Projector& p = s.projectors[0];
    glm::dvec3 f = glm::normalize(glm::dvec3(p.target) - glm::dvec3(p.position));
    glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(p.up)));
    glm::dvec3 u = glm::cross(r, f);
    glm::dvec3 d = point - glm::dvec3(p.position);
    double tp = std::tan(glm::radians(double(p.fov_y_deg)) / 2.0), w = glm::dot(d, f);
    return {0.5 + 0.5 * glm::dot(d, r) / (w * tp * double(p.aspect)), 0.5 + 0.5 * glm::dot(d, u) / (w * tp)};
}

// Largest |measured - analytic| of (x_t, 1 - y_t) over the pixels whose analytic point is inside the ramp's
// exact range (at least a texel from the image's edge); `count` gets how many there were.
double ramp_error(const Scene& s, const Image& image, std::size_t& count) {
    double worst = 0.0;
    count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            glm::dvec2 st = analytic_st(s, x, y);
            if (st.x < 0.02 || st.x > 0.98 || st.y < 0.02 || st.y > 0.98) continue;
            glm::vec4 c = image.at(x, y);
            REQUIRE(c.b > 0.0f);
            worst = std::max({worst, std::abs(double(c.r / c.b) - st.x), std::abs(double(c.g / c.b) - (1.0 - st.y))});
            ++count;
        }
    return worst;
}

bool finite(const RenderResult& r) { return rt::test::all_finite(r.image); }

bool same_bits(const Image& a, const Image& b) {
    return a.rgba.size() == b.rgba.size() && std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) == 0;
}

// The raster and truth colours with 1 and with 2 threads are the same bits.
void check_thread_independence(const Scene& s) {
    EffectPlan plan = plan_effects(s);
    RenderResult r1, t1, r2, t2;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        r1 = render_raster(s, plan);
        t1 = render_truth(s, plan);
    }
    {
        tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
        r2 = render_raster(s, plan);
        t2 = render_truth(s, plan);
    }
    CHECK(same_bits(r1.image, r2.image));
    CHECK(same_bits(t1.image, t2.image));
    CHECK(r1.counters == r2.counters);
    CHECK(t1.counters == t2.counters);
}

// Pixels where the raster differs from the same scene's raster without the projector.
std::size_t changed_pixels(const Scene& with, const RenderResult& raster) {
    Scene without = with;
    without.projectors.clear();
    RenderResult base = render_raster(without, plan_effects(without));
    std::size_t n = 0;
    for (std::size_t i = 0; i < base.image.pixel_count(); ++i) n += base.image.rgba[i] != raster.image.rgba[i];
    return n;
}

} // namespace

TEST_CASE("projector: a scene without a projector does no projector work in either renderer", "[projector][plan]") {
    Scene s = ramp_scene(32);
    s.projectors.clear();
    Comparison c = run_comparison(s);
    CHECK_FALSE(c.plan.projector);
    CHECK(c.raster.counters.count("fragments.projector") == 0);
    CHECK(c.truth.counters.count("rays.projector") == 0);
    CHECK(pass_ms(c.truth, "projector_rays") < 0.0);
    CHECK(c.truth.image.aovs.count("projector_lit") == 0);

    Scene off = ramp_scene(32);  // a projector of intensity 0 throws nothing: not in the plan either
    off.projectors[0].intensity = 0.0f;
    CHECK_FALSE(plan_effects(off).projector);

    Comparison d = run_comparison(ramp_scene(32));
    CHECK(d.plan.names() == std::vector<std::string>{"projector"});
    CHECK(d.raster.counters.at("fragments.projector") == d.raster.counters.at("fragments.shaded"));
    CHECK(d.truth.counters.at("rays.projector") > 0);
    CHECK(d.truth.counters.at("rays.projector") <= d.truth.counters.at("rays.hit"));
    CHECK(d.truth.counters.at("rays.projector") == mask_count(d.truth.image, "projector_lit"));  // nothing occludes
    CHECK(pass_ms(d.truth, "projector_rays") >= 0.0);
    CHECK(d.mask_metrics.count("projector_lit") == 1);
    CHECK(d.mask_metrics.count("projector_occluded") == 1);
}

TEST_CASE("projector: per-fragment division gives the analytic projected coordinates and per-vertex does not",
          "[projector][closed_form]") {
    Scene s = ramp_scene(64);
    Comparison c = run_comparison(s);
    std::size_t n_raster = 0, n_truth = 0;
    double raster_err = ramp_error(s, c.raster.image, n_raster);
    double truth_err = ramp_error(s, c.truth.image, n_truth);
    WARN("ramp: per_fragment max |st - analytic| raster " << raster_err << ", truth " << truth_err << " over "
                                                          << n_raster << " pixels");
    CHECK(n_raster > 1000);  // the projection covers a good part of the 64 x 64 image
    CHECK(raster_err < 1e-5);  // measured 1.7e-7
    CHECK(truth_err < 1e-5);

    s.projectors[0].divide = ProjectorDivide::per_vertex;
    RenderResult bent = render_raster(s, plan_effects(s));
    std::size_t n = 0;
    double vertex_err = ramp_error(s, bent.image, n);
    WARN("ramp: per_vertex max |st - analytic| " << vertex_err);
    CHECK(vertex_err > 0.03);  // the chapter's warning: over a thousand times worse here
}

TEST_CASE("projector: fig15_4 per-fragment agrees with the truth where lit and per-vertex is clearly worse",
          "[projector][fig15_4]") {
    Comparison c = run_comparison(builtin("fig15_4_projector", 128));
    MaskedError good = masked_error(c, "projector_lit");
    Comparison v = run_comparison(builtin("fig15_4_projector", 128, {{"projectors.0.divide", "per_vertex"}}));
    MaskedError bad = masked_error(v, "projector_lit");
    WARN("fig15_4 at 128: projector_lit off silhouettes, per_fragment RMSE " << good.rmse << " max " << good.max
                                                                              << " over " << good.pixels
                                                                              << " pixels; per_vertex RMSE "
                                                                              << bad.rmse << " max " << bad.max);
    REQUIRE(good.pixels > 2000);
    CHECK(good.rmse < 1e-4);  // measured 1.5e-6, max 7e-5: bilinear lookups a float rounding apart at check edges
    CHECK(good.max < 1e-3);
    CHECK(bad.rmse > 10.0 * good.rmse);
    CHECK(bad.rmse > 0.02);
    const Image& t = c.truth.image;  // the cube's faces see the projector; only the ground behind it is occluded
    std::size_t cube_occluded = 0, ground_occluded = 0;
    for (std::size_t i = 0; i < t.pixel_count(); ++i)
        if (t.aovs.at("projector_occluded").data[i] > 0.5f)
            ++(t.aovs.at("object_id").data[i] == 1.0f ? cube_occluded : ground_occluded);
    CHECK(cube_occluded == 0);
    CHECK(ground_occluded > 100);
}

TEST_CASE("projector: an occluder leaves a shadow in the truth that the raster side projects through",
          "[projector][occlusion]") {
    Comparison c = run_comparison(builtin("fig15_4_projector_occluded", 128));
    std::size_t occluded = mask_count(c.truth.image, "projector_occluded");
    MaskedError there = masked_error(c, "projector_occluded");
    MaskedError lit = masked_error(c, "projector_lit");
    WARN("occluded scene at 128: " << occluded << " occluded pixels, mean error there " << there.mean << " RMSE "
                                   << there.rmse << "; lit RMSE " << lit.rmse);
    CHECK(occluded > 300);
    CHECK(there.mean > 0.1);             // the raster lights what the truth leaves in shadow
    CHECK(lit.rmse < 1e-4);  // measured 2e-6
    CHECK(c.mask_metrics.at("projector_occluded").pixels == occluded);
}

// Ground y = 0 from z = -6 to z = far_z under a projector at (0, 2, 2) aimed at (0, 0, -2): its plane
// (w_t = 0) meets the ground at z = 3, so far_z = 3 puts a row of vertices exactly at w_t = 0 and far_z = 7
// makes the ground's triangles cross the plane.
Scene across_plane_scene(float far_z) {
    Scene s = overhead_scene({0.0f, 9.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 80.0f, 48);
    s.textures.push_back(make_checkerboard("checks", 64, 8, glm::vec4(1.0f), glm::vec4(0.2f, 0.3f, 0.9f, 1.0f)));
    float depth = far_z + 6.0f;
    add_object(s, make_plane({12.0f, depth}, {1.0f, 1.0f}, 1), {0.0f, 0.0f, far_z - 0.5f * depth});
    s.projectors.push_back(projector({0.0f, 2.0f, 2.0f}, {0.0f, 0.0f, -2.0f}, 60.0f, 0));
    return s;
}

TEST_CASE("projector: a vertex exactly on the projector's plane and triangles across it stay finite without back-projection",
          "[projector][hard]") {
    for (float far_z : {3.0f, 7.0f}) {
        INFO("ground to z = " << far_z);
        Scene s = across_plane_scene(far_z);
        glm::dvec4 q = projector_matrix(s.projectors[0]) * glm::dvec4(0.0, 0.0, 3.0, 1.0);
        CHECK(std::abs(q.w) < 1e-12);  // the vertex row at z = 3 is on the plane w_t = 0
        Comparison c = run_comparison(s);
        CHECK(c.metrics.nonfinite == 0);
        CHECK(mask_count(c.truth.image, "projector_lit") > 100);
        CHECK(masked_error(c, "projector_lit").rmse < 1e-4);
        CHECK(c.metrics.max < 0.05);  // nothing behind the projector is lit in either renderer
        Scene v = s;
        v.projectors[0].divide = ProjectorDivide::per_vertex;
        CHECK(finite(render_raster(v, plan_effects(v))));
        check_thread_independence(s);

        // Turned round, the whole visible ground is behind the projector: guarded, nothing changes; the
        // unguarded shader lights the ground with the mirrored image.
        s.projectors[0].position = {0.0f, 2.0f, 8.0f};
        s.projectors[0].target = {0.0f, 2.5f, 12.0f};
        CHECK(changed_pixels(s, render_raster(s, plan_effects(s))) == 0);
        s.projectors[0].back_projection = true;
        RenderResult back = render_raster(s, plan_effects(s));
        CHECK(finite(back));
        CHECK(changed_pixels(s, back) > 100);
        CHECK(run_comparison(s).metrics.max > 0.1);  // the truth never back-projects
    }
}

TEST_CASE("projector: grazing projection and a projector inside an object stay finite and deterministic",
          "[projector][hard]") {
    Scene grazing = ramp_scene(48);  // the projector 89.5 degrees off the plane's normal
    float a = glm::radians(89.5f);
    grazing.projectors[0].position = {-3.0f * std::sin(a), 0.0f, 3.0f * std::cos(a)};
    grazing.projectors[0].fov_y_deg = 60.0f;
    Comparison g = run_comparison(grazing);
    CHECK(g.metrics.nonfinite == 0);
    CHECK(mask_count(g.truth.image, "projector_lit") > 100);
    CHECK(masked_error(g, "projector_lit").rmse < 1e-4);
    check_thread_independence(grazing);

    Scene inside = ramp_scene(48);  // the projector inside a closed box standing on the plane
    add_object(inside, make_box({1.0f, 1.0f, 1.0f}, {1.0f, 1.0f}, 1), {0.0f, 0.0f, 0.6f});
    inside.projectors[0].position = {0.0f, 0.0f, 0.6f};
    inside.projectors[0].target = {0.0f, 0.0f, 0.0f};
    inside.projectors[0].up = {0.0f, 1.0f, 0.0f};
    inside.projectors[0].fov_y_deg = 150.0f;
    Comparison c = run_comparison(inside);
    CHECK(c.metrics.nonfinite == 0);
    CHECK(mask_count(c.truth.image, "projector_lit") == 0);       // the box hides it from everything seen
    CHECK(mask_count(c.truth.image, "projector_occluded") > 100);
    check_thread_independence(inside);
}

TEST_CASE("projector: fig15_4 runs end to end with per_vertex and a bad divide mode exits 4 naming the key",
          "[projector][e2e]") {
    namespace fs = std::filesystem;
    const fs::path dir = temp_dir("projector");
    const std::string small = " --set camera.width=32 --set camera.height=32";
    CommandResult r = run_rastertruth("run fig15_4_projector -o " + (dir / "out").string() + small +
                                          " --set projectors.0.divide=per_vertex --repeat 1", dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["effects"] == nlohmann::json::array({"projector"}));
    CHECK(report["renderers"]["truth"]["counters"]["rays.projector"].get<int>() > 0);
    CHECK(report["renderers"]["truth"]["time_ms"]["passes"].contains("projector_rays"));
    CHECK(report["metrics"]["masks"].contains("projector_lit"));
    CHECK(report["metrics"]["masks"]["projector_lit"]["rmse"].get<double>() > 0.01);  // per_vertex bends
    CHECK(slurp(dir / "out" / "report.html").find("Projector texture mapping (section 15.4") != std::string::npos);

    CommandResult bad = run_rastertruth("run fig15_4_projector -o " + (dir / "bad").string() + small +
                                            " --set projectors.0.divide=sideways", dir);
    CHECK(bad.exit_code == 4);
    CHECK(bad.err.find("projectors.0.divide") != std::string::npos);

    CHECK_FALSE(affects_truth("projectors.0.divide"));  // sweeps over them reuse the truth
    CHECK_FALSE(affects_truth("projectors.1.back_projection"));
    CHECK(affects_truth("projectors.0.intensity"));
    CHECK(affects_truth("projectors.0.position"));
}

TEST_CASE("projector: a mirror shows the projected light in the truth too", "[projector][reflection][app]") {
    // fig15_4 with its ground turned into a mirror: the cube's projector-lit faces are seen in it. The truth's
    // reflected rays must shade what they hit with the projector's exact light (and cast its visibility rays),
    // as the raster's cube-map faces do with the projected varying.
    std::vector<Override> mirror_ground = {parse_override("materials.0.mirror=true"),
                                           parse_override("truth.max_depth=3")};
    Scene lit = builtin("fig15_4_projector", 64, mirror_ground);
    mirror_ground.push_back(parse_override("projectors.0.intensity=0"));
    Scene dark = builtin("fig15_4_projector", 64, mirror_ground);
    RenderResult with = render_truth(lit, plan_effects(lit));
    RenderResult without = render_truth(dark, plan_effects(dark));
    const std::vector<float>& mirror = with.image.aovs.at("mirror").data;
    int brighter = 0;
    for (std::size_t i = 0; i < mirror.size(); ++i)
        if (mirror[i] > 0.5f && with.image.rgba[i].r > without.image.rgba[i].r + 0.01f) ++brighter;
    WARN(brighter << " mirror pixels show projected light; rays.projector " << with.counters.at("rays.projector"));
    CHECK(brighter > 50);
    // every lit primary hit casts one ray (nothing else projects here), so secondary hits add to the count
    CHECK(with.counters.at("rays.projector") > with.counters.at("rays.hit") - std::uint64_t(std::count(
                                                     mirror.begin(), mirror.end(), 1.0f)));
}

TEST_CASE("projector: B is the chapter's makeTranslation(0.5, 0.5, 0.5) * makeScale(0.5, 0.5, 1)", "[projector]") {
    Projector p;
    p.position = {1.0f, 2.0f, 3.0f};
    p.target = {0.0f, 0.0f, 0.0f};
    glm::dmat4 view = glm::lookAt(glm::dvec3(p.position), glm::dvec3(p.target), glm::dvec3(p.up));
    glm::dmat4 projection = glm::perspective(glm::radians(double(p.fov_y_deg)), double(p.aspect), 0.05, 1e4);
    glm::dmat4 pv = projection * view, b = projector_matrix(p);
    for (int c = 0; c < 4; ++c) {
        // x_t w_t = (x_c + w_c) / 2, y_t w_t likewise, z_t w_t = z_c + w_c / 2 (z unscaled), w_t = w_c
        CHECK(b[c][0] == Approx(0.5 * pv[c][0] + 0.5 * pv[c][3]));
        CHECK(b[c][1] == Approx(0.5 * pv[c][1] + 0.5 * pv[c][3]));
        CHECK(b[c][2] == Approx(pv[c][2] + 0.5 * pv[c][3]));
        CHECK(b[c][3] == Approx(pv[c][3]));
    }
}
