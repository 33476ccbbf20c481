// Normal mapping (15.2) against its ground truth, end to end: the plan and its counters, the fig15_2 height
// field's error as the baked map's resolution and bit depth change, the error left at silhouettes, the glTF
// NormalTangentTest's orientation (no flipped green channel) and raster/truth parity on it, and the same bits
// with 1 and 2 threads. Images are small (<= 128 pixels); measured figures are printed with WARN.
#include "app/comparison.h"
#include "app/mixed_render.h"
#include "app/sweep/truth_config.h"
#include "core/error.h"
#include "core/height_field.h"
#include "compare/metrics.h"
#include "core/scene_load.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <tbb/global_control.h>

#include <cstring>

using namespace rt;
using namespace rt::test;

namespace {

const std::string fig15_2 = "scenes/fig15_2_normal_mapping.json";

Scene fig15_2_scene(int pixels, std::vector<Override> more = {}) {
    std::vector<Override> o = {{"camera.width", std::to_string(pixels)}, {"camera.height", std::to_string(pixels)}};
    o.insert(o.end(), more.begin(), more.end());
    return load_scene(source_dir(fig15_2), o);
}

const float* mask(const Image& image, const std::string& name) {
    auto it = image.aovs.find(name);
    return it == image.aovs.end() ? nullptr : it->second.data.data();
}

// 1 where the truth's pixel is normal-mapped and away from silhouettes.
std::vector<float> interior_mask(const Image& truth) {
    const float* nm = mask(truth, "normal_mapped");
    const float* sil = mask(truth, "silhouette");
    std::vector<float> m(truth.pixel_count(), 0.0f);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = nm[i] > 0.5f && sil[i] < 0.5f ? 1.0f : 0.0f;
    return m;
}

bool has_pass(const RenderResult& r, const std::string& name) {
    for (const PassTime& p : r.passes)
        if (p.name == name) return true;
    return false;
}

bool same_bits(const Image& a, const Image& b) {
    return a.rgba.size() == b.rgba.size() &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) == 0;
}

} // namespace

TEST_CASE("a scene without normal maps bakes no texels and builds no fine mesh", "[app][normal_map]") {
    Scene s = load_scene(source_dir("scenes/fig15_1_basic_texturing.json"), {{"camera.width", "32"}, {"camera.height", "32"}});
    EffectPlan plan = plan_effects(s);
    CHECK_FALSE(plan.normal_map);
    RenderResult raster = render_raster(s, plan), truth = render_truth(s, plan);
    CHECK(raster.counters.count("normal_map.baked_texels") == 0);
    CHECK(truth.counters.count("triangles.fine_mesh") == 0);
    CHECK_FALSE(has_pass(raster, "normal_map_bake"));
    CHECK_FALSE(has_pass(truth, "fine_mesh"));
    CHECK(truth.image.aovs.count("normal_mapped") == 0);
    CHECK(s.height_fields.empty());
}

TEST_CASE("a height field bakes resolution^2 texels for the raster and a fine mesh for the truth", "[app][normal_map]") {
    Scene s = fig15_2_scene(32, {{"objects.0.normal_map.resolution", "100"}, {"objects.0.fine_subdivisions", "64"}});
    EffectPlan plan = plan_effects(s);
    CHECK(plan.normal_map);
    RenderResult raster = render_raster(s, plan), truth = render_truth(s, plan);
    CHECK(raster.counters.at("normal_map.baked_texels") == 100u * 100u);
    CHECK(truth.counters.at("triangles.fine_mesh") == 2u * 64u * 64u);
    CHECK(has_pass(raster, "normal_map_bake"));
    CHECK(has_pass(truth, "fine_mesh"));
    // Each renderer sees only its own mesh: the raster two triangles, the truth the fine mesh.
    CHECK(raster.counters.at("triangles.submitted") == 2u);
    CHECK(truth.image.aovs.count("normal_mapped") == 1);
    // The loaded scene stays plain data: the meshes and maps were built by the renderers, not into it.
    CHECK(s.meshes.size() == 0);
    CHECK(s.built.baked_texels == 0);
}

