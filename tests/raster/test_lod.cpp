// Texture level of detail from 2x2 quads (coarse derivatives, helper pixels included), as GPUs compute it.
#include "core/texture.h"
#include "raster/pipeline.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

#include <functional>
#include <vector>

using namespace rt;
using namespace rt::raster;

namespace {

constexpr int size = 64;

// flat_scene with a texture of `texels` per side mapped once over the image (u right, v down).
Scene textured(int texels) {
    Scene s = test::flat_scene(size);
    s.textures.push_back(make_checkerboard("checks", texels, 8, glm::vec4(1.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
    s.materials[0].diffuse_texture = 0;
    return s;
}

// uv of the image-filling mapping at a world point of z = 0: (x, y) in [-1,1]^2 -> ((x+1)/2, (1-y)/2).
glm::vec2 uv_of(glm::vec3 p) {
    return {(p.x + 1.0f) * 0.5f, (1.0f - p.y) * 0.5f};
}

void add_mapped(Scene& s, const std::vector<glm::vec3>& p) {
    std::vector<glm::vec2> uv;
    for (const glm::vec3& q : p) uv.push_back(uv_of(q));
    test::add_mesh(s, p, 1, uv);
}

// An evaluator set whose shading-normal evaluator only calls record(batch, k) for each fragment (and changes no
// normal): with it every fragment goes through the batch (fragment.h shade_tile), so each is recorded.
using Record = std::function<void(const FragmentBatch&, std::size_t)>;

void record_all(const Record& record, const FragmentBatch& batch, NormalsOut) {
    for (std::size_t k = 0; k < batch.size(); ++k) record(batch, k);
}

EffectEvaluators recording(Record record) {
    EffectEvaluators e;
    e.shading_normal = make_evaluator<NormalsOut>(std::move(record), &record_all);
    return e;
}

// The LOD shade() sees at each pixel (NaN where nothing is shaded), via the main pass's shading-normal evaluator.
std::vector<float> lods(const Scene& s) {
    std::vector<float> lod(std::size_t(size * size), std::nanf(""));
    EffectEvaluators evaluators = recording([&](const FragmentBatch& b, std::size_t k) {
        lod[std::size_t(b.y[k] * size + b.x[k])] = texture_lod(s.textures[0], b.duv_dx[k], b.duv_dy[k]);
    });
    PassCounts counts;
    render_view(s, camera_view(s.camera), s.raster, evaluators, counts);
    return lod;
}

} // namespace

TEST_CASE("a screen-aligned quad with 2 texels per pixel has lod 1, with 1 texel per pixel lod 0", "[raster][lod]") {
    auto [texels, expected] = GENERATE(std::make_pair(2 * size, 1.0f), std::make_pair(size, 0.0f),
                                       std::make_pair(4 * size, 2.0f));
    Scene s = textured(texels);
    add_mapped(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
    for (float l : lods(s)) REQUIRE(l == Approx(expected).margin(1e-4));
}

TEST_CASE("a triangle inside one pixel still gets its quad's derivatives from helper pixels", "[raster][lod]") {
    Scene s = textured(2 * size);
    // A tiny triangle around the centre of pixel (21, 40), with the image-filling mapping.
    glm::vec3 c = test::at_window(s, 21.5, 40.5);
    float e = 0.25f * 2.0f / size;  // a quarter pixel: on the fixed-point grid, so snapping keeps the mapping
    add_mapped(s, {c + glm::vec3(-e, -e, 0), c + glm::vec3(e, -e, 0), c + glm::vec3(0, e, 0)});
    std::vector<float> lod = lods(s);
    int shaded = 0;
    for (float l : lod) shaded += std::isnan(l) ? 0 : 1;
    REQUIRE(shaded == 1);
    CHECK(lod[40 * size + 21] == Approx(1.0f).margin(1e-3));
}

TEST_CASE("uv derivatives are per pixel step, right and down", "[raster][lod]") {
    Scene s = textured(size);
    add_mapped(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
    glm::vec2 dx{0.0f}, dy{0.0f};
    EffectEvaluators evaluators = recording([&](const FragmentBatch& b, std::size_t k) {
        if (b.x[k] == 10 && b.y[k] == 10) dx = b.duv_dx[k], dy = b.duv_dy[k];
    });
    PassCounts counts;
    render_view(s, camera_view(s.camera), s.raster, evaluators, counts);
    CHECK(dx.x == Approx(1.0f / size));
    CHECK(dx.y == Approx(0.0f).margin(1e-6));
    CHECK(dy.x == Approx(0.0f).margin(1e-6));
    CHECK(dy.y == Approx(1.0f / size));  // v runs down the image, as rows do
}
