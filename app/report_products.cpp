#include "app/report_products.h"

#include "core/height_field.h"
#include "core/shapes.h"

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace rt {

namespace {

// Grid position (column, row) of each GL face in the cross.
constexpr std::array<std::array<int, 2>, 6> cross_cell = {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};

void copy_face(const Image& strip, int face, int size, Image& out) {
    const int cx = cross_cell[std::size_t(face)][0] * size, cy = cross_cell[std::size_t(face)][1] * size;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) out.at(cx + x, cy + y) = strip.at(face * size + x, y);
}

const glm::vec4 nothing_seen{0.05f, 0.08f, 0.3f, 1.0f};
constexpr float near_grey = 0.85f;  // the nearest depth's grey, apart from the cross's white empty cells

// Errors per pixel as the heat map reads them: max over R, G, B (infinite when not finite).
float pixel_error(const glm::vec4& e) {
    if (!std::isfinite(e.r) || !std::isfinite(e.g) || !std::isfinite(e.b)) return std::numeric_limits<float>::infinity();
    return std::max({e.r, e.g, e.b});
}

const std::array<double, 7> edges = {0.0, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, std::numeric_limits<double>::infinity()};

std::vector<std::uint64_t> histogram(const Image& error, const float* mask) {
    std::vector<std::uint64_t> counts(edges.size() - 1, 0);
    for (std::size_t i = 0; i < error.pixel_count(); ++i) {
        if (mask && !(mask[i] > 0.5f)) continue;
        const double v = pixel_error(error.rgba[i]);
        std::size_t bin = std::size_t(std::upper_bound(edges.begin() + 1, edges.end() - 1, v) - edges.begin() - 1);
        ++counts[bin];
    }
    return counts;
}

// A world point in the camera's pixel coordinates (x right, y down), or nullopt behind the camera.
std::optional<glm::dvec2> to_pixel(const glm::dmat4& vp, const Camera& camera, glm::dvec3 p) {
    glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
    if (!(clip.w > 1e-6)) return std::nullopt;
    return glm::dvec2((clip.x / clip.w + 1.0) * 0.5 * camera.width, (1.0 - clip.y / clip.w) * 0.5 * camera.height);
}

// The four far corners of a projector's frustum, in the order of a loop around its image.
std::array<glm::dvec3, 4> frustum_corners(const Projector& p) {
    const glm::dvec3 pos(p.position), f = glm::normalize(glm::dvec3(p.target) - pos);
    const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(p.up))), u = glm::cross(r, f);
    const double h = std::tan(glm::radians(double(p.fov_y_deg)) * 0.5), w = h * double(p.aspect);
    const double length = 1.5 * glm::length(glm::dvec3(p.target) - pos);
    std::array<glm::dvec3, 4> out;
    const std::array<std::array<double, 2>, 4> signs = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
    for (std::size_t k = 0; k < 4; ++k) out[k] = pos + length * (f + signs[k][0] * w * r + signs[k][1] * h * u);
    return out;
}

std::string svg_line(const glm::dmat4& vp, const Camera& camera, glm::dvec3 a, glm::dvec3 b) {
    auto pa = to_pixel(vp, camera, a), pb = to_pixel(vp, camera, b);
    if (!pa || !pb) return "";
    return fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\"/>", pa->x, pa->y, pb->x, pb->y);
}

} // namespace

glm::vec3 reflection_probe(const Scene& loaded, int object) {
    if (loaded.reflection.has_probe) return loaded.reflection.probe;
    Scene built;  // a height field that is a mirror: the raster's coarse rectangle, whose bounds the probe takes
    return object_bounds(height_field_geometry(loaded, GeometryFor::raster, built), object).centre();
}

Image projector_slide(const Scene& scene, const Projector& p) {
    if (p.image < 0) return Image();
    const MipLevel& level = scene.textures[std::size_t(p.image)].levels.at(0);
    Image out(level.width, level.height);
    out.rgba = level.texels;
    return out;
}

std::string projector_frusta_svg(const Scene& scene, const std::string& style) {
    if (scene.projectors.empty()) return "";
    const glm::dmat4 vp(view_projection(scene.camera));
    std::string lines;
    for (const Projector& p : scene.projectors) {
        const std::array<glm::dvec3, 4> c = frustum_corners(p);
        for (std::size_t k = 0; k < 4; ++k)
            lines += svg_line(vp, scene.camera, glm::dvec3(p.position), c[k]) + svg_line(vp, scene.camera, c[k], c[(k + 1) % 4]);
    }
    return fmt::format("<svg class=\"overlay\" data-mask=\"projector_frustum\" viewBox=\"0 0 {} {}\" "
                       "preserveAspectRatio=\"none\" style=\"{}\"><g stroke=\"#ff0\" stroke-width=\"{:.2f}\" "
                       "fill=\"none\">{}</g></svg>",
                       scene.camera.width, scene.camera.height, style, 0.006 * scene.camera.width, lines);
}

Image cube_cross(const Image& strip) {
    const int size = strip.height;
    if (size <= 0 || strip.width != 6 * size) return strip;
    Image out(4 * size, 3 * size, glm::vec4(1.0f));
    for (int face = 0; face < 6; ++face) copy_face(strip, face, size, out);
    return out;
}

Image depth_grey(const Image& depth, float& near, float& far) {
    near = std::numeric_limits<float>::infinity(), far = 0.0f;
    for (const glm::vec4& p : depth.rgba)
        if (p.a > 0.5f && std::isfinite(p.r)) near = std::min(near, p.r), far = std::max(far, p.r);
    if (!(far >= near)) near = far = 0.0f;
    Image out(depth.width, depth.height);
    const float span = far > near ? far - near : 1.0f;
    for (std::size_t i = 0; i < out.pixel_count(); ++i) {
        const glm::vec4& p = depth.rgba[i];
        const float g = near_grey * (1.0f - std::clamp((p.r - near) / span, 0.0f, 1.0f));
        out.rgba[i] = p.a > 0.5f ? glm::vec4(g, g, g, 1.0f) : nothing_seen;
    }
    return out;
}

Image depth_legend(int width, int height) {
    Image out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float g = near_grey * (1.0f - (width > 1 ? float(x) / float(width - 1) : 0.0f));
            out.at(x, y) = glm::vec4(g, g, g, 1.0f);
        }
    return out;
}

Image mask_overlay(const Image& truth, const std::string& mask) {
    Image out(truth.width, truth.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    auto it = truth.aovs.find(mask);
    if (it == truth.aovs.end()) return out;
    for (std::size_t i = 0; i < out.pixel_count(); ++i)
        if (it->second.data[i] > 0.5f) out.rgba[i] = glm::vec4(0.0f, 0.9f, 0.9f, 1.0f);
    return out;
}

nlohmann::json error_histogram_json(const Comparison& c) {
    nlohmann::json e = nlohmann::json::array();
    for (double v : edges) e.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
    nlohmann::json masks = nlohmann::json::object();
    for (const auto& [name, m] : c.mask_metrics) masks[name] = histogram(c.error, c.truth.image.aovs.at(name).data.data());
    return {{"edges", e}, {"all", histogram(c.error, nullptr)}, {"masks", masks}};
}

} // namespace rt
