// Running a sweep: each point renders the raster side (one warm-up, then SweepSpec::repeat timed renders,
// core/timing.h repeat_render) and compares it with the truth, which is rendered (warmed up and timed the same
// way) once per distinct truth configuration (truth_config.h) and cached.
#pragma once

#include "app/sweep/sweep_spec.h"
#include "core/timing.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rt {

// One row of sweep.csv / sweep.json.
struct SweepRow {
    int point = 0;                    // SweepPoint::index in the full product
    std::vector<std::string> values;  // one per varied key, as given
    int truth_config = 0;             // index of the point's truth configuration, in order of first appearance
    RenderTiming raster;              // every timed render of this point, per pass and total
    RenderTiming truth;               // the timed renders of the point's truth configuration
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

} // namespace rt
