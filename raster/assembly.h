// Primitive assembly: the vertex stage, then per triangle trivial reject or accept by outcodes, homogeneous
// clipping of the rest, and setup. The result lists the triangles to rasterize in scene order, in the fixed
// chunks they were assembled in. A whole (unclipped) triangle is kept as its index only and set up again where
// it is needed, from the vertex stage's window positions (bit-identical every time); only the pieces of
// clipped triangles are stored set up. Meshes for the truth only (Mesh::use) are left out. At a million triangles, fresh memory is the main cost, so this matters.
#pragma once

#include "core/scene.h"
#include "raster/setup.h"
#include "raster/vertex_stage.h"
#include "raster/view.h"

#include <cstdint>
#include <vector>

namespace rt::raster {

struct AssemblyCounts {
    std::uint64_t submitted = 0;   // triangles of the scene
    std::uint64_t clipped = 0;     // triangles that crossed a plane of the view volume and kept a part
    std::uint64_t culled = 0;      // triangles entirely outside the view volume
    std::uint64_t degenerate = 0;  // triangles (or fan pieces of clipped ones) with zero area after snapping
};

// A triangle of Geometry: (chunk << chunk_index_bits) | index in the chunk's primitives.
using TriangleId = std::uint32_t;
constexpr int chunk_index_bits = 17;  // a chunk of 2^14 scene triangles yields at most 7 * 2^14 < 2^17
constexpr std::uint32_t chunk_index_mask = (1u << chunk_index_bits) - 1u;

// In GeometryChunk::primitives: an index into the chunk's pieces; without it, a triangle of the chunk's mesh.
// In RasterTri::v: an index into the chunk's clipped vertices; without it, a vertex of the mesh.
constexpr std::uint32_t piece_flag = 1u << 31;
constexpr std::uint32_t clipped_flag = 1u << 31;

struct GeometryChunk {
    int mesh = 0;
    std::vector<std::uint32_t> primitives;  // rasterizable triangles in scene order (see piece_flag)
    std::vector<RasterTri> pieces;          // fan pieces of clipped triangles, set up
    std::vector<ClipVertex> clipped;        // vertices made by clipping
};

// A triangle with its corners' varyings (in the order of RasterTri::p).
struct TriangleRef {
    RasterTri tri;
    ClipVertex corner[3];
};

struct Geometry {
    const Scene* scene = nullptr;  // the scene assembled; it must outlive the Geometry
    int width = 0, height = 0;     // the view's image size
    TransformedVertices vertices;
    std::vector<GeometryChunk> chunks;
    AssemblyCounts counts;

    RasterTri triangle(TriangleId id) const;
    TriangleRef ref(TriangleId id) const;
    std::size_t triangle_count() const;
};

// Calls f(id, triangle) for every triangle of g in scene order.
template <class F> void for_each_triangle(const Geometry& g, F&& f) {
    for (std::size_t c = 0; c < g.chunks.size(); ++c)
        for (std::size_t i = 0; i < g.chunks[c].primitives.size(); ++i) {
            TriangleId id = TriangleId((c << chunk_index_bits) | i);
            f(id, g.triangle(id));
        }
}

// Runs the vertex stage and primitive assembly for `view`, in parallel over fixed chunks of triangles, so the
// result does not depend on the thread count.
Geometry assemble(const Scene& scene, const View& view);

} // namespace rt::raster
