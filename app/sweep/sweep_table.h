// A sweep's table as files: sweep.json (the whole table, which sweep-merge reads back) and sweep.csv (one row
// per point). Columns are documented in docs/sweep.md; metric columns come generically from the metrics JSON,
// so every metric compare/ adds appears without changes here.
#pragma once

#include "app/sweep/sweep_run.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace rt {

// {"key.path": leaf} for every leaf of nested objects, keys joined by '.' (arrays are leaves).
std::vector<std::pair<std::string, nlohmann::json>> flatten_json(const nlohmann::json& j, const std::string& prefix = "");

// One row's cells by column name: "point", each varied key, "truth_config", "raster.total_ms",
// "raster.<pass>_ms", "truth.total_ms", "truth.<pass>_ms" (medians), each time also with its quartiles
// ("raster.total_q1_ms", "raster.total_q3_ms", ...), then "all.<metric>" and "masks.<mask>.<metric>". The
// approximation's columns are named after spec.renderer: "gl.total_ms", "gl.main_ms", ... for `--renderer gl`.
std::vector<std::pair<std::string, nlohmann::json>> row_cells(const SweepSpec& spec, const SweepRow& row);

// The union of every row's columns: point, varied keys, truth_config, times (raster then truth), metrics.
std::vector<std::string> csv_columns(const SweepTable& table);

// RFC 4180 text: a header line, then one line per row; absent cells and nulls are empty.
std::string sweep_csv(const SweepTable& table);

// The table as JSON (spec, points_total, truth_configs, rows); `extra` keys (machine, ...) are merged in.
nlohmann::json sweep_json(const SweepTable& table, const nlohmann::json& extra = nlohmann::json::object());

// The table back from sweep_json's output. Throws InputError (naming `file`) for a malformed document.
SweepTable table_from_json(const nlohmann::json& j, const std::string& file);

} // namespace rt