TEST_CASE("the raster's shadow map is fitted to the raster's own geometry, not the truth's fine mesh", "[app][normal_map][shadow]") {
    // The coarse mesh does not depend on the amplitude; the fine mesh rises by up to `amplitude`. With the
    // fine mesh among the shadow map's bounds, the two maps below would differ.
    auto shadow_map = [](const char* amplitude) {
        Scene s = fig15_2_scene(32, {{"lights.0.cast_shadows", "true"}, {"objects.0.amplitude", amplitude}});
        RenderResult r = render_raster(s, plan_effects(s));
        REQUIRE(r.side_images.size() == 1);
        return r.side_images.begin()->second;
    };
    Image flat = shadow_map("0"), bumpy = shadow_map("0.8");
    CHECK(flat.width > 0);
    CHECK(same_bits(flat, bumpy));
}

// fig15_2 seen from straight above: parallax (which no map resolution removes) is smallest there, so what is
// left of the error is the map's own: resolution and quantisation.
const std::vector<Override> overhead = {{"camera.eye", "[0, 5, 0]"}, {"camera.target", "[0, 0, 0]"}, {"camera.up", "[0, 0, -1]"}};

TEST_CASE("fig15_2 error on normal-mapped pixels falls with map resolution and bit depth", "[app][normal_map]") {
    Scene base = fig15_2_scene(128, overhead);
    EffectPlan plan = plan_effects(base);
    RenderResult truth = render_truth(base, plan);  // the map's parameters do not change the truth
    std::vector<float> interior = interior_mask(truth.image);
    auto rmse = [&](int resolution, int bits) {
        std::vector<Override> o = overhead;
        o.push_back({"objects.0.normal_map.resolution", std::to_string(resolution)});
        o.push_back({"objects.0.normal_map.bit_depth", std::to_string(bits)});
        Scene s = fig15_2_scene(128, o);
        RenderResult raster = render_raster(s, plan_effects(s));
        return compute_metrics(truth.image, raster.image, 1e-3f, interior.data()).rmse;
    };
    double r8 = rmse(8, 8), r32 = rmse(32, 8), r128 = rmse(128, 8), r512 = rmse(512, 8), r512_16 = rmse(512, 16);
    WARN("fig15_2 from above at 128x128, RMSE on normal_mapped minus silhouette: res 8: " << r8 << ", 32: " << r32 << ", 128: "
         << r128 << ", 512 (8 bit): " << r512 << ", 512 (16 bit): " << r512_16);
    // Measured: 0.142, 0.0188, 0.00965, 0.00951 and 0.00920 (16 bits); what stays is parallax off the centre.
    CHECK(r8 > r32);
    CHECK(r32 > r128);
    CHECK(r128 > r512);
    CHECK(r512_16 < r512);
}

TEST_CASE("fig15_2 error near silhouettes is what normal mapping leaves out", "[app][normal_map]") {
    // A low view: the bumps near the far edge stand above the flat quad's edge against the sky. Those pixels
    // are surface in the truth and background in the raster: no normal map can draw them.
    Comparison c = run_comparison(fig15_2_scene(96, {{"camera.eye", "[0, 0.7, 3.4]"}, {"objects.0.amplitude", "0.1"}}));
    REQUIRE(c.mask_metrics.count("silhouette") == 1);
    std::vector<float> uncovered(c.truth.image.pixel_count(), 0.0f);
    std::size_t count = 0;
    for (std::size_t i = 0; i < uncovered.size(); ++i)
        if (c.truth.image.rgba[i].a > 0.5f && c.raster.image.rgba[i].a < 0.5f) uncovered[i] = 1.0f, ++count;
    double sil = c.mask_metrics.at("silhouette").rmse;
    double missing = compute_metrics(c.truth.image, c.raster.image, 1e-3f, uncovered.data()).rmse;
    WARN("fig15_2 at 96x96 from a low view: " << count << " pixels of bumps above the flat edge (RMSE " << missing
                                               << "), RMSE over the silhouette mask " << sil);
    CHECK(count >= 20);
    CHECK(missing > 0.2);  // the surface's colour against the sky's
    CHECK(sil > 0.05);
}

