#include "app/threads.h"

#include "core/error.h"

namespace rt {

ThreadLimit::ThreadLimit(int threads) {
    if (threads < 0) throw InputError("", "--threads", "must be 0 (all cores) or a positive count");
    if (threads > 0)
        control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
}

int ThreadLimit::threads() const {
    return int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

} // namespace rt
