// Worker threads for both renderers, set once per command through TBB (0 = every core). Results do not
// depend on it; it is recorded in reports.
#pragma once

#include <tbb/global_control.h>

#include <memory>

namespace rt {

class ThreadLimit {
public:
    explicit ThreadLimit(int threads);
    int threads() const;  // the number of worker threads in force

private:
    std::unique_ptr<tbb::global_control> control_;
};

} // namespace rt
