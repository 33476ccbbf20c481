// The files a sweep writes into its folder, each atomically: sweep.csv, sweep.json, one SVG and one PNG per
// plot (sweep_plots.h) and index.html showing them. sweep-merge writes the same set.
#pragma once

#include "app/sweep/sweep_run.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// What sweep.json records beside the table: machine (core/machine.h), reproducibility (version, commit, build type,
// threads) and the Pareto fronts.
nlohmann::json sweep_extra_json(const SweepTable& table, int threads);

// Writes every file; returns the path of index.html. Throws InputError when the folder can't be written.
std::string write_sweep_outputs(const std::string& dir, const SweepTable& table, const nlohmann::json& extra);

// A plot's file stem with every character but letters, digits, '.', '-' and '_' replaced by '_'.
std::string file_stem(const std::string& name);

} // namespace rt
