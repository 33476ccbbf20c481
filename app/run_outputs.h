// The files `rastertruth run` writes into its output folder, each atomically (temporary name, then rename):
// raster.exr, truth.exr (linear, with AOVs), raster.png, truth.png (sRGB), error.png (heat map),
// error_legend.png (its colour scale), ssim.png (1 - SSIM, grey) and flip.png (FLIP, magma) when computed,
// report.json, report.html, attribution_<effect>_{alone,exact}.png with --attribute, reference.exr,
// reference.png and error_total.png (|reference - raster|) with a supersampled reference, shadow_map_<i>_<light>.exr and reflection_map_<i>_<object>.exr
// with a PNG of each for the report (depth as grey, cube faces as a cross; shadow_map_legend.png), mask_<name>.png
// (each truth mask as an overlay), projector_slide_<i>_<name>.png. The folder is
// locked while they are written (app/output_lock.h); maps and SSIM / FLIP images an earlier run left there
// (and gl.exr, gl.png, gl_error.png of a run with gl) that this run does not write are removed, and
// report.json lists this run's files under "files".
#pragma once

#include "app/attribution.h"
#include "app/comparison.h"
#include "app/reference.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// What a run may have made besides its comparison; each null when it did not.
struct RunExtras {
    // run --attribute: attribution_<effect>_alone.png and attribution_<effect>_exact.png, the error maps of its
    // variants against the truth, on the run's heat-map scale.
    const Attribution* attribution = nullptr;
    // Each projector's slide as projector_slide_<i>_<name>.png and its frustum over the raster image in report.html.
    const Scene* scene = nullptr;
    // The supersampled reference (app/reference.h): reference.exr, reference.png and error_total.png.
    const ReferenceRun* reference = nullptr;
};

// Writes every file; returns the path of report.html. Throws InputError when the folder can't be written.
std::string write_run_outputs(const std::string& dir, const Comparison& c, const nlohmann::json& report,
                              const RunExtras& extras = {});

} // namespace rt