TEST_CASE("fig15_2 with shadows: the bumps shadow each other only in the truth", "[app][normal_map]") {
    // Slopes of 0.15 * pi * 5 / 4 = 0.59 (30 degrees) face away from a sun 17 degrees high: the fine mesh
    // shadows itself; the raster's shadow map sees the flat quad, which shadows nothing.
    Comparison c = run_comparison(fig15_2_scene(64, {{"lights.0.cast_shadows", "true"}, {"objects.0.amplitude", "0.15"}}));
    REQUIRE(c.mask_metrics.count("shadow") == 1);
    const Metrics& shadow = c.mask_metrics.at("shadow");
    WARN("fig15_2 with shadows at 64x64: " << shadow.pixels << " self-shadowed pixels in the truth, RMSE " << shadow.rmse);
    CHECK(shadow.pixels > 100);
    CHECK(shadow.rmse > 0.1);
}

TEST_CASE("fig15_2 renders the same bits with 1 and 2 threads", "[app][normal_map]") {
    Scene s = fig15_2_scene(48, {{"objects.0.fine_subdivisions", "64"}});
    EffectPlan plan = plan_effects(s);
    auto render = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        Scene again = fig15_2_scene(48, {{"objects.0.fine_subdivisions", "64"}});  // the bake runs on threads too
        return std::make_pair(render_raster(again, plan), render_truth(again, plan));
    };
    auto one = render(1), two = render(2);
    CHECK(same_bits(one.first.image, two.first.image));
    CHECK(same_bits(one.second.image, two.second.image));
}

namespace {

const std::string normal_tangent_test = "gltf/NormalTangentTest/glTF/NormalTangentTest.gltf";
const std::string normal_tangent_mirror_test = "gltf/NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf";

// NormalTangentTest lit from straight above the camera, so that a flipped green channel (n.y) would show.
Scene normal_tangent_scene(int pixels, const std::string& file = normal_tangent_test) {
    Scene s = load_scene(shared_data(file),
                         {{"camera.width", std::to_string(pixels)}, {"camera.height", std::to_string(pixels)}});
    REQUIRE(s.lights.size() == 1);
    float d = glm::length(s.camera.target - s.camera.eye);
    s.lights[0].position = s.camera.eye + glm::vec3(0.0f, d, 0.0f);
    return s;
}

// The best agreement, over horizontal shifts dx in [4, 0.15 w], of the normal AOV with itself shifted by dx: the
// model's left cell of each pair is real geometry, its right cell the normal-mapped quad made to look the
// same, so at the pair's offset the right cells' normals repeat the left cells'. Mean dot product over the
// pixels covered at both ends.
double best_pair_agreement(const Image& image, int& best_dx) {
    const std::vector<float>& n = image.aovs.at("normal").data;
    double best = -2.0;
    for (int dx = 4; dx <= image.width * 3 / 20; ++dx) {  // the pair offset, not the 0.23 w between groups
        double sum = 0.0;
        std::size_t count = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = dx; x < image.width; ++x) {
                std::size_t a = image.index(x, y), b = image.index(x - dx, y);
                if (image.rgba[a].a < 0.5f || image.rgba[b].a < 0.5f) continue;
                sum += double(n[3 * a] * n[3 * b] + n[3 * a + 1] * n[3 * b + 1] + n[3 * a + 2] * n[3 * b + 2]);
                ++count;
            }
        if (count > 0 && sum / double(count) > best) best = sum / double(count), best_dx = dx;
    }
    return best;
}

void flip_green(Scene& s) {
    for (const Material& m : s.materials)
        if (m.normal_texture >= 0)
            for (MipLevel& level : s.textures[std::size_t(m.normal_texture)].levels)
                for (glm::vec4& t : level.texels) t.g = 1.0f - t.g;
}

// Renders `file` and its copy with the normal map's green channel flipped; returns their best pair agreements.
std::pair<double, double> right_and_flipped(const std::string& file, int pixels) {
    Scene s = normal_tangent_scene(pixels, file);
    REQUIRE(plan_effects(s).normal_map);
    Scene flipped = s;
    flip_green(flipped);
    int dx = 0, dx_flipped = 0;
    double right = best_pair_agreement(render_raster(s, plan_effects(s)).image, dx);
    double wrong = best_pair_agreement(render_raster(flipped, plan_effects(flipped)).image, dx_flipped);
    WARN(file << " at " << pixels << "x" << pixels << ": normals repeat at a shift of " << dx << " px with mean dot "
              << right << "; with the green channel flipped, best " << wrong << " at " << dx_flipped << " px");
    return {right, wrong};
}

} // namespace

