// Test helpers shared by the texture and shading tests of test_core: bit-for-bit equality and seeded noise textures.
#pragma once

#include "core/image.h"
#include "core/texture.h"

#include <cstring>
#include <random>

namespace rt::test {

// Whether a and b are the same bits (a NaN equals itself, -0 differs from +0).
template <class T> bool same_bits(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

// A width x height texture of random texels (seeded), so that every tap and level weighs differently.
inline Texture noise_texture(int width, int height, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(0.0f, 1.0f);
    Image img(width, height);
    for (glm::vec4& t : img.rgba) t = {d(rng), d(rng), d(rng), d(rng)};
    return make_texture("noise", img);
}

} // namespace rt::test
