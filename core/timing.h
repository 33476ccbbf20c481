// Time as data (DESIGN.md "Time is data"): a wall clock, the spread of repeated timings, and the repeat loop
// that every command times renders with. Renderer-agnostic: it repeats any callable returning a RenderResult
// and aggregates its passes by name. Every time here is wall-clock milliseconds.
#pragma once

#include "core/effect_plan.h"

#include <chrono>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rt {

using Clock = std::chrono::steady_clock;

// Timed runs after the warm-up when a command is not told otherwise (`--repeat`).
inline constexpr int default_repeat = 3;

// Milliseconds from `start` to now.
double ms_since(Clock::time_point start);

// The p-quantile (p in [0, 1]) of `sorted` (ascending, non-empty) by linear interpolation between order
// statistics: h = (n - 1) p, Q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]) (Hyndman and Fan's
// type 7, the default of R and numpy). One sample: that sample for every p.
double quantile(std::span<const double> sorted, double p);

// The spread of repeated timings, ms. median = quantile 0.5, q1 / q3 = quantiles 0.25 / 0.75 (type 7, above),
// min / max the extremes, samples the timed runs in the order they ran, cold the warm-up run before them
// (first touch of memory, thread pool start-up, caches), kept apart and out of every other field.
struct TimeStats {
    double median = 0.0, min = 0.0, max = 0.0, q1 = 0.0, q3 = 0.0;
    std::vector<double> samples;
    double cold = 0.0;
};

// Statistics of `samples` (non-empty; RT_CHECK otherwise) with the warm-up time `cold`.
TimeStats summarize(std::span<const double> samples, double cold);

// One renderer's repeated timings: its total and each pass, by pass name.
struct RenderTiming {
    int repeat = 0;  // timed runs after the warm-up (the length of every samples)
    TimeStats total;
    std::map<std::string, TimeStats> passes;
};

// A pass time that is not measured on its own, or not once per run: how a reader should take it.
struct PassNote {
    std::string_view pass;
    bool estimate;          // a share of another pass's thread time, not a measured interval
    std::string_view note;  // one sentence for reports
};

// The one table of such passes (truth: shadow_rays, projector_rays, reflection_rays are estimates). nullptr for a
// pass measured on its own every run.
const PassNote* pass_note(std::string_view pass);

// The result of repeat_render: the warm-up run's images, the last timed run's counters (a counter measured
// during the run, such as gl's CPU time per pass, then describes a timed run, not the warm-up; counts of work
// are the same in every run), `passes` (one entry per name, in the warm-up's order) and `total_ms` replaced by
// the medians of the timed runs, and the full statistics.
struct TimedRender {
    RenderResult result;
    RenderTiming timing;
};

// Called before each run: `run` from 0 (the warm-up) to `runs - 1`.
using RunCallback = std::function<void(int run, int runs)>;

// Runs `render` 1 + `repeat` times (repeat >= 1, RT_CHECK otherwise): one warm-up, then `repeat` timed runs.
// Within one run, passes of the same name are summed; a pass absent from a run has no sample for it.
TimedRender repeat_render(const std::function<RenderResult()>& render, int repeat, const RunCallback& on_run = {});

// Aggregates already-made runs (runs[0] the warm-up; at least two runs) into a RenderTiming.
RenderTiming aggregate_runs(const std::vector<RenderResult>& runs);

} // namespace rt
