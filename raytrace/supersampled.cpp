#include "raytrace/supersampled.h"

#include "core/error.h"
#include "core/pixel_filter.h"
#include "core/timing.h"
#include "raytrace/shade_hits.h"
#include "raytrace/truth_setup.h"

#include <tbb/parallel_for.h>

#include <array>
#include <cstdint>
#include <vector>

namespace rt {

namespace {

// Per pixel, the filter-weighted sums of the samples' RGBA and the sum of their weights.
struct FilterSums {
    std::vector<std::array<double, 4>> rgba;
    std::vector<double> weight;
};

// Adds pass `index`'s image (its pixels' samples `index`) to the sums, row by row in parallel.
void add_samples(const Image& pass, const PixelSampling& sampling, PixelFilter filter, FilterSums& sums) {
    int width = pass.width;
    tbb::parallel_for(0, pass.height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            glm::dvec2 offset = sample_offset(sampling.seed, x, y, sampling.index, sampling.radius);
            double w = filter_weight(filter, sampling.radius, offset);
            const glm::vec4& c = pass.rgba[i];
            for (int k = 0; k < 4; ++k) sums.rgba[i][std::size_t(k)] += w * double(c[k]);
            sums.weight[i] += w;
        }
    });
}

// The weighted means into `out`. A pixel none of whose samples has weight (a filter that vanishes where every
// sample fell) cannot occur for spp >= 1 with box or Blackman-Harris; for the Gaussian it would need every
// sample on the support's edge. It is written 0, never NaN.
void write_means(const FilterSums& sums, Image& out) {
    tbb::parallel_for(std::size_t(0), sums.weight.size(), [&](std::size_t i) {
        double w = sums.weight[i];
        if (!(w > 0.0)) return void(out.rgba[i] = glm::vec4(0.0f));
        const std::array<double, 4>& s = sums.rgba[i];
        out.rgba[i] = glm::vec4(float(s[0] / w), float(s[1] / w), float(s[2] / w), float(s[3] / w));
    });
}

void add_rays(RenderResult& result, const char* counter, std::uint64_t rays) { result.counters[counter] += rays; }

} // namespace

RenderResult render_supersampled(const Scene& loaded, const EffectPlan& plan) {
    int spp = loaded.truth.samples_per_pixel;
    RT_CHECK(spp >= 1 && loaded.camera.width > 0 && loaded.camera.height > 0);
    Clock::time_point start = Clock::now();
    RenderResult result;
    Scene built;
    const Scene& scene = truth_geometry(loaded, plan, built, result);
    Clock::time_point build = Clock::now();
    TruthScenes scenes = build_truth_scenes(scene, plan, plan.shadow);
    result.passes.push_back({"bvh_build", ms_since(build)});
    RayCamera camera = make_ray_camera(scene.camera);
    camera.sampling = {0, scene.truth.seed, filter_radius(scene.truth)};
    TruthContext context = truth_context(scene, plan, scenes, camera, {}, sample_footprint_scale(spp));
    Image pass = empty_truth_image(scene, plan);
    std::size_t pixels = pass.rgba.size();
    FilterSums sums{std::vector<std::array<double, 4>>(pixels, {0.0, 0.0, 0.0, 0.0}), std::vector<double>(pixels, 0.0)};
    result.counters["samples_per_pixel"] = std::uint64_t(spp);
    double passes_ms = 0.0, filter_ms = 0.0;
    for (int s = 0; s < spp; ++s) {
        camera.sampling.index = s;  // the context reads the camera by reference
        Clock::time_point t = Clock::now();
        PrimaryPass p = render_primary_pass(context, truth_trace_options(), pass);
        passes_ms += ms_since(t);
        t = Clock::now();
        add_samples(pass, camera.sampling, scene.truth.pixel_filter, sums);
        filter_ms += ms_since(t);
        add_rays(result, "rays.hit", p.hits);
        if (plan.shadow) add_rays(result, "rays.shadow", p.shadow_rays);
        if (plan.projector) add_rays(result, "rays.projector", p.projector_rays);
        if (plan.reflection) add_rays(result, "rays.reflection", p.reflection_rays);
    }
    result.counters["rays.primary"] = std::uint64_t(pixels) * std::uint64_t(spp);
    result.image = Image(scene.camera.width, scene.camera.height);
    Clock::time_point t = Clock::now();
    write_means(sums, result.image);
    result.passes.push_back({"sample_passes", passes_ms});
    result.passes.push_back({"filter", filter_ms + ms_since(t)});
    result.total_ms = ms_since(start);
    return result;
}

} // namespace rt
