// The one failure of a comparison that is neither bad input nor a broken invariant: the two images do not
// have the same size. The command maps it to exit code 3, as idiff does.
#pragma once

#include "core/image.h"

#include <stdexcept>

namespace rt {

// Thrown when reference and test differ in width or height. what() names both sizes, e.g.
// "image sizes differ: reference 64x64, test 32x64".
struct SizeMismatch : std::runtime_error {
    int reference_width, reference_height;
    int test_width, test_height;

    SizeMismatch(int ref_w, int ref_h, int test_w, int test_h);
};

// Throws SizeMismatch unless `reference` and `test` have the same width and height.
void check_same_size(const Image& reference, const Image& test);

} // namespace rt
