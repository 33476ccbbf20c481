#include "raster/pipeline.h"

#include "core/lanes4.h"
#include "raster/environment_map.h"

#include <glm/matrix.hpp>
#include <immintrin.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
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

// Calls f(i) for each i in [0, n) with seen[i] == none, four ids compared at once (one SSE movemask), so that a
// covered run costs a compare per four pixels.
template <class F> void for_each_uncovered(const TriangleId* seen, int n, F&& f) {
    using lanes4::u32x4, lanes4::i32x4;
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        u32x4 ids;
        __builtin_memcpy(&ids, seen + i, sizeof ids);
        i32x4 none = ids == VisibilityBuffer::none;
        for (unsigned mask = unsigned(_mm_movemask_ps(__m128(none))); mask != 0; mask &= mask - 1)
            f(i + __builtin_ctz(mask));
    }
    for (; i < n; ++i)
        if (seen[i] == VisibilityBuffer::none) f(i);
}

// The pixels of `rect` that no triangle covers in `vis` (all of them when `vis` is null: a tile no triangle
// overlaps): the environment along their direction (15.3, as draw_environment_background) or the background
// colour, alpha 1.
void fill_uncovered_opaque(const Scene& scene, const View& view, const glm::dmat4* inverse_vp, Evaluator lookup,
                           const PixelRect& rect, const VisibilityBuffer* vis, const OutputChannels& out) {
    const glm::vec4 background(scene.background, 1.0f);
    const int n = rect.x1 - rect.x0 + 1;
    for (int y = rect.y0; y <= rect.y1; ++y) {
        const TriangleId* seen = vis ? vis->triangle.data() + vis->index(rect.x0, y) : nullptr;
        glm::vec4* row = out.rgba + std::ptrdiff_t(y) * out.row_stride + rect.x0;
        if (inverse_vp) {
            auto environment = [&](int i) {
                row[i] = glm::vec4(
                    environment_background(scene, *inverse_vp, rect.x0 + i, y, view.width, view.height, lookup), 1.0f);
            };
            if (seen)
                for_each_uncovered(seen, n, environment);
            else
                for (int i = 0; i < n; ++i) environment(i);
        } else if (!seen) {
            std::fill_n(row, n, background);
        } else {
            for_each_uncovered(seen, n, [&](int i) { row[i] = background; });
        }
    }
}

// What render_views keeps per job while its tiles render.
struct JobStage {
    Geometry geometry;
    TileGrid grid;
    TileBins bins;
    glm::dmat4 inverse_vp{1.0};  // with an environment: the background's primary directions
    std::vector<TileCounts> tiles;
};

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
            if (tiles[std::size_t(tile)].shaded < rect.pixels()) clear_uncovered(rect, vis, scene.background, out);
        });
    });
    draw_environment_background(scene, view, image, evaluators.environment);  // 15.3: uncovered pixels see it
    counts = PassCounts{geometry.counts, 0, 0};
    add(counts, tiles);
    return image;
}

void render_views(const Scene& scene, const RasterParams& params, std::span<ViewJob> jobs) {
    std::vector<JobStage> stages(jobs.size());
    bool environment = scene.environment.present();
    tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t j) {
        const View& view = jobs[j].view;
        JobStage& st = stages[j];
        st.geometry = assemble(scene, view);
        st.grid = make_tile_grid(view.width, view.height, params.tile_size);
        st.bins = bin_triangles(st.grid, st.geometry);
        if (environment) st.inverse_vp = glm::inverse(glm::dmat4(view.view_projection));
        st.tiles.assign(std::size_t(st.grid.count()), TileCounts{});
    });
    std::vector<int> first{0};  // job j's tiles are [first[j], first[j + 1]) of the whole job
    for (const JobStage& st : stages) first.push_back(first.back() + st.grid.count());
    std::vector<ShadeContext> contexts;
    contexts.reserve(jobs.size());
    for (std::size_t j = 0; j < jobs.size(); ++j)
        contexts.push_back({scene, stages[j].geometry, jobs[j].view, params.interpolation, *jobs[j].evaluators});
    tbb::enumerable_thread_specific<std::pair<VisibilityBuffer, ShadeScratch>> buffers;
    tbb::parallel_for(tbb::blocked_range<int>(0, first.back(), 1), [&](const tbb::blocked_range<int>& r) {
        for (int g = r.begin(); g != r.end(); ++g) {
            std::size_t j = std::size_t(std::upper_bound(first.begin(), first.end(), g) - first.begin()) - 1;
            int tile = g - first[j];
            JobStage& st = stages[j];
            const ViewJob& job = jobs[j];
            PixelRect rect = st.grid.rect(tile);
            std::span<const TriangleId> ids = st.bins.of(tile);
            const glm::dmat4* inverse_vp = environment ? &st.inverse_vp : nullptr;
            if (ids.empty()) {  // no triangle overlaps the tile: nothing to rasterize or shade, every pixel uncovered
                fill_uncovered_opaque(scene, job.view, inverse_vp, job.evaluators->environment, rect, nullptr, job.out);
                continue;
            }
            tbb::this_task_arena::isolate([&] {  // as render_view's tiles
                auto& [vis, scratch] = buffers.local();
                vis.reset(rect);
                TileCounts& counts = st.tiles[std::size_t(tile)];
                counts.rasterized = rasterize_tile(st.geometry, ids, rect, vis);
                counts.shaded = shade_tile(contexts[j], rect, vis, job.out, scratch);
                if (counts.shaded < rect.pixels())  // else every pixel was covered and shaded
                    fill_uncovered_opaque(scene, job.view, inverse_vp, job.evaluators->environment, rect, &vis,
                                          job.out);
            });
        }
    });
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        jobs[j].counts = PassCounts{stages[j].geometry.counts, 0, 0};
        add(jobs[j].counts, stages[j].tiles);
    }
}

} // namespace rt::raster