TEST_CASE("NormalTangentTest: normal-mapped cells repeat the real geometry beside them", "[app][normal_map][gltf]") {
    if (!have_shared_data(normal_tangent_test)) return;
    auto [right, wrong] = right_and_flipped(normal_tangent_test, 160);  // generated tangents
    // Measured: 0.948 at 15 px (the pair offset is not a whole number of pixels), flipped 0.887.
    CHECK(right > wrong + 0.03);
    CHECK(right > 0.93);
}

TEST_CASE("NormalTangentMirrorTest: supplied and mirrored tangents repeat the real geometry", "[app][normal_map][gltf]") {
    if (!have_shared_data(normal_tangent_mirror_test)) return;
    auto [right, wrong] = right_and_flipped(normal_tangent_mirror_test, 160);  // TANGENT with w = -1 on mirrored cells
    CHECK(right > wrong + 0.03);
    CHECK(right > 0.93);
}

TEST_CASE("height field keys: bit depth 8 or 16 only and the map's keys do not change the truth", "[app][normal_map]") {
    CHECK_THROWS_AS(fig15_2_scene(8, {{"objects.0.normal_map.bit_depth", "12"}}), InputError);
    CHECK_THROWS_AS(fig15_2_scene(8, {{"objects.0.amplitude", "-1"}}), InputError);
    CHECK_FALSE(affects_truth("objects.0.normal_map.resolution"));
    CHECK_FALSE(affects_truth("objects.0.normal_map.bit_depth"));
    CHECK(affects_truth("objects.0.amplitude"));
}

TEST_CASE("NormalTangentTest: raster and truth agree off silhouettes", "[app][normal_map][gltf]") {
    if (!have_shared_data(normal_tangent_test)) return;
    Scene s = normal_tangent_scene(128);
    Comparison c = run_comparison(s);
    const float* sil = mask(c.truth.image, "silhouette");
    std::vector<float> off(c.truth.image.pixel_count(), 0.0f);
    for (std::size_t i = 0; i < off.size(); ++i) off[i] = sil[i] < 0.5f && c.truth.image.rgba[i].a > 0.5f ? 1.0f : 0.0f;
    Metrics m = compute_metrics(c.truth.image, c.raster.image, 1e-3f, off.data());
    WARN("NormalTangentTest at 128x128 off silhouettes: RMSE " << m.rmse << ", max " << m.max << ", "
         << m.percent_over << "% of pixels over 1e-3");
    // Measured: the two differ only by the mip level of the maps (2x2 quads vs ray differentials).
    CHECK(m.rmse < 0.01);
    CHECK(m.max < 0.1);
}

// 15.2 mixable both ways (app/mixed_render.h): the raster with the exact normal evaluator (the coarse rectangle,
// each fragment's normal from h's gradient) and the truth with the approximate one (the coarse rectangle and its
// baked map traced).
namespace {

EvaluatorChoice raster_exact_normals() {
    EvaluatorChoice c = raster_default_evaluators();
    c[Effect::normal_map] = Evaluator::exact;
    return c;
}

EvaluatorChoice truth_approx_normals() {
    EvaluatorChoice c = truth_default_evaluators();
    c[Effect::normal_map] = Evaluator::approx;
    return c;
}

double image_rmse(const Image& a, const Image& b) { return compute_metrics(a, b, 1e-3f, nullptr).rmse; }

} // namespace

