// Golden baselines for `check --baseline DIR` (docs/ci.md): per suite case, the images and report.json of a run
// that was accepted, so that a later change that moves the approximation and the truth alike (which leaves
// their difference, and so every metric threshold, where it was) is still caught.
//
//   DIR/<case>/RENDERER.exr   the approximation's image, RGBA without AOVs ("raster.exr", or "gl.exr")
//   DIR/<case>/truth.exr      the truth's, likewise
//   DIR/<case>/report.json    the case's report, with its metrics and timings
//
// `check --update-baseline` writes them, each file atomically; DIR can then be committed to the repository.
#pragma once

#include "app/comparison.h"
#include "core/image.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

struct Baseline {
    std::string dir;       // DIR/<case>
    Image approximation;  // RENDERER.exr
    Image truth;          // truth.exr
    nlohmann::json report;
};

// Writes the case's three files (creating DIR/<case>). Throws InputError when they cannot be written.
void write_baseline(const std::string& dir, const std::string& case_name, const std::string& renderer,
                    const Comparison& comparison, const nlohmann::json& report);

// Reads them back. Throws InputError naming the missing or unreadable file, and saying how to write it.
Baseline read_baseline(const std::string& dir, const std::string& case_name, const std::string& renderer);

// {RENDERER: metrics, "truth": metrics}: compute_metrics (compare/metrics.h) of this run's images against the
// baseline's (the baseline as reference), at the per-channel `threshold` of percent_over. Throws InputError
// naming the baseline file when its size differs from this run's.
nlohmann::json baseline_image_metrics(const Baseline& baseline, const std::string& renderer,
                                      const Comparison& comparison, float threshold);

} // namespace rt
