// Per-effect masks: every mask AOV the truth writes gets its own metrics.
#include "app/comparison.h"

#include <catch2/catch.hpp>

TEST_CASE("metrics_per_mask covers exactly the known 1-channel mask AOVs", "[app][masks]") {
    rt::Image truth(4, 1, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    rt::Image raster = truth;
    raster.at(0, 0) = glm::vec4(0.3f, 0.3f, 0.3f, 1.0f);  // an error only at pixel 0
    rt::Aov& shadow = truth.add_aov("shadow", {"mask"}, 0.0f);
    shadow.data[0] = 1.0f;
    shadow.data[1] = 1.0f;
    truth.add_aov("mirror", {"mask"}, 0.0f).data[3] = 1.0f;
    truth.add_aov("depth", {"Z"}, 1.0f);            // not a mask
    truth.add_aov("silhouette", {"a", "b"}, 1.0f);  // not 1 channel: ignored

    auto m = rt::metrics_per_mask(truth, raster, 1e-3f);
    REQUIRE(m.size() == 2);
    CHECK(m.at("shadow").pixels == 2);
    CHECK(m.at("shadow").mae == Approx(0.15));  // 0.3 on one of two pixels
    CHECK(m.at("shadow").pixels_over == 1);
    CHECK(m.at("mirror").pixels == 1);
    CHECK(m.at("mirror").mae == 0.0);
}
