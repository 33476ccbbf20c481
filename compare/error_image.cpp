#include "compare/error_image.h"

#include <glm/common.hpp>

namespace rt {

Image error_image(const Image& reference, const Image& test) {
    check_same_size(reference, test);
    Image out(reference.width, reference.height);
    for (std::size_t i = 0; i < out.pixel_count(); ++i) {
        const glm::vec4 d = glm::abs(reference.rgba[i] - test.rgba[i]);
        out.rgba[i] = glm::vec4(d.r, d.g, d.b, 1.0f);
    }
    return out;
}

} // namespace rt
