#include "raster/clip.h"

#include <cmath>

namespace rt::raster {

namespace {

// The crossing of edge (inside, outside) with the plane: t = d_in / (d_in - d_out) from the inside end.
ClipVertex crossing(const ClipVertex& inside, float d_in, const ClipVertex& outside, float d_out) {
    return lerp(inside, outside, d_in / (d_in - d_out));
}

// One Sutherland-Hodgman step: keeps the part of `in` on the inside of `plane`.
ClipPolygon clip_against(const ClipPolygon& in, int plane) {
    ClipPolygon out;
    for (int i = 0; i < in.count; ++i) {
        const ClipVertex& a = in.v[std::size_t(i)];
        const ClipVertex& b = in.v[std::size_t((i + 1) % in.count)];
        float da = plane_distance(a.clip, plane), db = plane_distance(b.clip, plane);
        if (da >= 0.0f) out.v[std::size_t(out.count++)] = a;
        if (da >= 0.0f && db < 0.0f) out.v[std::size_t(out.count++)] = crossing(a, da, b, db);
        if (da < 0.0f && db >= 0.0f) out.v[std::size_t(out.count++)] = crossing(b, db, a, da);
    }
    return out;
}

} // namespace

float plane_distance(const glm::vec4& clip, int plane) {
    float c = clip[plane / 2];
    return plane % 2 == 0 ? clip.w + c : clip.w - c;
}

std::uint32_t outcode(const glm::vec4& clip) {
    if (!std::isfinite(clip.x) || !std::isfinite(clip.y) || !std::isfinite(clip.z) || !std::isfinite(clip.w))
        return (1u << clip_plane_count) - 1u;
    std::uint32_t code = 0;
    for (int p = 0; p < clip_plane_count; ++p)
        if (plane_distance(clip, p) < 0.0f) code |= 1u << p;
    return code;
}

ClipPolygon clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    ClipPolygon poly;
    poly.v[0] = a;
    poly.v[1] = b;
    poly.v[2] = c;
    poly.count = 3;
    // Every plane, even those no vertex is outside of: a vertex made by an earlier plane may land a rounding
    // error outside, and a neighbour sharing the edge must treat it the same way.
    for (int p = 0; p < clip_plane_count && poly.count >= 3; ++p) poly = clip_against(poly, p);
    return poly;
}

} // namespace rt::raster
