// Render targets (shadow maps, cube faces, images with their AOVs) are tens of megabytes each. glibc returns such
// blocks to the system when they are freed, so the next render of the same scene touches fresh pages again: on
// this project's VMs about 11 us a page, 45 ms for one 2048^2 float shadow map, more than its rasterization.
// A GPU driver keeps its framebuffers between frames; this does the same for a process that renders repeatedly
// (warm-up and --repeat runs, sweeps, benchmarks) by keeping freed memory in the heap for reuse.
#pragma once

namespace rt {

// Call once at the start of main(), before any large allocation. Process-wide; changes no result.
void keep_freed_memory_for_reuse();

} // namespace rt
