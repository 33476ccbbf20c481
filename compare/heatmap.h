// Error heat maps through OpenImageIO's colour maps, on a FIXED scale chosen by the caller, so that maps of
// different runs are comparable (STYLE.md, habits to avoid, 6): never normalised to an image's own range.
#pragma once

#include "core/image.h"
#include "core/scene.h"

#include <string>
#include <vector>

namespace rt {

// The colour map names accepted (OpenImageIO's ImageBufAlgo::color_map): "inferno" (the default),
// "magma", "viridis", "plasma", "turbo".
const std::vector<std::string>& heatmap_maps();

// Colour-maps an error image (e.g. error_image()): per pixel v = max(R, G, B) of `error`, t = v / scale_max
// clamped to [0, 1] (t = 1 for non-finite errors), colour = map(t). `scale_max` > 0 is the error, in the
// error image's units, shown as the map's last colour.
// Output: linear RGB in [0, 1], alpha 1: OIIO's map tables are linear already (converted by OIIO from the
// published sRGB tables), so written as sRGB PNG by rt's writer the map shows its published colours.
// Throws InputError for an unknown map or a scale_max that is not a positive finite number.
// With HeatmapScale::log, t = log10(v / 1e-4) / 4 clamped to [0, 1] instead (error 1e-4 and below: the first
// colour; 1 and above: the last; scale_max is then only checked): small and large errors on one map.
Image heatmap(const Image& error, float scale_max, const std::string& map = "inferno",
              HeatmapScale scale = HeatmapScale::linear);

// The log scale's range, errors in the error image's units.
inline constexpr float heatmap_log_min = 1e-4f;
inline constexpr float heatmap_log_max = 1.0f;

// "linear" or "log".
const char* heatmap_scale_name(HeatmapScale scale);

// A colour bar `width` x `height` pixels (both > 0) for the report's legend: column x shows
// t = x / (width - 1), so the left column is error 0 and the right column is scale_max; every row is the
// same. Same colour space as heatmap(). The caller prints the labels (0 and scale_max) beside it.
Image heatmap_legend(int width, int height, const std::string& map = "inferno");

} // namespace rt
