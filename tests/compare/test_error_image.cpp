// error_image(): per-channel |a - b| with alpha 1.
#include "compare/error_image.h"

#include <catch2/catch.hpp>

TEST_CASE("error image holds per-channel absolute differences, alpha 1", "[compare][error_image]") {
    rt::Image ref(2, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    rt::Image test(2, 1, glm::vec4(0.5f, 0.5f, 0.5f, 0.0f));
    test.at(1, 0) = {0.25f, 0.75f, 0.5f, 0.0f};
    const rt::Image e = rt::error_image(ref, test);
    CHECK(e.at(0, 0) == glm::vec4(0, 0, 0, 1));
    CHECK(e.at(1, 0) == glm::vec4(0.25f, 0.25f, 0.0f, 1.0f));
    CHECK_THROWS_AS(rt::error_image(ref, rt::Image(1, 2)), rt::SizeMismatch);
}
