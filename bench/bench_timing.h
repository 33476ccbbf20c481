// Timing helpers of the benchmark: median wall-clock time of repeated runs after a warm-up.
#pragma once

#include <functional>

namespace rt::bench {

// Runs `run` once to warm up (caches, page faults, Embree's lazy initialisation), then `runs` times, and
// returns the median wall-clock time in milliseconds.
double median_ms(int runs, const std::function<void()>& run);

// Wall-clock time of one call, milliseconds.
double time_ms(const std::function<void()>& run);

} // namespace rt::bench
