// Tiles: the image is cut into square tiles rendered in parallel (TBB). Each tile processes all triangles that
// may overlap it in scene order, so its pixels do not depend on the thread count or on scheduling.
#pragma once

#include "raster/assembly.h"
#include "raster/setup.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace rt::raster {

struct TileGrid {
    int width = 0, height = 0;  // image size, pixels
    int tile_size = 32;         // pixels per tile side
    int nx = 0, ny = 0;         // tiles per row and per column

    int count() const { return nx * ny; }
    PixelRect rect(int tile) const;  // the tile's pixels, clipped to the image
};

TileGrid make_tile_grid(int width, int height, int tile_size);

// For each tile, the triangles whose bounds overlap it, in scene order.
struct TileBins {
    std::vector<std::size_t> offsets;  // tile t's triangles are triangles[offsets[t] .. offsets[t + 1])
    std::vector<TriangleId> triangles;

    std::span<const TriangleId> of(int tile) const {
        return {triangles.data() + offsets[std::size_t(tile)], offsets[std::size_t(tile) + 1] - offsets[std::size_t(tile)]};
    }
};

TileBins bin_triangles(const TileGrid& grid, const Geometry& geometry);

// Calls render(tile) for every tile, in parallel.
void for_each_tile(const TileGrid& grid, const std::function<void(int tile)>& render);

} // namespace rt::raster
