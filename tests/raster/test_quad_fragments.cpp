// A quad's four fragments computed four lanes at once (raster/quad_fragments.h) are make_fragment's, bit for bit,
// over random triangles, both interpolation modes and both sides of a double-sided material; a rendered sphere, its
// partly covered quads shaded with helper lanes, has make_fragment and shade()'s colours, and its whole quads shaded
// without the batch (an evaluator's form over whole quads) the batch's bits.
#include "raster/fragment.h"
#include "raster/pipeline.h"
#include "raster/quad_fragments.h"
#include "core/shapes.h"
#include "core/texture.h"

#include <glm/geometric.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>

using namespace rt;
using namespace rt::raster;

namespace {

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

// A triangle with random clip positions (w in [0.5, 5]) and varyings, facing either way.
TriangleRef random_triangle(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), w(0.5f, 5.0f);
    TriangleRef t;
    for (ClipVertex& c : t.corner) {
        float cw = w(rng);
        c.clip = {u(rng) * cw, u(rng) * cw, u(rng) * cw, cw};
        c.world = {u(rng), u(rng), u(rng)};
        c.normal = {u(rng), u(rng), 0.5f + u(rng)};
        c.uv = {u(rng) * 4.0f, u(rng) * 4.0f};
    }
    t.tri.front_facing = u(rng) > 0.0f;
    return t;
}

struct Counts {
    int lanes = 0;     // quads computed by quad_lanes
    int mismatches = 0;
};

// Every quad of the 64x64 image for triangle t: quad_lanes against make_fragment, lane by lane.
void compare_quads(const Scene& scene, const TriangleRef& t, Interpolation mode, Counts& n) {
    Geometry geometry;
    View view{glm::mat4(1.0f), 64, 64, {0.2f, -0.1f, 3.0f}, -1};
    EffectEvaluators evaluators;
    ShadeContext ctx{scene, geometry, view, mode, evaluators};
    TriangleSetup s = triangle_setup(t);
    bool double_sided = scene.materials[0].double_sided;
    for (int qy = 0; qy < 64; qy += 2)
        for (int qx = 0; qx < 64; qx += 2) {
            QuadLanes q;
            if (!quad_lanes(s, t, quad_centres(qx, qy, {64, 64}), mode, view.eye, double_sided, q)) continue;
            ++n.lanes;
            UvDerivatives duv = quad_uv_derivatives(s, t, qx, qy, {64, 64}, mode);
            n.mismatches += same_bits(&duv, &q.duv, sizeof duv) ? 0 : 1;
            for (int k = 0; k < 4; ++k) {
                Fragment f = make_fragment(ctx, t, s, qx + (k & 1), qy + (k >> 1), UvDerivatives{});
                bool same = same_bits(&f.weights, &q.w[k], sizeof f.weights) &&
                            same_bits(&f.eye_depth, &q.eye_depth[k], sizeof f.eye_depth) &&
                            same_bits(&f.point.position, &q.world[k], sizeof f.point.position) &&
                            same_bits(&f.point.normal, &q.normal[k], sizeof f.point.normal) &&
                            same_bits(&f.point.uv, &q.uv[k], sizeof f.point.uv);
                n.mismatches += same ? 0 : 1;
            }
        }
}

} // namespace

TEST_CASE("a quad's fragments four lanes at once are make_fragment's bits", "[raster][quad]") {
    Interpolation mode = GENERATE(Interpolation::perspective, Interpolation::affine);
    bool double_sided = GENERATE(false, true);
    Scene scene;
    scene.materials.push_back(Material{});
    scene.materials[0].double_sided = double_sided;
    scene.meshes.push_back(Mesh{});
    std::mt19937 rng(7);
    Counts n;
    for (int i = 0; i < 40; ++i) compare_quads(scene, random_triangle(rng), mode, n);
    CHECK(n.lanes == 40 * 32 * 32);  // no random triangle is degenerate or has a zero normal
    CHECK(n.mismatches == 0);
}

