#include "bench_timing.h"

#include <algorithm>
#include <chrono>
#include <vector>

namespace rt::bench {

double time_ms(const std::function<void()>& run) {
    auto start = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median_ms(int runs, const std::function<void()>& run) {
    run();  // warm-up
    std::vector<double> times;
    for (int i = 0; i < std::max(runs, 1); ++i) times.push_back(time_ms(run));
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

} // namespace rt::bench
