// The shading stage of the main pass: a visible fragment becomes a SurfacePoint, technique evaluators plug in
// through FragmentHooks, and core's shade() gives its colour (one call per covered pixel).
#pragma once

#include "core/image.h"
#include "core/shading.h"
#include "raster/assembly.h"
#include "raster/interpolate.h"
#include "raster/rasterize.h"
#include "raster/view.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <functional>
#include <span>

namespace rt::raster {

// A visible fragment of the main pass.
struct Fragment {
    int x = 0, y = 0;          // pixel, y = 0 the top row
    SurfacePoint point;        // world space; normal unit, facing the viewer for double-sided materials
    float eye_depth = 0.0f;    // distance from the eye along the view axis, scene units
    bool front_facing = true;  // GL's gl_FrontFacing: counter-clockwise as seen from the view
    TriangleId triangle = 0;   // the triangle seen (Geometry::triangle)
    const TriangleRef* corners = nullptr;  // its corners and their varyings, valid while the fragment is shaded
    glm::dvec3 weights{0.0};   // the corners' varying weights at the pixel (interpolate.h varying_weights)
};

// Per-fragment technique evaluators (chapter 15's later sections plug in here, one file each). Each is
// optional; an empty function means the effect is not in the plan.
struct FragmentHooks {
    // Shadow mapping (15.5.2): fills one visibility factor in [0,1] per scene light (preset to 1).
    std::function<void(const Fragment&, std::span<float> light_visibility)> light_visibility;
    // Reflection / environment / projector (15.3-15.5.1): returns the fragment's radiance given the shaded one.
    std::function<glm::vec3(const Fragment&, glm::vec3 shaded)> radiance;
    // Projector texture mapping (15.4): fills one projected colour per scene projector (preset to 0), the
    // projector image's linear RGB that shade() turns into diffuse light (core/shading.h).
    std::function<void(const Fragment&, std::span<glm::vec3> projected)> projector_light;
};

// Everything the shading stage reads.
struct ShadeContext {
    const Scene& scene;
    const Geometry& geometry;
    const View& view;
    Interpolation interpolation = Interpolation::perspective;
    const FragmentHooks& hooks;
};

// Where the shading stage writes: the image's RGBA and its AOVs (core/image.h), one slot per pixel.
struct OutputChannels {
    int width = 0;              // image width: pixel (x, y) is slot y * width + x
    glm::vec4* rgba = nullptr;  // linear RGB, alpha 1
    float* depth = nullptr;     // "depth" Z: eye_depth
    float* normal = nullptr;    // "normal" X, Y, Z: world-space shading normal
    float* object_id = nullptr; // "object_id" id
    float* uv = nullptr;        // "uv" U, V
};

// The output image: background colour with alpha 0, AOVs depth 0, normal 0, object_id -1, uv 0.
Image make_output_image(int width, int height, glm::vec3 background);
OutputChannels output_channels(Image& image);

// The fragment of triangle `id` (corners `t`) at pixel (x, y), with the uv derivatives of its quad.
Fragment make_fragment(const ShadeContext& ctx, TriangleId id, const TriangleRef& t, int x, int y,
                       const UvDerivatives& duv);

// shade() with the hooks' light visibility and radiance; `visibility` is scratch space, one float per light.
glm::vec3 shade_fragment(const ShadeContext& ctx, const Fragment& f, std::span<float> visibility);

// The triangles seen in one 2x2 quad, each set up once with its corners and its uv derivatives over the quad
// (helper pixels included), as a GPU runs one quad per triangle.
struct QuadCache {
    struct Entry {
        TriangleId id = 0;
        TriangleRef ref;
        UvDerivatives duv;
    };
    Entry entries[4];
    int count = 0;

    const Entry& get(const ShadeContext& ctx, TriangleId id, int qx, int qy);
};

// Shades the covered pixels of `rect` in the 2x2 quad whose top-left pixel is (qx, qy). Returns how many.
std::uint64_t shade_quad(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis,
                         const OutputChannels& out, int qx, int qy, QuadCache& quad, std::span<float> visibility);

// Shades every covered pixel of `rect` once, quad by quad. Returns the number of shade() calls.
std::uint64_t shade_tile(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis,
                         const OutputChannels& out);

} // namespace rt::raster
