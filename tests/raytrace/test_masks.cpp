// The truth's derived masks against their definitions, pixel by pixel. Shadow boundaries (shadow_rays.h): a
// region pixel is on the boundary when its (2 radius + 1)^2 window, clipped at the edges, holds region pixels of
// both shadow values; a straight shadow edge gives a band 2 radius pixels wide. Silhouettes (silhouette_mask.h):
// a pixel whose clipped 3 x 3 neighbourhood holds another object id.
#include "raytrace/shadow_rays.h"
#include "raytrace/silhouette_mask.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace rt;

namespace {

// The definition, looked up window by window.
float boundary_by_definition(const Image& image, const std::vector<float>& mask, const std::vector<float>* inside,
                             const std::vector<float>* outside, int x, int y, int radius) {
    auto in_region = [&](std::size_t k) {
        if (inside) return (*inside)[k] > 0.5f;
        return image.rgba[k].a == 1.0f && !(outside && (*outside)[k] > 0.5f);
    };
    if (!in_region(image.index(x, y))) return 0.0f;
    bool lit = false, dark = false;
    for (int j = std::max(0, y - radius); j <= std::min(image.height - 1, y + radius); ++j)
        for (int i = std::max(0, x - radius); i <= std::min(image.width - 1, x + radius); ++i) {
            std::size_t k = image.index(i, j);
            if (in_region(k)) (mask[k] > 0.5f ? dark : lit) = true;
        }
    return lit && dark ? 1.0f : 0.0f;
}

// A 37 x 23 image with random coverage, shadow, mirror and mirror_shadow masks.
Image random_masks(unsigned seed) {
    std::mt19937 rng(seed);
    std::bernoulli_distribution coin(0.5), rare(0.15);
    Image image(37, 23, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    Aov& shadow = image.add_aov("shadow", {"mask"}, 0.0f);
    Aov& mirror = image.add_aov("mirror", {"mask"}, 0.0f);
    Aov& mirror_shadow = image.add_aov("mirror_shadow", {"mask"}, 0.0f);
    for (std::size_t k = 0; k < image.pixel_count(); ++k) {
        image.rgba[k].a = rare(rng) ? 0.0f : 1.0f;
        shadow.data[k] = rare(rng) ? 1.0f : 0.0f;
        mirror.data[k] = coin(rng) ? 1.0f : 0.0f;
        mirror_shadow.data[k] = coin(rng) ? 1.0f : 0.0f;
    }
    return image;
}

} // namespace

TEST_CASE("Shadow boundary masks equal their window definition at every pixel", "[raytrace][boundary]") {
    unsigned seed = GENERATE(1u, 2u, 3u);
    int radius = GENERATE(0, 1, 2, 5);
    Image image = random_masks(seed);
    add_shadow_boundary(image, radius);
    add_mirror_shadow_boundary(image, radius);
    const std::vector<float>& mirror = image.aovs.at("mirror").data;
    int differing = 0, set = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            std::size_t k = image.index(x, y);
            float plain = boundary_by_definition(image, image.aovs.at("shadow").data, nullptr, &mirror, x, y, radius);
            float seen = boundary_by_definition(image, image.aovs.at("mirror_shadow").data, &mirror, nullptr, x, y, radius);
            differing += image.aovs.at("shadow_boundary").data[k] != plain ? 1 : 0;
            differing += image.aovs.at("mirror_shadow_boundary").data[k] != seen ? 1 : 0;
            set += int(plain + seen);
        }
    CHECK(differing == 0);
    if (radius > 0) CHECK(set > 0);
}

TEST_CASE("A straight shadow edge has a boundary band 2 radius pixels wide", "[raytrace][boundary]") {
    Image image(20, 9, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    Aov& shadow = image.add_aov("shadow", {"mask"}, 0.0f);
    for (int y = 0; y < image.height; ++y)
        for (int x = 10; x < image.width; ++x) shadow.data[image.index(x, y)] = 1.0f;
    add_shadow_boundary(image, 2);
    const std::vector<float>& band = image.aovs.at("shadow_boundary").data;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) CHECK(band[image.index(x, y)] == (x >= 8 && x <= 11 ? 1.0f : 0.0f));
}

TEST_CASE("The silhouette mask marks the pixels whose 3 x 3 neighbourhood holds another object id", "[raytrace][masks]") {
    unsigned seed = GENERATE(1u, 2u);
    std::mt19937 rng(seed);
    std::bernoulli_distribution change(0.1);
    Image image(31, 17, glm::vec4(0.0f));
    Aov& id = image.add_aov("object_id", {"id"}, -1.0f);
    for (std::size_t k = 1; k < image.pixel_count(); ++k) id.data[k] = change(rng) ? float(k % 3) - 1.0f : id.data[k - 1];
    add_silhouette_mask(image);
    const std::vector<float>& ids = image.aovs.at("object_id").data;
    int differing = 0, set = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            bool other = false;
            for (int j = std::max(0, y - 1); j <= std::min(image.height - 1, y + 1); ++j)
                for (int i = std::max(0, x - 1); i <= std::min(image.width - 1, x + 1); ++i)
                    other = other || ids[image.index(i, j)] != ids[image.index(x, y)];
            differing += image.aovs.at("silhouette").data[image.index(x, y)] != (other ? 1.0f : 0.0f) ? 1 : 0;
            set += other ? 1 : 0;
        }
    CHECK(differing == 0);
    CHECK(set > 0);
    CHECK(set < int(image.pixel_count()));
}