TEST_CASE("quad_lanes_many gives each quad quad_lanes' bits and result, in 4 lanes and in pairs of 8", "[raster][quad]") {
    Interpolation mode = GENERATE(Interpolation::perspective, Interpolation::affine);
    bool double_sided = GENERATE(false, true);
    int max_lanes = GENERATE(4, 8);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> corner(0, 31);
    // 32 quads of 8 random triangles, a degenerate one and one with zero normals among them, so that some fail; in
    // runs of three quads of one triangle, so that the 8-lane road takes both a pair and a quad alone.
    TriangleRef triangles[10];
    for (int i = 0; i < 8; ++i) triangles[i] = random_triangle(rng);
    triangles[8] = triangles[0];
    triangles[8].corner[2].clip = triangles[8].corner[1].clip = triangles[8].corner[0].clip;
    triangles[9] = triangles[1];
    for (ClipVertex& c : triangles[9].corner) c.normal = glm::vec3(0.0f);
    TriangleSetup setups[10];
    for (int i = 0; i < 10; ++i) setups[i] = triangle_setup(triangles[i]);
    const glm::vec3 eye{0.2f, -0.1f, 3.0f};
    QuadCentres centres[32];
    QuadLanes many[32], alone[32];
    QuadInput in[32];
    std::uint32_t expected = 0;
    for (int j = 0; j < 32; ++j) {
        int i = (j / 3) % 10;
        centres[j] = quad_centres(2 * corner(rng), 2 * corner(rng), {64, 64});
        in[j] = {&setups[i], &triangles[i], &centres[j], double_sided, &many[j]};
        if (quad_lanes(setups[i], triangles[i], centres[j], mode, eye, double_sided, alone[j], false))
            expected |= 1u << j;
    }
    const std::uint32_t done = quad_lanes_many(in, 32, mode, eye, max_lanes);
    CHECK(done == expected);
    CHECK(std::popcount(expected) == 32 - 6);  // the degenerate triangle's run of three quads and the zero normals'
    int compared = 0;
    for (int j = 0; j < 32; ++j) {
        if (!(done & (1u << j))) continue;
        ++compared;
        CHECK(same_bits(&many[j].duv, &alone[j].duv, sizeof alone[j].duv));
        CHECK(same_bits(many[j].eye_depth, alone[j].eye_depth, sizeof alone[j].eye_depth));
        CHECK(same_bits(many[j].world, alone[j].world, sizeof alone[j].world));
        CHECK(same_bits(many[j].normal, alone[j].normal, sizeof alone[j].normal));
        CHECK(same_bits(many[j].uv, alone[j].uv, sizeof alone[j].uv));
    }
    CHECK(compared == 26);
}

TEST_CASE("a tile's pixel centres are pixel_to_ndc's at every quad, odd edges and odd image sizes included", "[raster][quad]") {
    PixelGrid grid{37, 23};  // odd: 2 (x + 0.5) / width is not exact in binary
    for (PixelRect rect : {PixelRect{0, 0, 36, 22}, PixelRect{5, 3, 17, 11}, PixelRect{32, 16, 36, 22}}) {
        PixelCentres centres;
        centres.set(rect, grid);
        for (int qy = rect.y0 & ~1; qy <= rect.y1; qy += 2)
            for (int qx = rect.x0 & ~1; qx <= rect.x1; qx += 2) {
                QuadCentres c = centres.quad(qx, qy);
                for (int k = 0; k < 4; ++k) {
                    int x = qx + (k & 1), y = qy + (k >> 1);
                    glm::dvec2 expected = pixel_to_ndc(double(x) + 0.5, double(y) + 0.5, grid.width, grid.height);
                    CHECK(same_bits(&c.x[k & 1], &expected.x, sizeof(double)));
                    CHECK(same_bits(&c.y[k >> 1], &expected.y, sizeof(double)));
                }
                QuadCentres alone = quad_centres(qx, qy, grid);
                CHECK(same_bits(&c, &alone, sizeof c));
            }
    }
}

