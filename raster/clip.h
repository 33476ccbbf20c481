// Clipping in homogeneous coordinates (Sutherland-Hodgman), before the divide by w (chapter 13's pipeline).
// The view volume in clip space (GL): -w <= x <= w, -w <= y <= w, -w <= z <= w. A point is inside a plane when
// its signed distance d >= 0, with d = w + x, w - x, w + y, w - y, w + z (near), w - z (far).
#pragma once

#include "raster/vertex_stage.h"

#include <array>
#include <cstdint>

namespace rt::raster {

constexpr int clip_plane_count = 6;
constexpr int max_clip_vertices = 3 + clip_plane_count;  // each plane adds at most one vertex

// Signed distance of a clip-space point to plane `plane` (0..5 in the order above); >= 0 is inside.
float plane_distance(const glm::vec4& clip, int plane);

// Bit `plane` set when the point is outside that plane. A non-finite point is outside every plane.
std::uint32_t outcode(const glm::vec4& clip);

// A convex polygon in clip space, its vertices in the order of the triangle it came from.
struct ClipPolygon {
    std::array<ClipVertex, max_clip_vertices> v;
    int count = 0;
};

// Clips the triangle (a, b, c) against the six planes. Varyings are interpolated linearly in clip space.
// The point where an edge crosses a plane is computed from its inside end towards its outside end, so two
// triangles sharing an edge get bit-identical new vertices (no cracks). count < 3 when nothing remains.
ClipPolygon clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c);

} // namespace rt::raster