TEST_CASE("the raster with exact normals differs from the baked map only by the bake's resolution and bits",
          "[app][normal_map][attribution]") {
    // From above (little parallax); raster(exact) is the limit the bake tends to as its resolution and bit depth
    // grow.
    auto raster = [](int resolution, int bits, bool exact) {
        std::vector<Override> o = overhead;
        o.push_back({"objects.0.normal_map.resolution", std::to_string(resolution)});
        o.push_back({"objects.0.normal_map.bit_depth", std::to_string(bits)});
        Scene s = fig15_2_scene(96, o);
        return render_raster_with(s, plan_effects(s), exact ? raster_exact_normals() : raster_default_evaluators());
    };
    RenderResult exact = raster(16, 8, true);
    // The exact raster bakes nothing and computes one exact normal per shaded fragment of the rectangle.
    CHECK_FALSE(has_pass(exact, "normal_map_bake"));
    CHECK(exact.counters.at("normal_map.baked_texels") == 0u);
    CHECK(exact.counters.at("normal_map.exact_normals") == exact.counters.at("fragments.shaded"));
    CHECK(exact.counters.at("triangles.submitted") == 2u);
    CHECK(same_bits(exact.image, raster(512, 16, true).image));  // the map's keys do not reach it
    double r16 = image_rmse(raster(16, 8, false).image, exact.image);
    double r64 = image_rmse(raster(64, 8, false).image, exact.image);
    double r256 = image_rmse(raster(256, 8, false).image, exact.image);
    double r256_16 = image_rmse(raster(256, 16, false).image, exact.image);
    WARN("fig15_2 from above at 96x96, RMSE raster(baked) vs raster(exact normals): res 16: " << r16 << ", 64: " << r64
         << ", 256 (8 bit): " << r256 << ", 256 (16 bit): " << r256_16);
    CHECK(r16 > r64);
    CHECK(r64 > r256);
    CHECK(r256_16 < r256);
    CHECK(r256_16 < 2e-3);
}

TEST_CASE("at amplitude 0 every normal-map variant is the flat plane, n = +y", "[app][normal_map][attribution]") {
    Scene s = fig15_2_scene(48, {{"objects.0.amplitude", "0"}, {"objects.0.fine_subdivisions", "16"}});
    EffectPlan plan = plan_effects(s);
    RenderResult raster = render_raster(s, plan), exact = render_raster_with(s, plan, raster_exact_normals());
    RenderResult truth = render_truth(s, plan), approx = render_truth_with(s, plan, truth_approx_normals());
    // The exact evaluators give n = +y. The baked map cannot: 8 bits hold 0.5 only as round(127.5) / 255 =
    // 128 / 255, which decodes to 2 * 128 / 255 - 1 = 1 / 255 along T (+x) and B (-z): n = (e, 1, -e) / |.|.
    double e = 1.0 / 255.0;
    glm::dvec3 baked = glm::normalize(glm::dvec3(e, 1.0, -e));
    auto worst = [](const RenderResult& r, glm::dvec3 want) {
        const std::vector<float>& n = r.image.aovs.at("normal").data;
        std::size_t covered = 0;
        double w = 0.0;
        for (std::size_t i = 0; i < r.image.pixel_count(); ++i) {
            if (r.image.rgba[i].a < 0.5f) continue;
            ++covered;
            w = std::max(w, glm::length(glm::dvec3(n[3 * i], n[3 * i + 1], n[3 * i + 2]) - want));
        }
        CHECK(covered > 1000);
        return w;
    };
    CHECK(worst(exact, {0.0, 1.0, 0.0}) < 1e-6);
    CHECK(worst(truth, {0.0, 1.0, 0.0}) < 1e-6);
    CHECK(worst(raster, baked) < 1e-5);
    CHECK(worst(approx, baked) < 1e-5);
    // Same normals, same geometry: the frames differ only by the renderers' sampling of the same flat plane.
    double exact_vs_truth = image_rmse(exact.image, truth.image), raster_vs_approx = image_rmse(raster.image, approx.image);
    WARN("fig15_2 at amplitude 0, 48x48: RMSE raster(exact normals) vs truth " << exact_vs_truth
         << ", raster vs truth(approx normals) " << raster_vs_approx << ", raster vs raster(exact) "
         << image_rmse(raster.image, exact.image));
    CHECK(exact_vs_truth < 1e-4);
    CHECK(raster_vs_approx < 1e-4);
}

TEST_CASE("the raster's exact normal at a fragment is height_normal at its uv, in world space",
          "[app][normal_map][attribution]") {
    // The scene's rectangle is not moved: its normal matrix is the identity; a rotated and scaled copy checks the
    // normal matrix too.
    Scene s = fig15_2_scene(64, {{"objects.0.amplitude", "0.15"}});
    REQUIRE(s.height_fields.size() == 1);
    glm::mat4 m = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(1.0f, 0.0f, 0.0f));
    m = glm::scale(m, glm::vec3(1.0f, 1.0f, 2.0f));
    for (glm::mat4 placement : {glm::mat4(1.0f), m}) {
        Scene placed = s;
        placed.height_fields[0].object_to_world = placement;
        RenderResult r = render_raster_with(placed, plan_effects(placed), raster_exact_normals());
        const std::vector<float>& n = r.image.aovs.at("normal").data;
        const std::vector<float>& uv = r.image.aovs.at("uv").data;
        glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(glm::dmat4(placement))));
        int checked = 0;
        for (int y = 8; y < 64; y += 12)
            for (int x = 8; x < 64; x += 12) {
                std::size_t i = r.image.index(x, y);
                if (r.image.rgba[i].a < 0.5f) continue;
                glm::dvec3 want = glm::normalize(
                    normal_matrix * height_normal(s.height_fields[0].params, {uv[2 * i], uv[2 * i + 1]}));
                glm::dvec3 got(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
                CHECK(glm::length(got - want) < 1e-5);
                ++checked;
            }
        CHECK(checked >= 15);
    }
}

