// Image: float RGBA pixels plus named AOV channels, the one picture type that raster/, raytrace/ and
// compare/ pass to each other.
//
// Space: pixel (x, y) has its centre at (x + 0.5, y + 0.5); row y = 0 is the TOP row, as in image files
// (OpenImageIO's order). Renderers flip from GL's bottom-up window coordinates when they write.
// Colour: linear RGB, not clamped (values may exceed 1); alpha 1 where a surface was hit, 0 for background.
#pragma once

#include <glm/vec4.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace rt {

// An arbitrary output variable: `channels` floats per pixel, row-major, top row first.
// Channel names are written to EXR as "<aov>.<channel_names[i]>" (e.g. "normal.X").
struct Aov {
    int channels = 1;
    std::vector<std::string> channel_names;  // size == channels
    std::vector<float> data;                 // size == width * height * channels
};

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> rgba;     // size == width * height, index y * width + x
    std::map<std::string, Aov> aovs; // e.g. "depth", "normal", "object_id", "uv"; masks later

    Image() = default;
    Image(int w, int h, glm::vec4 fill = glm::vec4(0.0f));

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
    glm::vec4& at(int x, int y) { return rgba[index(x, y)]; }
    const glm::vec4& at(int x, int y) const { return rgba[index(x, y)]; }
    std::size_t pixel_count() const { return rgba.size(); }

    // Adds (or replaces) an AOV filled with `fill`, returns it.
    Aov& add_aov(const std::string& name, std::vector<std::string> channel_names, float fill = 0.0f);
};

// A w x h image without AOVs in the memory of `recycled` (an image of a previous render) where that has this
// shape and no AOVs, its pixels then left as they were, for a caller that writes every pixel; else a new one of
// zero pixels. A repeated render so writes memory already mapped, as a GPU's framebuffer is.
Image reuse_image(int w, int h, Image recycled);

} // namespace rt
