// Primary rays of the ground truth: one through the centre of each pixel, by the convention of
// core/camera_rays.h (pixel (x, y), y = 0 the top row, centre (x + 0.5, y + 0.5), unprojected through the inverse
// of the rasterizer's view-projection). Rays are generated in double and traced in float by Embree, in coherent
// groups over small pixel blocks.
#pragma once

#include "core/camera_rays.h"
#include "raytrace/embree_scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rt {

// Where in each pixel a pass's primary rays go: through the centre (index < 0, the truth's convention), or
// through sample `index` of each pixel's pattern, at core/pixel_filter.h's sample_offset(seed, x, y, index,
// radius) pixels from the centre (the supersampled reference, raytrace/supersampled.h).
struct PixelSampling {
    int index = -1;
    std::uint32_t seed = 0;
    double radius = 0.5;  // pixels
};

// Per-image state of ray generation: the camera and the inverse of the very view-projection matrix the
// rasterizer uses (the float matrix of view_projection(), inverted in double), with the parts of core's
// primary_ray() that are the same for every pixel computed once (see pixel_ray).
struct RayCamera {
    Camera camera;
    glm::dmat4 inverse_view_projection{1.0};
    glm::dvec4 near_terms{0.0};  // inverse_view_projection's z and w columns at ndc z = -1: M[2] * -1 + M[3]
    glm::dvec4 far_terms{0.0};   // ... at ndc z = +1: M[2] * 1 + M[3]
    glm::dvec3 view_axis{0.0, 0.0, -1.0};  // unit, eye towards target
    PixelSampling sampling;                 // the pixel centres unless a pass of the supersampled reference
};

RayCamera make_ray_camera(const Camera& camera);

// The primary ray through the image point (px, py), in pixels from the top-left corner of the image:
// bit for bit the ray of core's primary_ray(camera, inverse_view_projection, pixel_to_ndc(px, py, w, h))
// (tests/raytrace checks every pixel of several cameras), 3-4 times faster because the per-image terms above
// are hoisted out, in the same order of floating-point operations as glm's matrix-vector product. Ray
// generation in double otherwise costs more than Embree's tracing of the ray (bench/).
PrimaryRay pixel_ray(const RayCamera& camera, double px, double py);

// The primary ray through the centre of pixel (x, y).
inline PrimaryRay pixel_center_ray(const RayCamera& camera, int x, int y) {
    return pixel_ray(camera, double(x) + 0.5, double(y) + 0.5);
}

// The float ray Embree traces for a primary ray: direction rounded to float (not renormalised), tnear/tfar
// = t_near/t_far. Hit distances t are in units of this direction.
struct TracedRay {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    float t_near = 0.0f;
    float t_far = 0.0f;
};

TracedRay to_traced(const PrimaryRay& ray);

// to_traced(pixel_center_ray(camera, x, y)) for the `count` pixels x0, x0 + 1, ... of row y, into out[0 .. count),
// bit for bit: the same operations in the same order, eight pixels at a time where the CPU has wide lanes
// (raytrace/double_lanes.h) and `wide`, else two, each a lane of one vector operation (every lane is rounded as
// the scalar operation would be). Cuts the double divisions' share of ray generation by up to eight.
void traced_center_row(const RayCamera& camera, int x0, int y, int count, TracedRay* out, bool wide = true);

// How rays reach Embree. All modes find the same closest hits up to Embree's float rounding; which one the
// truth uses is fixed (see raytrace.h), so its bits never depend on the mode's internal grouping.
enum class TraceMode {
    single,    // rtcIntersect1, one ray at a time
    packet8,   // rtcIntersect8 over 4x2 pixel blocks, coherent context
    packet16,  // rtcIntersect16 over 4x4 pixel blocks, coherent context
    stream,    // rtcIntersect1M over 8x8 pixel blocks, coherent context
};

const char* to_string(TraceMode mode);

struct TraceOptions {
    TraceMode mode = TraceMode::packet16;
    int tile_size = 32;  // pixels per side of one TBB task; a positive multiple of 8 so blocks never straddle tiles
};

// A rectangle of pixels [x0, x0 + width) x [y0, y0 + height): the unit of parallel work.
struct Tile {
    int x0 = 0;
    int y0 = 0;
    int width = 0;
    int height = 0;
};

// The image cut into tile_size x tile_size tiles (clipped at the right and bottom edges), row by row. The tiles,
// and the pixel blocks traced together inside them, depend on the image alone, never on the thread count.
std::vector<Tile> image_tiles(int width, int height, int tile_size);

// The primary rays of one tile and what they hit, row-major within the tile (index (y - y0) * width + x - x0).
struct TileRays {
    std::vector<TracedRay> rays;
    std::vector<RayHit> hits;
    std::uint64_t hit_count = 0;
    std::vector<double> columns;  // scratch: the ray terms of the tile's columns
};

// The primary ray of pixel (x, y) under camera.sampling: through its centre, or through its sample.
TracedRay sampled_pixel_ray(const RayCamera& camera, int x, int y);

// Generates and traces the primary rays of one tile of the camera's image (tile.x0 and tile.y0 multiples of 8),
// through the pixels' centres or their samples (camera.sampling).
void trace_primary_tile(const EmbreeScene& scene, const RayCamera& camera, TraceMode mode, const Tile& tile,
                        TileRays& out);

// The closest hits of a list of rays that belong to no pixel grid (the reflected rays of a batch of mirror hits):
// hits[k] for rays[k] (hits is resized), traced as `mode` says in consecutive groups of the list, 16 rays per
// rtcIntersect16 (packet16), 8 (packet8), 64 per rtcIntersect1M (stream) or one by one (single). Neighbours in the
// list should be neighbours in space: the coherent modes pay for rays that part.
void trace_ray_list(const EmbreeScene& scene, TraceMode mode, std::span<const TracedRay> rays,
                    std::vector<RayHit>& hits);

// The primary rays of every pixel of the camera's image, row-major, top row first, generated in parallel.
std::vector<TracedRay> generate_primary_rays(const RayCamera& camera);

// Traces one given ray per pixel of a width x height image (`rays` row-major, top row first) in parallel over
// image_tiles() and returns how many hit something. When `hits` is not null it is resized to width * height and
// receives each pixel's closest hit.
std::uint64_t trace_rays(const EmbreeScene& scene, const std::vector<TracedRay>& rays, int width, int height,
                         const TraceOptions& options = {}, std::vector<RayHit>* hits = nullptr);

// As trace_rays for the camera's primary rays, generating each block's rays just before tracing them.
std::uint64_t trace_primary(const EmbreeScene& scene, const RayCamera& camera, const TraceOptions& options = {},
                            std::vector<RayHit>* hits = nullptr);

} // namespace rt
