// Running a sweep: each point renders the raster side (one warm-up, then the median of SweepSpec::repeat timed
// renders) and compares it with the truth, which is rendered once per distinct truth configuration
// (truth_config.h), cached and timed.
#pragma once

#include "app/sweep/sweep_spec.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rt {

// Wall-clock times of one renderer, milliseconds.
struct SweepTiming {
    double total_ms = 0.0;
    std::map<std::string, double> passes_ms;  // pass name -> ms
};

// One row of sweep.csv / sweep.json.
struct SweepRow {
    int point = 0;                    // SweepPoint::index in the full product
    std::vector<std::string> values;  // one per varied key, as given
    int truth_config = 0;             // index of the point's truth configuration, in order of first appearance
    SweepTiming raster;               // median of the timed renders (per pass and total, each its own median)
    SweepTiming truth;                // the one render of the point's truth configuration
    nlohmann::json metrics;           // {"reference", "all": {...}, "masks": {name: {...}}} as in report.json
};

struct SweepTable {
    SweepSpec spec;
    int points_total = 0;        // points of the full product (all shards)
    int truth_configs = 0;       // distinct truth configurations of the full product
    std::vector<SweepRow> rows;  // ordered by point
};

// Called after each point: `done` of `total` points of this shard, seconds since the sweep began.
using SweepProgress = std::function<void(int done, int total, const SweepRow& row, double elapsed_s)>;

// Validates every point of the product first (a bad key or value throws InputError before anything renders),
// then renders this shard's points.
SweepTable run_sweep(const SweepSpec& spec, const SweepProgress& on_point = {});

// Median of `values` (mean of the middle two for an even count); 0 for none.
double median(std::vector<double> values);

// Per-pass and total medians of several renders' timings.
SweepTiming median_timing(const std::vector<SweepTiming>& runs);

} // namespace rt
