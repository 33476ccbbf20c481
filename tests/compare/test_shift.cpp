// The shift-tolerant error forgives a one-pixel shift of an edge, not a wrong colour.
#include "compare/shift_tolerant.h"

#include <catch2/catch.hpp>

TEST_CASE("shift-tolerant error forgives a one-pixel edge shift", "[compare][shift]") {
    rt::Image ref(8, 4, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)), test = ref;
    for (int y = 0; y < 4; ++y)
        for (int x = 4; x < 8; ++x) ref.at(x, y) = glm::vec4(1.0f);
    for (int y = 0; y < 4; ++y)
        for (int x = 3; x < 8; ++x) test.at(x, y) = glm::vec4(1.0f);  // the edge one pixel to the left
    const auto e0 = rt::shift_tolerant_error(ref, test, 0);
    const auto e1 = rt::shift_tolerant_error(ref, test, 1);
    CHECK(rt::shift_stats(e0, 0, 0.01f).max == 1.0);
    CHECK(rt::shift_stats(e1, 1, 0.01f).max == 0.0);
    test.at(6, 2) = glm::vec4(0.5f, 1.0f, 1.0f, 1.0f);  // a wrong colour inside stays visible
    const rt::ShiftStats s = rt::shift_stats(rt::shift_tolerant_error(ref, test, 1), 1, 0.01f);
    CHECK(s.max == Approx(0.5));
    CHECK(s.pixels_over == 1);
    CHECK(s.percent_over == Approx(100.0 / 32.0));
}
