#include "raytrace/double_lanes.h"

namespace rt {

bool wide_lanes() {
    static const bool supported = __builtin_cpu_supports("avx512f");
    return supported;
}

} // namespace rt
