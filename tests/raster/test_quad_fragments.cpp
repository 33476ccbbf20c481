// A quad's four fragments computed four lanes at once (raster/quad_fragments.h) are make_fragment's, bit for bit,
// over random triangles, both interpolation modes and both sides of a double-sided material.
#include "raster/fragment.h"
#include "raster/quad_fragments.h"

#include <catch2/catch.hpp>

#include <cstring>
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
            if (!quad_lanes(s, t, qx, qy, {64, 64}, mode, view.eye, double_sided, q)) continue;
            ++n.lanes;
            UvDerivatives duv = quad_uv_derivatives(s, t, qx, qy, {64, 64}, mode);
            n.mismatches += same_bits(&duv, &q.duv, sizeof duv) ? 0 : 1;
            for (int k = 0; k < 4; ++k) {
                Fragment f = make_fragment(ctx, 0, t, s, qx + (k & 1), qy + (k >> 1), UvDerivatives{});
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

TEST_CASE("quad_lanes leaves a degenerate triangle and a zero normal to make_fragment", "[raster][quad]") {
    TriangleRef t;
    for (ClipVertex& c : t.corner) c.clip = {0.5f, 0.5f, 0.0f, 1.0f}, c.normal = {0.0f, 0.0f, 1.0f};
    QuadLanes q;
    CHECK_FALSE(quad_lanes(triangle_setup(t), t, 0, 0, {8, 8}, Interpolation::perspective, {}, false, q));
    t.corner[1].clip = {-0.5f, 0.5f, 0.0f, 1.0f};
    t.corner[2].clip = {0.5f, -0.5f, 0.0f, 1.0f};
    CHECK(quad_lanes(triangle_setup(t), t, 0, 0, {8, 8}, Interpolation::perspective, {}, false, q));
    for (ClipVertex& c : t.corner) c.normal = glm::vec3(0.0f);
    CHECK_FALSE(quad_lanes(triangle_setup(t), t, 0, 0, {8, 8}, Interpolation::perspective, {}, false, q));
}
