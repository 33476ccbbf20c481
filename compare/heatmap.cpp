#include "compare/heatmap.h"

#include "core/error.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rt {
namespace {

void check_map(const std::string& map) {
    const auto& maps = heatmap_maps();
    if (std::find(maps.begin(), maps.end(), map) != maps.end()) return;
    throw InputError("", "heatmap.map",
                     fmt::format("unknown colour map '{}' (expected one of: {})", map,
                                 fmt::join(maps, ", ")));
}

void check_scale(float scale_max) {
    if (std::isfinite(scale_max) && scale_max > 0.0f) return;
    throw InputError("", "heatmap.scale_max",
                     fmt::format("must be a positive finite error value, got {}", scale_max));
}

// Position on the colour map in [0, 1] of one error pixel; non-finite errors go to the top.
float map_position(const glm::vec4& e, float scale_max, HeatmapScale scale) {
    if (!std::isfinite(e.r) || !std::isfinite(e.g) || !std::isfinite(e.b)) return 1.0f;
    const float v = std::max({e.r, e.g, e.b});
    if (scale == HeatmapScale::linear) return std::clamp(v / scale_max, 0.0f, 1.0f);
    if (!(v > heatmap_log_min)) return 0.0f;
    const float decades = std::log10(heatmap_log_max / heatmap_log_min);
    return std::clamp(std::log10(v / heatmap_log_min) / decades, 0.0f, 1.0f);
}

// One float channel holding map_position() of every pixel, top row first.
OIIO::ImageBuf position_buffer(const Image& error, float scale_max, HeatmapScale scale) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(error.width, error.height, 1, OIIO::TypeDesc::FLOAT));
    std::vector<float> t(error.pixel_count());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = map_position(error.rgba[i], scale_max, scale);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, t.data());
    return buf;
}

// OIIO's 3-channel colour-mapped buffer as an Image, alpha 1. OIIO's tables for these maps are already
// LINEAR (OIIO converted matplotlib's / Google's sRGB tables to linear; see its imagebufalgo_pixelmath.cpp),
// so they are stored as they are: rt's PNG writer sRGB-encodes them back to the published colours.
// Decoding them again would darken the map.
Image image_from_rgb(const OIIO::ImageBuf& rgb_buf, int width, int height) {
    std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3);
    rgb_buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, rgb.data());
    Image out(width, height, glm::vec4(1.0f));
    for (std::size_t i = 0; i < out.pixel_count(); ++i) {
        for (int c = 0; c < 3; ++c) out.rgba[i][c] = rgb[3 * i + std::size_t(c)];
    }
    return out;
}

} // namespace

const std::vector<std::string>& heatmap_maps() {
    static const std::vector<std::string> maps = {"inferno", "magma", "viridis", "plasma", "turbo"};
    return maps;
}

const char* heatmap_scale_name(HeatmapScale scale) { return scale == HeatmapScale::log ? "log" : "linear"; }

Image heatmap(const Image& error, float scale_max, const std::string& map, HeatmapScale scale) {
    check_map(map);
    check_scale(scale_max);
    if (error.pixel_count() == 0) return Image(error.width, error.height);
    const OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::color_map(position_buffer(error, scale_max, scale), 0, map);
    if (rgb.has_error()) throw std::runtime_error("OpenImageIO color_map: " + rgb.geterror());
    return image_from_rgb(rgb, error.width, error.height);
}

Image heatmap_legend(int width, int height, const std::string& map) {
    RT_CHECK(width > 0 && height > 0);
    Image ramp(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float t = width > 1 ? float(x) / float(width - 1) : 0.0f;
            ramp.at(x, y) = glm::vec4(t, t, t, 1.0f);
        }
    }
    return heatmap(ramp, 1.0f, map);
}

} // namespace rt
