// heatmap(): fixed scale, OIIO's colour maps, linear output that encodes to the published map colours.
#include "compare/heatmap.h"

#include "core/error.h"

#include <catch2/catch.hpp>
#include <glm/vec3.hpp>

#include <cmath>

namespace {

// The standard sRGB encoding (IEC 61966-2-1), as the PNG writer applies it.
float encode_srgb(float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 encoded(const glm::vec4& linear) {
    return {encode_srgb(linear.r), encode_srgb(linear.g), encode_srgb(linear.b)};
}

void check_colour(const glm::vec3& got, const glm::vec3& want) {
    for (int c = 0; c < 3; ++c) CHECK(got[c] == Approx(want[c]).margin(2e-4));
}

// matplotlib's published inferno table (_cm_listed.py), sRGB: first and last entries.
const glm::vec3 inferno_first(0.001462f, 0.000466f, 0.013866f);
const glm::vec3 inferno_last(0.988362f, 0.998364f, 0.644924f);

} // namespace

TEST_CASE("heat map: 0 is the map's first colour, >= scale_max its last", "[compare][heatmap]") {
    rt::Image error(4, 1, glm::vec4(0, 0, 0, 1));
    error.at(1, 0) = {0.0f, 0.1f, 0.0f, 1};  // exactly scale_max (in G: the max over RGB is used)
    error.at(2, 0) = {0.0f, 0.0f, 0.7f, 1};  // beyond scale_max: clamped
    error.at(3, 0) = {0.05f, 0, 0, 1};       // half-way: neither end
    const rt::Image h = rt::heatmap(error, 0.1f);
    check_colour(encoded(h.at(0, 0)), inferno_first);
    check_colour(encoded(h.at(1, 0)), inferno_last);
    check_colour(encoded(h.at(2, 0)), inferno_last);
    CHECK(encoded(h.at(3, 0)).r > inferno_first.r + 0.1f);
    CHECK(encoded(h.at(3, 0)).r < inferno_last.r - 0.1f);
    CHECK(h.at(0, 0).a == 1.0f);
}

TEST_CASE("heat map scale is fixed, not the image's own range", "[compare][heatmap]") {
    // Two images whose own maxima differ; the same error value gets the same colour in both.
    rt::Image small(2, 1, glm::vec4(0, 0, 0, 1)), large(2, 1, glm::vec4(0, 0, 0, 1));
    small.at(1, 0) = {0.02f, 0.02f, 0.02f, 1};
    large.at(0, 0) = {0.02f, 0.02f, 0.02f, 1};
    large.at(1, 0) = {0.09f, 0.09f, 0.09f, 1};
    const rt::Image hs = rt::heatmap(small, 0.1f), hl = rt::heatmap(large, 0.1f);
    CHECK(hs.at(1, 0) == hl.at(0, 0));
    check_colour(encoded(hs.at(0, 0)), inferno_first);
    CHECK(encoded(hs.at(1, 0)).r < 0.5f);  // 0.02 of 0.1 stays dark, though it is this image's maximum
}

TEST_CASE("heat map accepts the documented maps and rejects others", "[compare][heatmap]") {
    const rt::Image error(2, 2, glm::vec4(0.5f));
    for (const std::string& map : rt::heatmap_maps()) CHECK_NOTHROW(rt::heatmap(error, 1.0f, map));
    CHECK_THROWS_AS(rt::heatmap(error, 1.0f, "jet"), rt::InputError);
    CHECK_THROWS_AS(rt::heatmap(error, 0.0f), rt::InputError);
    CHECK_THROWS_AS(rt::heatmap(error, std::nanf("")), rt::InputError);
}

TEST_CASE("non-finite errors show at the top of the scale", "[compare][heatmap]") {
    rt::Image error(1, 1, glm::vec4(std::nanf(""), 0, 0, 1));
    check_colour(encoded(rt::heatmap(error, 1.0f).at(0, 0)), inferno_last);
}

TEST_CASE("legend runs from the map's first colour (left) to its last (right)", "[compare][heatmap]") {
    const rt::Image legend = rt::heatmap_legend(64, 8, "inferno");
    REQUIRE(legend.width == 64);
    REQUIRE(legend.height == 8);
    check_colour(encoded(legend.at(0, 7)), inferno_first);
    check_colour(encoded(legend.at(63, 0)), inferno_last);
    CHECK(legend.at(30, 0) == legend.at(30, 7));
}

TEST_CASE("log heat map: 1e-4 and below the first colour, 1 and above the last, 1e-2 the middle",
          "[compare][heatmap]") {
    rt::Image error(5, 1, glm::vec4(0, 0, 0, 1));
    error.at(1, 0) = {1e-4f, 0, 0, 1};
    error.at(2, 0) = {0, 1.0f, 0, 1};
    error.at(3, 0) = {0, 0, 1e-2f, 1};  // two of the four decades: t = 0.5
    error.at(4, 0) = {0, 0, 3.0f, 1};
    const rt::Image h = rt::heatmap(error, 0.1f, "inferno", rt::HeatmapScale::log);
    check_colour(encoded(h.at(0, 0)), inferno_first);
    check_colour(encoded(h.at(1, 0)), inferno_first);
    check_colour(encoded(h.at(2, 0)), inferno_last);
    check_colour(encoded(h.at(4, 0)), inferno_last);
    // the legend's middle column is t = 0.5 too
    const rt::Image bar = rt::heatmap_legend(3, 1);
    check_colour(encoded(h.at(3, 0)), encoded(bar.at(1, 0)));
    CHECK(std::string(rt::heatmap_scale_name(rt::HeatmapScale::log)) == "log");
}
