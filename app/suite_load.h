// CI suites for `rastertruth check`: a JSON file listing cases, each a scene, --set overrides and thresholds.
//
//   {"suite": "ci", "cases": [{"name": "basic", "scene": "fig15_1_basic_texturing",
//     "set": ["camera.width=96"], "fail": {"ssim": 0.9, "masks.silhouette.rmse": 0.3}, "warn": {"rmse": 0.02}}]}
//
// "scene" is a path relative to the suite file, an absolute path, or a built-in scene name. Thresholds are
// those of --fail / --warn (compare/thresholds.h); keys that start with "baseline." or "time." are gates
// (app/gates.h), whose value may also be a ratio string such as "1.3x". Format: docs/report.md, docs/ci.md.
#pragma once

#include "app/gates.h"
#include "compare/thresholds.h"

#include <string>
#include <vector>

namespace rt {

struct SuiteCase {
    std::string name;                 // unique in the suite; [A-Za-z0-9_.-]+ (it names the output folder)
    std::string scene;                // resolved: a path that exists, or a built-in scene name
    std::vector<std::string> sets;    // KEY=VALUE overrides, in order
    std::vector<Threshold> thresholds;
    std::vector<Gate> gates;  // baseline.* and time.* keys
};

struct Suite {
    std::string name;
    std::string path;
    std::vector<SuiteCase> cases;
};

// Throws InputError naming the file, the key path (e.g. "cases.1.fail.ssim") and the line for a missing or
// unreadable file, malformed JSON, a missing or mistyped key, an unknown key or metric, or a duplicate name.
Suite load_suite(const std::string& path);

} // namespace rt
