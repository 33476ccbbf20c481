// report.json: the machine-readable result of `rastertruth run` (every key documented in docs/report.md).
#pragma once

#include "app/comparison.h"
#include "core/scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// What the run was asked for, beyond the scene: recorded so the numbers can be reproduced.
struct RunInfo {
    std::vector<std::string> overrides;  // the --set arguments, as given
    int threads = 0;                     // worker threads used by both renderers
};

// {"total": ms, "passes": {name: ms}}: wall-clock milliseconds (after repeat_render: the medians).
nlohmann::json timing_json(const RenderResult& r);

// {"time_ms": ..., "time_stats": render_timing_json(t) (app/timing_json.h), "counters": {...}}; time_stats is
// left out when `t` holds no repeated runs (repeat 0).
nlohmann::json renderer_json(const RenderResult& r, const RenderTiming& t);

// {"reference": "truth", "all": metrics, "masks": {name: metrics}, "encoding": {...}, "flip_ppd": ppd}
nlohmann::json metrics_json(const Comparison& c);

// report.json's "schema_version" (docs/schema/report.json): raised when a key changes meaning or goes away,
// not when one is added.
inline constexpr int report_schema_version = 1;

nlohmann::json report_json(const Scene& scene, const Comparison& c, const RunInfo& info);

// The tool's version, commit and build type, and the thread count.
nlohmann::json reproducibility_json(int threads);

} // namespace rt
