// The plots of a sweep (docs/sweep.md): for each error column, error against raster time with the Pareto
// front marked and the truth's time drawn as the cost of exactness, and error against each varied key.
#pragma once

#include "app/sweep/plot.h"
#include "app/sweep/sweep_run.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// The error columns that get plots: overall and per mask ("all.rmse", "masks.shadow.rmse"), every column whose
// metric name is "rmse" or holds both "flip" and "mean" (FLIP's mean, once compare/ reports it).
std::vector<std::string> error_columns(const SweepTable& table);

// A plot and the file stem it is written under (e.g. "time_vs_all.rmse").
struct NamedPlot {
    std::string stem;
    Plot plot;
};

std::vector<NamedPlot> sweep_plots(const SweepTable& table);

// For each error column: the points on the front of (raster time, error), by increasing median time, a point
// dominated only when its q1 .. q3 interval lies entirely above another's (app/sweep/pareto.h):
// {"all.rmse": [point, ...]}.
nlohmann::json pareto_json(const SweepTable& table);

} // namespace rt