TEST_CASE("quad_lanes leaves a degenerate triangle and a zero normal to make_fragment", "[raster][quad]") {
    TriangleRef t;
    for (ClipVertex& c : t.corner) c.clip = {0.5f, 0.5f, 0.0f, 1.0f}, c.normal = {0.0f, 0.0f, 1.0f};
    QuadLanes q;
    CHECK_FALSE(quad_lanes(triangle_setup(t), t, quad_centres(0, 0, {8, 8}), Interpolation::perspective, {}, false, q));
    t.corner[1].clip = {-0.5f, 0.5f, 0.0f, 1.0f};
    t.corner[2].clip = {0.5f, -0.5f, 0.0f, 1.0f};
    CHECK(quad_lanes(triangle_setup(t), t, quad_centres(0, 0, {8, 8}), Interpolation::perspective, {}, false, q));
    for (ClipVertex& c : t.corner) c.normal = glm::vec3(0.0f);
    CHECK_FALSE(quad_lanes(triangle_setup(t), t, quad_centres(0, 0, {8, 8}), Interpolation::perspective, {}, false, q));
}

TEST_CASE("quad_lanes' uv derivatives are quad_uv_derivatives', zero where a component does not fit a float", "[raster][quad]") {
    Interpolation mode = GENERATE(Interpolation::perspective, Interpolation::affine);
    // A triangle 0.02 wide in NDC on an 8x8 grid (a pixel is 0.25): a pixel step spans 12.5 triangle widths.
    TriangleRef t;
    t.corner[0].clip = {-0.01f, -0.01f, 0.0f, 1.0f};
    t.corner[1].clip = {0.01f, -0.01f, 0.0f, 1.0f};  // one w: corner 1's weight varies along x alone
    t.corner[2].clip = {-0.01f, 0.01f, 0.0f, 1.0f};
    for (ClipVertex& c : t.corner) c.normal = {0.0f, 0.0f, 1.0f};
    const float big = 3e38f, nan = std::numeric_limits<float>::quiet_NaN();
    struct Case {
        glm::vec2 uv[3];
        bool dx_zero, dy_zero;  // expected: the derivative zeroed (a component not finite in float)
    };
    const Case cases[] = {
        // u = -big + 2 big w1 across a pixel (w1 changes by about 12 along x, not along y) overflows a float
        // along x, not along y; v fits
        {{{-big, 0.0f}, {big, 0.0f}, {-big, 1.0f}}, true, false},
        {{{0.0f, 0.0f}, {1.0f, nan}, {0.0f, 1.0f}}, true, true},   // v NaN: both derivatives have a NaN component
        {{{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}}, false, false},
    };
    TriangleSetup s = triangle_setup(t);
    for (const Case& c : cases) {
        for (int i = 0; i < 3; ++i) t.corner[i].uv = c.uv[i];
        QuadLanes q;
        REQUIRE(quad_lanes(s, t, quad_centres(2, 2, {8, 8}), mode, {0.0f, 0.0f, 5.0f}, false, q));
        UvDerivatives expected = quad_uv_derivatives(s, t, 2, 2, {8, 8}, mode);
        CHECK(same_bits(&q.duv, &expected, sizeof expected));
        CHECK((q.duv.dx == glm::vec2(0.0f)) == c.dx_zero);
        CHECK((q.duv.dy == glm::vec2(0.0f)) == c.dy_zero);
        CHECK(std::isfinite(q.duv.dx.x + q.duv.dx.y + q.duv.dy.x + q.duv.dy.y));
    }
}

namespace {

// Light visibility 0.25 where a fragment's world x is negative, else 1: a shadow that differs between the pixels of
// a quad, so that a lane given another lane's factor shows.
void half_shadowed(const int&, const FragmentBatch& batch, std::span<float> out) {
    for (std::size_t k = 0; k < batch.size(); ++k) out[k] = batch.position[k].x < 0.0f ? 0.25f : 1.0f;
}

// A lit, textured (trilinear) and specular sphere of `segments` x `rings` seen from the side in perspective: most
// of its quads are covered partly by one triangle or shared by two.
Scene sphere_scene(int segments, int rings) {
    Scene s;
    s.camera.eye = {0.3f, 0.4f, 3.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.width = s.camera.height = 96;
    s.textures.push_back(make_checkerboard("checks", 64, 8, glm::vec4(0.9f), glm::vec4(0.1f, 0.2f, 0.3f, 1.0f)));
    Material m;
    m.diffuse_texture = 0;
    m.specular = glm::vec3(0.4f);
    m.shininess = 20.0f;
    s.materials.push_back(m);
    s.meshes.push_back(make_sphere(1.0f, segments, rings, {2.0f, 1.0f}));
    Light light;
    light.type = LightType::directional;
    light.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.5f));
    light.intensity = 2.0f;
    s.lights.push_back(light);
    s.ambient = glm::vec3(0.05f);
    return s;
}

