// The gl renderer's passes (gl/gl.h), for comparing with llvmpipe's own figures (gl_bench.c in ../shared/perf,
// bench/gl_vs_llvmpipe.sh): each pass's median wall-clock time (glFinish to glFinish) over `runs` renders after
// one warm-up render, rendered as `run` renders gl (without AOVs: one colour target), its GL_TIME_ELAPSED
// median where the driver reports one, and the process's CPU time during the pass (llvmpipe's threads included;
// on a loaded machine the steadier figure).
#pragma once

#include <string>
#include <vector>

namespace rt::bench {

// Prints `render_gl  <total> ms   (passes: main X shadow Y ...)`, medians in ms, for the scene at `scene_path`
// with `sets` ("key=value") applied; returns 0, or 4 when the scene does not load or no GL context can be made
// (the reason printed).
int bench_gl_passes(const std::string& scene_path, int size, int runs, const std::vector<std::string>& sets);

} // namespace rt::bench
