// The files `rastertruth run` writes into its output folder, each atomically (temporary name, then rename):
// raster.exr, truth.exr (linear, with AOVs), raster.png, truth.png (sRGB), error.png (heat map),
// error_legend.png (its colour scale), ssim.png (1 - SSIM, grey) and flip.png (FLIP, magma) when computed,
// report.json, report.html, shadow_map_<i>_<light>.exr and reflection_map_<i>_<object>.exr. The folder is
// locked while they are written (app/output_lock.h); maps and SSIM / FLIP images an earlier run left there
// (and gl.exr, gl.png, gl_error.png of a run with gl) that this run does not write are removed, and
// report.json lists this run's files under "files".
#pragma once

#include "app/comparison.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// Writes every file; returns the path of report.html. Throws InputError when the folder can't be written.
std::string write_run_outputs(const std::string& dir, const Comparison& c, const nlohmann::json& report);

} // namespace rt