// Whether triangle `id` is seen at all four pixels of the quad at (qx, qy).
bool whole_quad(const VisibilityBuffer& vis, int qx, int qy, TriangleId id) {
    bool whole = true;
    for (int k = 0; k < 4; ++k) whole = whole && vis.triangle[vis.index(qx + (k & 1), qy + (k >> 1))] == id;
    return whole;
}

// make_fragment's fragment of pixel (x, y) of triangle `id`, with its quad's uv derivatives (the quad path's).
Fragment reference_fragment(const ShadeContext& ctx, const Geometry& geometry, TriangleId id, int x, int y,
                            TriangleRef& t) {
    t = geometry.ref(id);
    TriangleSetup setup = triangle_setup(t);
    UvDerivatives duv = quad_uv_derivatives(setup, t, x & ~1, y & ~1, {ctx.view.width, ctx.view.height},
                                            ctx.interpolation);
    return make_fragment(ctx, t, setup, x, y, duv);
}

} // namespace

TEST_CASE("partly covered quads shaded four lanes at once give make_fragment and shade()'s bits", "[raster][quad]") {
    Scene s = sphere_scene(GENERATE(12, 40), 20);
    View view = camera_view(s.camera);
    EffectEvaluators evaluators;
    evaluators.light_visibility = make_evaluator<std::span<float>>(0, &half_shadowed);
    PassCounts counts;
    Image image = render_view(s, view, s.raster, evaluators, counts);
    // The reference: each covered pixel's fragment by make_fragment with its quad's uv derivatives, shaded by shade().
    VisibilityPass pass = render_visibility(s, view, s.raster.tile_size);
    EffectEvaluators none;
    ShadeContext ctx{s, pass.geometry, view, s.raster.interpolation, none};
    int covered = 0, mismatches = 0, partly = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            TriangleId id = pass.visibility.triangle[pass.visibility.index(x, y)];
            if (id == VisibilityBuffer::none) continue;
            ++covered;
            partly += whole_quad(pass.visibility, x & ~1, y & ~1, id) ? 0 : 1;
            TriangleRef t;
            Fragment f = reference_fragment(ctx, pass.geometry, id, x, y, t);
            float visibility = f.point.position.x < 0.0f ? 0.25f : 1.0f;
            glm::vec4 expected(shade(s, f.point, view.eye, std::span<const float>(&visibility, 1)), 1.0f);
            mismatches += same_bits(&expected, &image.at(x, y), sizeof expected) ? 0 : 1;
        }
    CHECK(counts.fragments_shaded == std::uint64_t(covered));
    CHECK(partly > covered / 4);  // the case at hand: many fragments of partly covered quads
    CHECK(mismatches == 0);
}

