#include "raster/raster.h"

#include "raster/pipeline.h"

#include <chrono>

namespace rt {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void add_counters(Counters& c, const raster::PassCounts& p) {
    c["triangles.submitted"] += p.assembly.submitted;
    c["triangles.clipped"] += p.assembly.clipped;
    c["triangles.culled"] += p.assembly.culled;
    c["triangles.degenerate"] += p.assembly.degenerate;
    c["fragments.rasterized"] += p.fragments_rasterized;
    c["fragments.shaded"] += p.fragments_shaded;
}

// The technique evaluators the plan calls for; none yet beyond 15.1's texturing, which shade() does itself.
raster::FragmentHooks hooks_for(const EffectPlan& /*plan*/) {
    return {};
}

} // namespace

RenderResult render_raster(const Scene& scene, const EffectPlan& plan) {
    Clock::time_point start = Clock::now();
    RenderResult result;
    raster::PassCounts counts;
    Clock::time_point main_start = Clock::now();
    result.image = raster::render_view(scene, raster::camera_view(scene.camera), scene.raster, hooks_for(plan), counts);
    result.passes.push_back({"main", ms_since(main_start)});
    result.counters["passes.main"] = 1;
    add_counters(result.counters, counts);
    result.total_ms = ms_since(start);
    return result;
}

} // namespace rt
