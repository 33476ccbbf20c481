#include "raster/pipeline.h"

#include "raster/environment_map.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>

#include <utility>
#include <vector>

namespace rt::raster {

namespace {

struct TileCounts {
    std::uint64_t rasterized = 0;
    std::uint64_t shaded = 0;
};

void add(PassCounts& pass, const std::vector<TileCounts>& tiles) {
    for (const TileCounts& t : tiles) {
        pass.fragments_rasterized += t.rasterized;
        pass.fragments_shaded += t.shaded;
    }
}

} // namespace

VisibilityPass render_visibility(const Scene& scene, const View& view, int tile_size, bool triangles) {
    VisibilityPass pass{assemble(scene, view), VisibilityBuffer({0, 0, view.width - 1, view.height - 1}, triangles), {}};
    pass.counts.assembly = pass.geometry.counts;
    TileGrid grid = make_tile_grid(view.width, view.height, tile_size);
    TileBins bins = bin_triangles(grid, pass.geometry);
    std::vector<TileCounts> tiles(std::size_t(grid.count()));
    for_each_tile(grid, [&](int tile) {
        tiles[std::size_t(tile)].rasterized = rasterize_tile(pass.geometry, bins.of(tile), grid.rect(tile), pass.visibility);
    });
    add(pass.counts, tiles);
    return pass;
}

Image render_view(const Scene& scene, const View& view, const RasterParams& params,
                  const EffectEvaluators& evaluators, PassCounts& counts, Image target, bool aovs) {
    Geometry geometry = assemble(scene, view);
    TileGrid grid = make_tile_grid(view.width, view.height, params.tile_size);
    TileBins bins = bin_triangles(grid, geometry);
    // Not cleared beforehand: each tile writes each of its pixels once, shaded or cleared.
    Image image = make_output_image(view.width, view.height, scene.background, std::move(target), aovs, false);
    OutputChannels out = output_channels(image);
    ShadeContext ctx{scene, geometry, view, params.interpolation, evaluators};
    // One tile's visibility and shading scratch, reused by each thread.
    tbb::enumerable_thread_specific<std::pair<VisibilityBuffer, ShadeScratch>> buffers;
    std::vector<TileCounts> tiles(std::size_t(grid.count()));
    for_each_tile(grid, [&](int tile) {
        // Isolated: should an evaluator run parallel work, this thread must not pick up another tile meanwhile, which
        // would reuse its buffer.
        tbb::this_task_arena::isolate([&] {
            PixelRect rect = grid.rect(tile);
            auto& [vis, scratch] = buffers.local();
            vis.reset(rect);
            tiles[std::size_t(tile)].rasterized = rasterize_tile(geometry, bins.of(tile), rect, vis);
            tiles[std::size_t(tile)].shaded = shade_tile(ctx, rect, vis, out, scratch);
            clear_uncovered(rect, vis, scene.background, out);
        });
    });
    draw_environment_background(scene, view, image, evaluators.environment);  // 15.3: uncovered pixels see it
    counts = PassCounts{geometry.counts, 0, 0};
    add(counts, tiles);
    return image;
}

} // namespace rt::raster
