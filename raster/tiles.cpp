#include "raster/tiles.h"

#include "core/error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>

namespace rt::raster {

namespace {

constexpr std::size_t max_bin_groups = 32;           // parallel binning: groups of chunks, each counted apart
constexpr std::size_t max_group_counters = 1u << 22;  // bounds groups x tiles, the counters' memory

// The tiles a triangle's bounds overlap.
PixelRect tile_span(const TileGrid& grid, const PixelRect& bounds) {
    return {bounds.x0 / grid.tile_size, bounds.y0 / grid.tile_size, bounds.x1 / grid.tile_size,
            bounds.y1 / grid.tile_size};
}

template <class F> void for_each_overlapped_tile(const TileGrid& grid, const RasterTri& t, F&& f) {
    PixelRect s = tile_span(grid, t.bounds);
    for (int ty = s.y0; ty <= s.y1; ++ty)
        for (int tx = s.x0; tx <= s.x1; ++tx) f(std::size_t(ty * grid.nx + tx));
}

// Calls f(id, triangle) for the triangles of chunks [first, last) in scene order.
template <class F> void for_each_triangle_in(const Geometry& g, std::size_t first, std::size_t last, F&& f) {
    for (std::size_t c = first; c < last; ++c)
        for (std::size_t i = 0; i < g.chunks[c].primitives.size(); ++i) {
            TriangleId id = TriangleId((c << chunk_index_bits) | i);
            f(id, g.triangle(id));
        }
}

// Contiguous ranges of chunks with about equal numbers of triangles: group k is [cut[k], cut[k + 1]).
std::vector<std::size_t> group_cuts(const Geometry& g, std::size_t tiles) {
    std::size_t total = g.triangle_count();
    std::size_t groups = std::min({max_bin_groups, g.chunks.size(), std::max<std::size_t>(1, max_group_counters / tiles)});
    std::vector<std::size_t> cut{0};
    std::size_t seen = 0;
    for (std::size_t c = 0; c < g.chunks.size(); ++c) {
        seen += g.chunks[c].primitives.size();
        if (cut.size() < groups && seen * groups >= total * cut.size() && c + 1 < g.chunks.size()) cut.push_back(c + 1);
    }
    cut.push_back(g.chunks.size());
    return cut;
}

} // namespace

PixelRect TileGrid::rect(int tile) const {
    int tx = tile % nx, ty = tile / nx;
    return {tx * tile_size, ty * tile_size, std::min(width, (tx + 1) * tile_size) - 1,
            std::min(height, (ty + 1) * tile_size) - 1};
}

TileGrid make_tile_grid(int width, int height, int tile_size) {
    RT_CHECK(width > 0 && height > 0 && tile_size > 0);
    return {width, height, tile_size, (width + tile_size - 1) / tile_size, (height + tile_size - 1) / tile_size};
}

// A counting sort by tile, in parallel over groups of chunks: each group counts its triangles per tile, the
// bins are laid out tile by tile and group by group within a tile, and each group fills its own slots. So
// every bin lists its triangles in scene order whatever the scheduling.
TileBins bin_triangles(const TileGrid& grid, const Geometry& geometry) {
    std::size_t tiles = std::size_t(grid.count());
    std::vector<std::size_t> cut = group_cuts(geometry, tiles);
    std::size_t groups = cut.size() - 1;
    std::vector<std::vector<std::size_t>> slot(groups, std::vector<std::size_t>(tiles, 0));
    tbb::parallel_for(std::size_t(0), groups, [&](std::size_t k) {
        for_each_triangle_in(geometry, cut[k], cut[k + 1], [&](TriangleId, const RasterTri& t) {
            for_each_overlapped_tile(grid, t, [&](std::size_t tile) { ++slot[k][tile]; });
        });
    });
    TileBins bins;
    bins.offsets.assign(tiles + 1, 0);
    std::size_t next = 0;
    for (std::size_t tile = 0; tile < tiles; ++tile) {
        bins.offsets[tile] = next;
        for (std::size_t k = 0; k < groups; ++k) next += std::exchange(slot[k][tile], next);
    }
    bins.offsets[tiles] = next;
    bins.triangles.resize(next);
    tbb::parallel_for(std::size_t(0), groups, [&](std::size_t k) {
        for_each_triangle_in(geometry, cut[k], cut[k + 1], [&](TriangleId id, const RasterTri& t) {
            for_each_overlapped_tile(grid, t, [&](std::size_t tile) { bins.triangles[slot[k][tile]++] = id; });
        });
    });
    return bins;
}

void for_each_tile(const TileGrid& grid, const std::function<void(int tile)>& render) {
    tbb::parallel_for(tbb::blocked_range<int>(0, grid.count(), 1), [&](const tbb::blocked_range<int>& r) {
        for (int tile = r.begin(); tile != r.end(); ++tile) render(tile);
    });
}

} // namespace rt::raster
