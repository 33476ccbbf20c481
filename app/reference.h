// The run's second reference (README "Two references"; docs/metrics.md "Aliasing"). With
// truth.samples_per_pixel > 1, or `run --reference supersampled`, the raster is compared twice:
//   technique error  against the pixel-centre truth (raytrace.h; report.json "metrics"): each technique's own
//                    error, everything else sampled alike;
//   total error      against the supersampled reference (raytrace/supersampled.h; "total_error"): what the
//                    raster's one sample per pixel gets wrong as well;
//   aliasing         total minus technique error, in the metrics that add up (decomposed_error.h; "aliasing").
// The reference carries the centre truth's AOVs and masks, so both errors are taken over the same masks.
#pragma once

#include "app/comparison.h"
#include "core/scene.h"
#include "core/timing.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// The samples per pixel `--reference supersampled` asks for when the scene's truth.samples_per_pixel is 1.
inline constexpr int default_reference_spp = 64;

// `run --reference` (empty: as the scene says): "supersampled" sets truth.samples_per_pixel to
// default_reference_spp when it is 1, "pixel_centre" sets it to 1. The scene's resolved document says so too.
void apply_reference_option(Scene& scene, const std::string& reference);

// Whether the run renders the supersampled reference: truth.samples_per_pixel > 1.
bool wants_supersampled(const Scene& scene);

struct ReferenceRun {
    Comparison total;     // truth: the supersampled reference with the centre truth's AOVs; raster: the run's
    RenderTiming timing;  // the reference's renders (warm-up and `repeat` timed runs); empty with repeat 0
};

// Renders the reference (announced as stage "reference"; timed like the run's renders) and compares the
// run's raster with it, with the run's metric options.
ReferenceRun run_reference(const Scene& scene, const Comparison& technique, int repeat,
                           const StageCallback& on_stage = {});

// report.json's "reference": {kind: "pixel_centre" | "supersampled", samples_per_pixel, texture_filter}, and for
// a supersampled one {pixel_filter, pixel_filter_radius (pixels, the one used), seed}.
nlohmann::json reference_json(const Scene& scene);

// Adds to report.json "renderers.reference" (times and counters), "total_error" {all, masks} with every metric,
// and "aliasing" {all, masks}: total_error - metrics in the decomposed metrics.
void add_reference_json(const Comparison& technique, const ReferenceRun& reference, nlohmann::json& report);

// What `run` prints of it: the total error and the aliasing (total - technique error), RMSE and FLIP over all
// pixels; empty without a supersampled reference.
std::string reference_lines(const nlohmann::json& report);

} // namespace rt
