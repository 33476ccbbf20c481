// The benchmark's figures as data (`rastertruth_bench --json FILE`): one JSON document with the machine, the
// settings and every figure the text table prints. Times in milliseconds, ray rates in millions of rays per
// second, medians of the timed runs after one warm-up.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace rt::bench {

// What the figures were measured on: {"cpus", "cpu_model", "load_average": [1, 5, 15 minutes]} (Linux's
// /proc; "unknown" / empty where it cannot be read).
nlohmann::json machine_info();

// Writes `doc` to `path` (indented), through a temporary file renamed into place so that no half-written file
// is left behind. Throws std::runtime_error naming the path when it cannot be written.
void write_json(const std::string& path, const nlohmann::json& doc);

} // namespace rt::bench
