// The truth's passes alone (issue 11.2): a quick figure to compare two builds by, as --raster-passes is for the
// raster. Each pass's median over the runs, not one run's value, so that interleaved A/B runs of two builds are
// comparable on a noisy machine.
#pragma once

#include <string>
#include <vector>

namespace rt::bench {

// Prints, for the scene at `scene_path` (size^2; skipped with a reason when it does not load), the median
// render_truth time and the median of each of its passes over `runs` runs after a warm-up, milliseconds, as
// `truth_passes <name> median_ms M  <pass> M ...`. `sets` ("key=value", as rastertruth's --set) are applied to the
// scene.
void bench_truth_passes(const std::string& scene_path, int size, int runs, const std::vector<std::string>& sets = {});

} // namespace rt::bench
