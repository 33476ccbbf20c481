// The truth's ideal texture filter (core/texture_reference.h, section 15.1): the mean of the texture over the
// pixel's footprint, checked where it is known in closed form (footprints whose edges lie on texel boundaries,
// edges through a footprint at known fractions, the texture's own mean).
#include "core/texture_reference.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace rt;

namespace {

const glm::vec4 black{0.0f, 0.0f, 0.0f, 1.0f};
const glm::vec4 white{1.0f, 1.0f, 1.0f, 1.0f};

// 8x8 texels in 2x2 checks of 4x4 texels, black at the top left: u < 0.5 and v < 0.5 is black.
Texture two_checks() { return make_checkerboard("checks", 8, 2, black, white); }

// 8x1 texels: texel i has red i, so a footprint's mean red is the mean texel index it covers.
Texture ramp8() {
    Image img(8, 1);
    for (int x = 0; x < 8; ++x) img.at(x, 0) = glm::vec4(float(x), 0.0f, 0.0f, 1.0f);
    return make_texture("ramp", img);
}

Sampler wrap(Wrap w) { return Sampler{Filter::nearest, w, w}; }

} // namespace

TEST_CASE("a footprint on texel boundaries over four checks is their mean, exactly", "[core][texture][reference]") {
    Texture t = two_checks();
    // [0.25, 0.75]^2: 2x2 texels of each of the four checks.
    glm::vec4 v = sample_footprint(t, wrap(Wrap::repeat), {0.5f, 0.5f}, {0.5f, 0.0f}, {0.0f, 0.5f});
    CHECK(v.r == 0.5f);
    CHECK(v.g == 0.5f);
    CHECK(v.a == 1.0f);
    // The same footprint at one check: all black, whatever the filter the material names.
    Sampler trilinear{Filter::trilinear, Wrap::repeat, Wrap::repeat};
    CHECK(sample_footprint(t, trilinear, {0.25f, 0.25f}, {0.5f, 0.0f}, {0.0f, 0.5f}).r == 0.0f);
}

TEST_CASE("a footprint smaller than a texel is split at the texel edge by its area", "[core][texture][reference]") {
    Texture t = ramp8();
    Sampler s = wrap(Wrap::clamp);
    // Half a texel wide, centred on the edge between texels 3 and 4 (u = 0.5): half of each, mean red 3.5.
    CHECK(sample_footprint(t, s, {0.5f, 0.5f}, {1.0f / 16, 0.0f}, {0.0f, 1.0f / 16}).r == Approx(3.5f).margin(1e-6));
    // The same footprint moved right by a quarter of its width: three quarters on texel 4, mean red 3.75.
    CHECK(sample_footprint(t, s, {0.5f + 1.0f / 64, 0.5f}, {1.0f / 16, 0.0f}, {0.0f, 1.0f / 16}).r ==
          Approx(3.75f).margin(1e-6));
    // Inside texel 5 entirely: its value, as a point lookup would give.
    CHECK(sample_footprint(t, s, {5.5f / 8, 0.5f}, {1.0f / 32, 0.0f}, {0.0f, 1.0f / 32}).r == 5.0f);
}

TEST_CASE("a footprint over whole texels of a ramp is the mean of their indices", "[core][texture][reference]") {
    Texture t = ramp8();
    // Texels 1 to 6 (u from 1/8 to 7/8), any height: (1 + ... + 6) / 6 = 3.5.
    CHECK(sample_footprint(t, wrap(Wrap::clamp), {0.5f, 0.5f}, {0.75f, 0.0f}, {0.0f, 0.3f}).r ==
          Approx(3.5f).margin(1e-6));
    // A sheared footprint, two texels wide, whose rows move right by one texel over its height: the row at
    // height b spans [c - 1, c + 1] with c = 3.5 + b (texels). The mean of floor(x) over such a row is c - 1/2,
    // so over the rows it is 3.5 - 1/2 = 3, exactly.
    CHECK(sample_footprint(t, wrap(Wrap::clamp), {3.5f / 8, 0.5f}, {2.0f / 8, 0.0f}, {1.0f / 8, 0.25f}).r ==
          Approx(3.0f).margin(1e-6));
}