TEST_CASE("a gathered tile's batch holds make_fragment's fragments, whole quads stored lane by lane", "[raster][quad]") {
    Scene s = sphere_scene(GENERATE(12, 40), 20);
    s.meshes[0].object_id = 3;
    View view = camera_view(s.camera);
    VisibilityPass pass = render_visibility(s, view, s.raster.tile_size);
    EffectEvaluators none;
    ShadeContext ctx{s, pass.geometry, view, s.raster.interpolation, none};
    PixelRect rect{0, 0, view.width - 1, view.height - 1};
    FragmentBatch batch;
    gather_tile(ctx, rect, pass.visibility, batch);
    int covered = 0, mismatches = 0, whole_quads = 0;
    for (std::size_t k = 0; k < batch.size(); ++k) {
        int x = batch.x[k], y = batch.y[k];
        TriangleId id = pass.visibility.triangle[pass.visibility.index(x, y)];
        REQUIRE(id != VisibilityBuffer::none);
        ++covered;
        whole_quads += (x & 1) == 0 && (y & 1) == 0 && whole_quad(pass.visibility, x, y, id) ? 1 : 0;
        TriangleRef t;
        Fragment f = reference_fragment(ctx, pass.geometry, id, x, y, t);
        const TriangleRef& corners = batch.triangles[batch.corners[k]];
        bool same = same_bits(&f.point.position, &batch.position[k], sizeof f.point.position) &&
                    same_bits(&f.point.normal, &batch.normal[k], sizeof f.point.normal) &&
                    same_bits(&f.point.uv, &batch.uv[k], sizeof f.point.uv) &&
                    same_bits(&f.point.duv_dx, &batch.duv_dx[k], sizeof f.point.duv_dx) &&
                    same_bits(&f.point.duv_dy, &batch.duv_dy[k], sizeof f.point.duv_dy) &&
                    same_bits(&f.eye_depth, &batch.eye_depth[k], sizeof f.eye_depth) &&
                    same_bits(&f.weights, &batch.weights[k], sizeof f.weights) &&
                    same_bits(&t.corner, &corners.corner, sizeof t.corner) && batch.material[k] == 0 &&
                    batch.object_id[k] == 3;
        mismatches += same ? 0 : 1;
    }
    int visible = 0;
    for (TriangleId id : pass.visibility.triangle) visible += id != VisibilityBuffer::none ? 1 : 0;
    CHECK(covered == visible);  // every covered pixel once
    CHECK(whole_quads > covered / 16);
    CHECK(mismatches == 0);
}

namespace {

// half_shadowed with its form over whole quads (BatchEvaluator::evaluate_quads), which counts the quads it is
// given, the factors it is given room for, and the calls.
struct CountedQuads {
    std::shared_ptr<std::atomic<int>> quads = std::make_shared<std::atomic<int>>(0);
    std::shared_ptr<std::atomic<int>> factors = std::make_shared<std::atomic<int>>(0);
    std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
};

void half_shadowed_batch(const CountedQuads&, const FragmentBatch& batch, std::span<float> out) {
    half_shadowed(0, batch, out);
}

void half_shadowed_quads(const CountedQuads& c, std::span<const QuadPoints> quads, std::span<float> out) {
    for (std::size_t j = 0; j < quads.size(); ++j)
        for (std::size_t k = 0; k < 4; ++k) out[4 * j + k] = quads[j].position[k].x < 0.0f ? 0.25f : 1.0f;
    *c.quads += int(quads.size());
    *c.factors += int(out.size());
    ++*c.calls;
}

// Whether two output images hold the same bits, colour and every AOV.
bool same_image(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.aovs.size() != b.aovs.size()) return false;
    if (!same_bits(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4))) return false;
    for (const auto& [name, aov] : a.aovs) {
        auto other = b.aovs.find(name);
        if (other == b.aovs.end() || aov.data.size() != other->second.data.size() ||
            !same_bits(aov.data.data(), other->second.data.data(), aov.data.size() * sizeof(float)))
            return false;
    }
    return true;
}

// A scene's view rendered twice: with the batch alone (the reference: the evaluator without a form over whole
// quads), and with the counting evaluator's form over whole quads (whole quads shaded without the batch).
struct BatchedAndDirect {
    Image expected, image;
    PassCounts batch_counts, counts;
    CountedQuads counter;
};

BatchedAndDirect render_both(const Scene& s, const View& view) {
    BatchedAndDirect r;
    EffectEvaluators batched;
    batched.light_visibility = make_evaluator<std::span<float>>(0, &half_shadowed);
    r.expected = render_view(s, view, s.raster, batched, r.batch_counts);
    EffectEvaluators direct;
    direct.light_visibility = make_evaluator<std::span<float>, CountedQuads>(r.counter, &half_shadowed_batch,
                                                                             &half_shadowed_quads);
    r.image = render_view(s, view, s.raster, direct, r.counts);
    return r;
}

} // namespace