TEST_CASE("the truth with approximate normals traces the coarse rectangle and its baked map",
          "[app][normal_map][attribution]") {
    Scene s = fig15_2_scene(96, {{"objects.0.fine_subdivisions", "128"}});
    EffectPlan plan = plan_effects(s);
    RenderResult truth = render_truth(s, plan), approx = render_truth_with(s, plan, truth_approx_normals());
    RenderResult raster = render_raster(s, plan);
    CHECK(has_pass(approx, "normal_map_bake"));
    CHECK_FALSE(has_pass(approx, "fine_mesh"));
    CHECK(approx.counters.count("triangles.fine_mesh") == 0);
    CHECK(approx.counters.at("normal_map.baked_texels") == 256u * 256u);
    // The mask is the coarse surface's: where the raster draws the rectangle.
    const float* nm = mask(approx.image, "normal_mapped");
    REQUIRE(nm != nullptr);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < approx.image.pixel_count(); ++i)
        differ += (nm[i] > 0.5f) != (raster.image.rgba[i].a > 0.5f) ? 1u : 0u;
    CHECK(differ == 0);
    // What normal mapping stands for, traced: the raster's own frame up to the raster's sampling.
    std::vector<float> interior = interior_mask(truth.image);
    double approx_vs_raster = compute_metrics(approx.image, raster.image, 1e-3f, interior.data()).rmse;
    double truth_vs_raster = compute_metrics(truth.image, raster.image, 1e-3f, interior.data()).rmse;
    WARN("fig15_2 at 96x96 on normal_mapped minus silhouette: RMSE truth(approx normals) vs raster " << approx_vs_raster
         << ", truth vs raster " << truth_vs_raster);
    CHECK(approx_vs_raster < 1e-5);  // measured 2.5e-7
    CHECK(approx_vs_raster < 0.5 * truth_vs_raster);
}

TEST_CASE("the normal-map variants render the same bits with 1 and 2 threads, and without a height field do none of their work",
          "[app][normal_map][attribution]") {
    Scene s = fig15_2_scene(48, {{"objects.0.fine_subdivisions", "64"}});
    EffectPlan plan = plan_effects(s);
    auto render = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        return std::make_pair(render_raster_with(s, plan, raster_exact_normals()),
                              render_truth_with(s, plan, truth_approx_normals()));
    };
    auto one = render(1), two = render(2);
    CHECK(same_bits(one.first.image, two.first.image));
    CHECK(same_bits(one.second.image, two.second.image));
    CHECK(one.first.counters.at("normal_map.exact_normals") == two.first.counters.at("normal_map.exact_normals"));

    Scene plain = load_scene(source_dir("scenes/fig15_1_basic_texturing.json"), {{"camera.width", "32"}, {"camera.height", "32"}});
    EffectPlan p = plan_effects(plain);
    EvaluatorChoice exact = raster_default_evaluators();
    exact[Effect::normal_map] = Evaluator::exact;  // not in the plan: ignored
    RenderResult raster = render_raster_with(plain, p, exact);
    RenderResult truth = render_truth_with(plain, p, truth_approx_normals());
    CHECK(raster.counters.count("normal_map.exact_normals") == 0);
    CHECK(raster.counters.count("normal_map.baked_texels") == 0);
    CHECK(truth.counters.count("normal_map.baked_texels") == 0);
    CHECK_FALSE(has_pass(truth, "normal_map_bake"));
    CHECK(same_bits(raster.image, render_raster(plain, p).image));
    CHECK(same_bits(truth.image, render_truth(plain, p).image));
}