TEST_CASE("repeat wraps a footprint across the texture's edge", "[core][texture][reference]") {
    Texture t = ramp8();
    // Two texels wide over u = 0: half on texel 7 (wrapped), half on texel 0, mean red 3.5; clamp reads texel 0
    // for both halves: 0.
    CHECK(sample_footprint(t, wrap(Wrap::repeat), {0.0f, 0.5f}, {0.25f, 0.0f}, {0.0f, 0.1f}).r ==
          Approx((7.0f + 0.0f) / 2).margin(1e-6));
    CHECK(sample_footprint(t, wrap(Wrap::clamp), {0.0f, 0.5f}, {0.25f, 0.0f}, {0.0f, 0.1f}).r == 0.0f);
    // A period away, repeat gives the same bits.
    CHECK(sample_footprint(t, wrap(Wrap::repeat), {3.0f, 0.5f}, {0.25f, 0.0f}, {0.0f, 0.1f}) ==
          sample_footprint(t, wrap(Wrap::repeat), {0.0f, 0.5f}, {0.25f, 0.0f}, {0.0f, 0.1f}));
}

TEST_CASE("the grid: its level, its points and its degenerate footprints", "[core][texture][reference]") {
    Texture t = make_checkerboard("c", 256, 32, black, white);
    // 64 x 64 level-0 texels would take 256 x 256 points: level 2 takes 16 x 16 texels at 64 x 64 points.
    FootprintGrid g = footprint_grid(t, {0.25f, 0.0f}, {0.0f, 0.25f});
    CHECK(g.level == 2);
    CHECK(g.points_a == 64);
    CHECK(g.points_b == 64);
    // Within one texel: level 0, the minimum of 8 points per edge.
    g = footprint_grid(t, {0.5f / 256, 0.0f}, {0.0f, 0.5f / 256});
    CHECK((g.level == 0 && g.points_a == 8 && g.points_b == 8));
    // Zero and NaN footprints are the point under uv; an unbounded one is the texture's mean.
    float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    g = footprint_grid(t, {0.0f, 0.0f}, {0.0f, 0.0f});
    CHECK((g.level == 0 && g.points_a == 1 && g.points_b == 1));
    g = footprint_grid(t, {nan, 0.0f}, {0.0f, 0.1f});
    CHECK((g.level == 0 && g.points_a == 1 && g.points_b == 1));
    CHECK(sample_footprint(t, wrap(Wrap::repeat), {0.5f / 256, 0.5f / 256}, {nan, 0.0f}, {0.0f, 0.1f}).r == 0.0f);
    CHECK(sample_footprint(t, wrap(Wrap::repeat), {0.3f, 0.7f}, {inf, 0.0f}, {0.0f, 0.1f}).r == 0.5f);
    // uv that is not finite reads uv = 0, the top-left texel (black).
    CHECK(sample_footprint(t, wrap(Wrap::repeat), {nan, inf}, {0.0f, 0.0f}, {0.0f, 0.0f}).r == 0.0f);
}

TEST_CASE("a minified footprint over whole checks is their mean in a coarser level too", "[core][texture][reference]") {
    Texture t = make_checkerboard("c", 256, 32, black, white);  // 8-texel checks
    // 64 x 64 texels (8 x 8 checks), read at level 2: exactly half white.
    CHECK(sample_footprint(t, wrap(Wrap::repeat), {0.5f, 0.5f}, {0.25f, 0.0f}, {0.0f, 0.25f}).r == 0.5f);
    // A footprint of 2 x 1 checks (16 x 8 texels) at level 0: half white.
    CHECK(sample_footprint(t, wrap(Wrap::repeat), {0.5f, 0.5f + 4.0f / 256}, {16.0f / 256, 0.0f},
                           {0.0f, 8.0f / 256}).r == 0.5f);
}