TEST_CASE("whole quads shaded without the batch give the batch's bits, shadow evaluator's form over quads included", "[raster][quad]") {
    Scene s = sphere_scene(GENERATE(12, 40), 20);
    s.meshes[0].object_id = 5;
    View view = camera_view(s.camera);
    BatchedAndDirect both = render_both(s, view);
    const Image& expected = both.expected;
    PassCounts& counts = both.counts;
    PassCounts& batch_counts = both.batch_counts;
    const CountedQuads& counter = both.counter;
    EffectEvaluators direct;
    direct.light_visibility = make_evaluator<std::span<float>, CountedQuads>(counter, &half_shadowed_batch,
                                                                             &half_shadowed_quads);
    CHECK(same_image(both.image, expected));
    CHECK(counts.fragments_shaded == batch_counts.fragments_shaded);
    // Every quad that one triangle covers whole was shaded on its own, and only those.
    VisibilityPass pass = render_visibility(s, view, s.raster.tile_size);
    int whole = 0;
    for (int qy = 0; qy < view.height; qy += 2)
        for (int qx = 0; qx < view.width; qx += 2) {
            TriangleId id = pass.visibility.triangle[pass.visibility.index(qx, qy)];
            whole += id != VisibilityBuffer::none && whole_quad(pass.visibility, qx, qy, id) ? 1 : 0;
        }
    CHECK(whole > 100);
    CHECK(counter.quads->load() == whole);
    CHECK(counter.factors->load() == 4 * whole);  // one light: four factors a quad
    // Handed over sixteen at a time (DirectQuads::capacity), the rest of a tile at its end: at most one call a
    // tile beyond whole / 16.
    int tiles = ((view.width + s.raster.tile_size - 1) / s.raster.tile_size) *
                ((view.height + s.raster.tile_size - 1) / s.raster.tile_size);
    CHECK(counter.calls->load() >= whole / 16);
    CHECK(counter.calls->load() <= whole / 16 + tiles);
    // Colour alone (a quad's RGBA written two pixels per row at once, no AOV): the batch's colour bits.
    Image colour = render_view(s, view, s.raster, direct, counts, Image{}, false);
    CHECK(colour.aovs.empty());
    CHECK(same_bits(colour.rgba.data(), expected.rgba.data(), expected.rgba.size() * sizeof(glm::vec4)));

    // No evaluator at all: whole quads shaded without the batch too, the same bits as with a visibility of 1.
    EffectEvaluators none, lit;
    lit.light_visibility = make_evaluator<std::span<float>>(0, +[](const int&, const FragmentBatch&, std::span<float>) {});
    Image unshadowed = render_view(s, view, s.raster, none, counts);
    CHECK(same_image(unshadowed, render_view(s, view, s.raster, lit, batch_counts)));
}

TEST_CASE("whole quads that quad_lanes leaves to make_fragment go through the batch, with the batch's bits", "[raster][quad]") {
    // Zero normals on the upper cap: its triangles' interpolated normals have no length (quad_lanes fails there,
    // make_fragment takes the face normal), among quads that do not fail in the same sixteen pending ones.
    Scene s = sphere_scene(40, 20);
    Mesh& sphere = s.meshes[0];
    for (std::size_t i = 0; i < sphere.positions.size(); ++i)
        if (sphere.positions[i].y > 0.4f) sphere.normals[i] = glm::vec3(0.0f);
    View view = camera_view(s.camera);
    BatchedAndDirect both = render_both(s, view);
    const CountedQuads& counter = both.counter;
    CHECK(same_image(both.image, both.expected));
    CHECK(both.counts.fragments_shaded == both.batch_counts.fragments_shaded);
    // Whole quads of the cap (all three corners' normals zero) failed; the others were shaded on their own.
    VisibilityPass pass = render_visibility(s, view, s.raster.tile_size);
    Geometry geometry = assemble(s, view);
    int whole = 0, failing = 0;
    for (int qy = 0; qy < view.height; qy += 2)
        for (int qx = 0; qx < view.width; qx += 2) {
            TriangleId id = pass.visibility.triangle[pass.visibility.index(qx, qy)];
            if (id == VisibilityBuffer::none || !whole_quad(pass.visibility, qx, qy, id)) continue;
            ++whole;
            const TriangleRef t = geometry.ref(id);
            bool zero = true;
            for (const ClipVertex& c : t.corner) zero = zero && c.normal == glm::vec3(0.0f);
            failing += zero ? 1 : 0;
        }
    CHECK(failing > 20);
    CHECK(whole - failing > 100);
    CHECK(counter.quads->load() == whole - failing);
    CHECK(counter.factors->load() == 4 * (whole - failing));  // one light: four factors a quad
}
