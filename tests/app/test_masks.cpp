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

#include "raytrace/silhouette_mask.h"

TEST_CASE("the silhouette mask marks exactly the pixels next to a change of object id", "[app][masks]") {
    // Object 3 covers the block x in [2, 4], y in [1, 2] of an 8 x 5 image; background is -1.
    rt::Image img(8, 5);
    rt::Aov& id = img.add_aov("object_id", {"id"}, -1.0f);
    for (int y = 1; y <= 2; ++y)
        for (int x = 2; x <= 4; ++x) id.data[img.index(x, y)] = 3.0f;
    rt::add_silhouette_mask(img);
    const rt::Aov& mask = img.aovs.at("silhouette");
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 8; ++x) {
            // Closed form: within Chebyshev distance 1 of the block, and not strictly inside (the block is 2
            // rows high, so every block pixel touches the background).
            const bool near = x >= 1 && x <= 5 && y >= 0 && y <= 3;
            INFO("pixel " << x << ", " << y);
            CHECK(mask.data[img.index(x, y)] == (near ? 1.0f : 0.0f));
        }
}
