// `run --renderers raster,gl`: the gl renderer (gl/gl.h) beside the raster, compared with the same truth.
// Adds to report.json renderers.gl {time_ms, counters, context {GL_RENDERER, GL_VERSION, device}},
// metrics.gl {all, masks} (truth as reference, as metrics.all / metrics.masks are for the raster) and
// parity.gl_vs_raster {all, masks} (the raster as reference, over the truth's masks), and writes gl.exr,
// gl.png and gl_error.png (|truth - gl| on the run's heat-map scale) into DIR.
#pragma once

#include "app/comparison.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// The renderers `--renderers` names, checked: raster always (the comparison's approximation), gl optionally.
// Throws InputError (key "--renderers") for other names.
bool wants_gl(const std::vector<std::string>& renderers);

// Renders `scene` with gl on `device`, warmed up and timed `repeat` times as the other renderers are
// (core/timing.h repeat_render; 0: once, without spread), and adds its results to `report` and `dir` (above).
void add_gl_run(const Scene& scene, const Comparison& c, const std::string& device, int repeat,
                const std::string& dir, nlohmann::json& report);

} // namespace rt
