#include "compare/size_mismatch.h"

#include <fmt/format.h>

namespace rt {

SizeMismatch::SizeMismatch(int ref_w, int ref_h, int test_w, int test_h)
    : std::runtime_error(fmt::format("image sizes differ: reference {}x{}, test {}x{}", ref_w, ref_h,
                                     test_w, test_h)),
      reference_width(ref_w), reference_height(ref_h), test_width(test_w), test_height(test_h) {}

void check_same_size(const Image& reference, const Image& test) {
    if (reference.width == test.width && reference.height == test.height) return;
    throw SizeMismatch(reference.width, reference.height, test.width, test.height);
}

} // namespace rt
