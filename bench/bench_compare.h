// The comparison's cost on the pair side_by_side.sh times against NVIDIA's FLIP tool: a 1920x1080 8-bit
// uniform-noise image and its 3x3 box blur, in memory (no file reading), per metric and for all of them.
#pragma once

namespace rt::bench {

// Prints one line per metric: median ms of `runs` runs after a warm-up, with all TBB threads.
void bench_compare(int runs);

} // namespace rt::bench
