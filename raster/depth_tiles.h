// The storage order of a shadow map's depths (15.5.2): square tiles of 8x8 texels, the tiles row by row (top to
// bottom, left to right) and each tile's 64 texels row by row. A lookup's filter taps and a quad's neighbouring
// fragments then read one or a few 256-byte tiles instead of one cache line in each of several rows that lie a
// whole map row (8 KB at 2048^2) apart. A map whose size is not a multiple of 8 is padded to whole tiles; the
// padding texels are +infinity and lie outside [0, size)^2, which no lookup reads (lookups clamp to the map).
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace rt::raster {

inline constexpr int depth_tile_shift = 3;                 // tiles of 2^3 = 8 texels per side
inline constexpr int depth_tile_side = 1 << depth_tile_shift;
inline constexpr int depth_tile_texels = depth_tile_side * depth_tile_side;

// Tiles per row (and per column) of a size x size map.
constexpr int depth_tiles_per_row(int size) { return (size + depth_tile_side - 1) >> depth_tile_shift; }

// Stored texels of a size x size map, padding included.
constexpr std::size_t depth_tiled_count(int size) {
    std::size_t n = std::size_t(depth_tiles_per_row(size)) * std::size_t(depth_tile_side);
    return n * n;
}

// Offset of the first texel of row j (in [0, size)) of its tiles; add depth_column_offset(i) for texel (i, j).
constexpr std::size_t depth_row_offset(int j, int size) {
    std::size_t tile_row = std::size_t(j >> depth_tile_shift) * std::size_t(depth_tiles_per_row(size));
    return tile_row * std::size_t(depth_tile_texels) + std::size_t((j & (depth_tile_side - 1)) << depth_tile_shift);
}

// Offset of column i (in [0, size)) inside a row of tiles.
constexpr std::size_t depth_column_offset(int i) {
    return std::size_t(i >> depth_tile_shift) * std::size_t(depth_tile_texels) +
           std::size_t(i & (depth_tile_side - 1));
}

// Index of texel (i, j), i and j in [0, size).
constexpr std::size_t depth_index(int i, int j, int size) { return depth_row_offset(j, size) + depth_column_offset(i); }

// An allocator whose resize() leaves new elements uninitialised, for storage that is written in full before it
// is read (a depth pass writes every texel): no pass over tens of megabytes before the real writes.
template <class T> struct UninitializedAllocator : std::allocator<T> {
    template <class U> struct rebind {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() = default;
    template <class U> UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
    template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

// A map's texels in the order above.
using DepthTexels = std::vector<float, UninitializedAllocator<float>>;

} // namespace rt::raster
