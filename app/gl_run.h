// `run --renderers raster,gl`: the gl renderer (gl/gl.h) beside the raster, compared with the same truth.
// Adds to report.json renderers.gl {time_ms, counters, context {GL_RENDERER, GL_VERSION, device}},
// metrics.gl {all, masks} (truth as reference, as metrics.all / metrics.masks are for the raster) and
// parity.gl_vs_raster {all, masks} (the raster as reference, over the truth's masks), and writes gl.exr (colour
// and alpha; gl renders no AOVs here, as nothing compares them: `render --renderer gl` writes them), gl.png and
// gl_error.png (|truth - gl| on the run's heat-map scale) into DIR.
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

// Prints gl's line of the run's summary from what add_gl_run put into `report`: its median total and pass
// times (ms) with the driver, its RMSE against the truth and against the raster.
void print_gl_summary(const nlohmann::json& report);

// `check --renderer`, `sweep --renderer` and `render --renderer`: the approximation, "raster" or "gl" (`aovs`:
// gl also renders the AOVs, gl/gl.h; the raster always does). Throws InputError (key "--renderer") for another name.
RenderResult render_approximation(const std::string& renderer, const Scene& scene, const EffectPlan& plan,
                                  const std::string& gl_device, bool aovs);

// run_comparison with `renderer` as the approximation (Comparison::raster holds its render).
Comparison run_comparison_with(const std::string& renderer, const Scene& scene, const std::string& gl_device = "auto",
                               int repeat = 0);

// Names the approximation in a report made by report_json: with "gl", renderers.raster becomes renderers.gl
// (with its context), and "approximation" says which renderer metrics.all and metrics.masks measure.
void label_approximation(nlohmann::json& report, const std::string& renderer, const std::string& gl_device = "auto");

} // namespace rt
