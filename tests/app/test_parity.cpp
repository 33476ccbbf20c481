// Parity (issue: end to end): on diffuse textured geometry with bilinear filtering and perspective-correct
// interpolation, the rasterizer and the ray tracer compute the same thing except where a pixel centre lies
// on one side of a silhouette for one renderer and on the other for the other. Everywhere else they differ
// only by float rounding. Measured: 1.7e-4 off silhouettes (texel edges magnify float rounding of uv by the
// texture's contrast), and both renderers sample the same pixel centres, so even silhouettes rarely differ.
// The bound is that measurement with a margin of about 6x.
#include "app/comparison.h"
#include "core/scene_load.h"
#include "tests/app/run_command.h"

#include <catch2/catch.hpp>

#include <algorithm>

namespace fs = std::filesystem;

namespace {

const char* parity_scene = R"({
  "name": "parity",
  "camera": {"eye": [0.3, 1.6, 4.2], "target": [0, 0.3, 0], "fov_y_deg": 50, "width": 160, "height": 120},
  "ambient": [0.1, 0.1, 0.1],
  "textures": [{"name": "checks", "type": "checkerboard", "resolution": 256, "checks": 8,
                "color_a": [0.9, 0.8, 0.2], "color_b": [0.1, 0.2, 0.7]}],
  "materials": [{"name": "floor", "diffuse": [1, 1, 1], "diffuse_texture": "checks", "filter": "bilinear"},
                {"name": "crate", "diffuse": [1, 1, 1], "diffuse_texture": "checks", "filter": "bilinear",
                 "wrap_u": "mirror", "wrap_v": "clamp"}],
  "objects": [{"name": "ground", "type": "plane", "size": [8, 8], "uv_scale": [4, 4], "material": "floor"},
              {"name": "box", "type": "box", "size": [1, 1, 1], "translate": [0, 0.5, 0], "rotate_deg": [0, 30, 0],
               "material": "crate"}],
  "lights": [{"type": "point", "position": [2, 4, 3], "intensity": 30}]
})";

// A pixel is on a silhouette when the truth sees a different object (or the background) at any of its
// eight neighbours: there a rasterized edge and a ray may legitimately disagree on coverage.
std::vector<bool> silhouette_mask(const rt::Image& truth) {
    const rt::Aov& id = truth.aovs.at("object_id");
    std::vector<bool> mask(truth.pixel_count(), false);
    for (int y = 0; y < truth.height; ++y)
        for (int x = 0; x < truth.width; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int nx = std::clamp(x + dx, 0, truth.width - 1), ny = std::clamp(y + dy, 0, truth.height - 1);
                    if (id.data[truth.index(nx, ny)] != id.data[truth.index(x, y)]) mask[truth.index(x, y)] = true;
                }
    return mask;
}

} // namespace

TEST_CASE("raster and truth agree off silhouettes on diffuse textured geometry", "[parity]") {
    fs::path dir = rt::test::temp_dir("parity");
    std::ofstream(dir / "parity.json") << parity_scene;
    rt::Scene scene = rt::load_scene((dir / "parity.json").string());
    rt::Comparison c = rt::run_comparison(scene);

    std::vector<bool> silhouette = silhouette_mask(c.truth.image);
    float max_interior = 0.0f;
    std::size_t silhouette_pixels = 0;
    for (std::size_t i = 0; i < c.error.pixel_count(); ++i) {
        const glm::vec4& e = c.error.rgba[i];
        float m = std::max({e.r, e.g, e.b});
        if (silhouette[i]) ++silhouette_pixels;
        else max_interior = std::max(max_interior, m);
    }
    INFO("max error off silhouettes " << max_interior << ", silhouette pixels " << silhouette_pixels
                                      << ", overall max " << c.metrics.max);
    CHECK(max_interior < 1e-3f);
    CHECK(silhouette_pixels > 0);
    CHECK(silhouette_pixels < c.error.pixel_count() / 10);
    CHECK(c.metrics.pixels_over <= silhouette_pixels);  // over 1e-3 only where a silhouette may explain it
}

TEST_CASE("affine interpolation bends the checks: large error off silhouettes", "[parity]") {
    fs::path dir = rt::test::temp_dir("parity-affine");
    std::ofstream(dir / "parity.json") << parity_scene;
    rt::Scene scene = rt::load_scene((dir / "parity.json").string(), {{"raster.interpolation", "affine"}});
    rt::Comparison c = rt::run_comparison(scene);
    std::vector<bool> silhouette = silhouette_mask(c.truth.image);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < c.error.pixel_count(); ++i) {
        const glm::vec4& e = c.error.rgba[i];
        if (!silhouette[i] && std::max({e.r, e.g, e.b}) > 0.05f) ++wrong;
    }
    INFO("pixels off silhouettes with error > 0.05: " << wrong);
    CHECK(wrong > c.error.pixel_count() / 50);
}
