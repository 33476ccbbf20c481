// Repeated timings (core/timing.h) as JSON, the one shape report.json and sweep.json share (docs/report.md,
// "Times with their spread"), and as a line of text: every time in milliseconds.
#pragma once

#include "core/timing.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// How q1, median and q3 are computed, as report.json states it.
extern const char* const quantile_method;

// {"median", "min", "max", "q1", "q3", "samples": [...], "cold"}.
nlohmann::json time_stats_json(const TimeStats& s);

// The same back; throws nlohmann::json::exception for a malformed object.
TimeStats time_stats_from(const nlohmann::json& j);

// {"repeat", "quantiles": quantile_method, "total": stats, "passes": {name: stats}}; a pass with a note
// (pass_note) also carries "estimate": true|false and "note".
nlohmann::json render_timing_json(const RenderTiming& t);

// The same back (notes are not read: they come from the table).
RenderTiming render_timing_from(const nlohmann::json& j);

// {"total": median, "passes": {name: median}}: the medians alone, in the shape of report.json's time_ms.
nlohmann::json median_times_json(const RenderTiming& t);

// "median 12.3 ms (q1 11.9, q3 12.8; cold 40.1; 3 runs)"
std::string spread_text(const TimeStats& s);

} // namespace rt
