// Cube maps made in code for the app tests.
#pragma once

#include "core/cubemap.h"

#include <array>

namespace rt::test {

// A cube map whose texels vary smoothly with direction (red, green, blue = direction's x, y, z mapped to [0, 1]).
inline CubeMap direction_cube(int size) {
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[std::size_t(f)] = Image(size, size);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                glm::vec3 d = cube_direction(f, {(float(i) + 0.5f) / float(size), (float(j) + 0.5f) / float(size)});
                faces[std::size_t(f)].at(i, j) = glm::vec4(0.5f * d + 0.5f, 1.0f);
            }
    }
    return cube_from_faces("directions", faces);
}

} // namespace rt::test
