#include "app/gl_run.h"

#include "app/gl_renderer.h"
#include "app/mixed_render.h"
#include "app/report_json.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/timing.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <fmt/format.h>

#include <filesystem>
#include <functional>

namespace rt {

namespace {

// `image` with the truth's mask AOVs, so that a comparison against it has the per-effect masks.
RenderResult with_masks(RenderResult r, const Image& truth) {
    for (const std::string& name : mask_names()) {
        auto it = truth.aovs.find(name);
        if (it != truth.aovs.end()) r.image.aovs[name] = it->second;
    }
    return r;
}

nlohmann::json parity_json(const Scene& scene, const Comparison& c, const RenderResult& gl) {
    Comparison p = compare_renders(scene, c.plan, gl, with_masks(c.raster, c.truth.image), c.metric_options);
    nlohmann::json j = comparison_metrics_json(p);
    j["reference"] = "raster";
    return j;
}

void write_gl_images(const std::string& dir, const Comparison& g) {
    std::filesystem::create_directories(dir);
    std::filesystem::path d(dir);
    write_image((d / "gl.exr").string(), g.raster.image);
    write_image((d / "gl.png").string(), g.raster.image);
    write_image((d / "gl_error.png").string(), g.heatmap);
}

// `render` warmed up and timed `repeat` times (core/timing.h repeat_render), or run once without spread when
// repeat is 0.
TimedRender timed_or_once(const std::function<RenderResult()>& render, int repeat) {
    return repeat > 0 ? repeat_render(render, repeat) : TimedRender{render(), {}};
}

} // namespace

bool wants_gl(const std::vector<std::string>& renderers) {
    bool gl = false;
    for (const std::string& r : renderers) {
        if (r == "gl") gl = true;
        else if (r != "raster")
            throw InputError("", "--renderers", "unknown renderer '" + r + "' (allowed: raster, gl)");
    }
    return gl;
}

void add_gl_run(const Scene& scene, const Comparison& c, const std::string& device, int repeat,
                const std::string& dir, nlohmann::json& report) {
    TimedRender timed = timed_or_once([&] { return render_gl(scene, c.plan, device, false); }, repeat);
    const RenderResult& gl = timed.result;
    Comparison g = compare_renders(scene, c.plan, gl, c.truth, c.metric_options);
    nlohmann::json r = renderer_json(gl, timed.timing);
    r["context"] = gl_context_json(device);
    report["renderers"]["gl"] = r;
    report["metrics"]["gl"] = comparison_metrics_json(g);
    report["parity"]["gl_vs_raster"] = parity_json(scene, c, gl);
    write_gl_images(dir, g);
}

void print_gl_summary(const nlohmann::json& report) {
    const nlohmann::json& gl = report["renderers"]["gl"];
    std::string passes;
    for (const auto& [name, ms] : gl["time_ms"]["passes"].items()) passes += fmt::format(", {} {:.2f}", name, ms.get<double>());
    fmt::print("gl: {:.2f} ms median total{} (ms) on {}\n", gl["time_ms"]["total"].get<double>(), passes,
               gl["context"]["GL_RENDERER"].get<std::string>());
    auto rmse = [](const nlohmann::json& m) { return m["all"].contains("rmse") ? m["all"]["rmse"].dump() : "-"; };
    fmt::print("error (truth vs gl, RGB): rmse {}   gl vs raster: rmse {}\n", rmse(report["metrics"]["gl"]),
               rmse(report["parity"]["gl_vs_raster"]));
}

RenderResult render_approximation(const std::string& renderer, const Scene& scene, const EffectPlan& plan,
                                  const std::string& gl_device, bool aovs) {
    if (renderer == "gl") {
        require_all_approx(scene, scene.raster_evaluators, "gl");
        return render_gl(scene, plan, gl_device, aovs);
    }
    if (renderer != "raster") throw InputError("", "--renderer", "unknown renderer '" + renderer + "' (allowed: raster, gl)");
    return render_raster_with(scene, plan, scene.raster_evaluators);
}

Comparison run_comparison_with(const std::string& renderer, const Scene& scene, const std::string& gl_device,
                               int repeat) {
    if (renderer == "raster") return run_comparison(scene, {}, {}, repeat);
    EffectPlan plan = plan_effects(scene);
    TimedRender approximation =
        timed_or_once([&] { return render_approximation(renderer, scene, plan, gl_device, false); }, repeat);
    TimedRender truth = timed_or_once([&] { return render_truth(scene, plan); }, repeat);
    Comparison c = compare_renders(scene, plan, std::move(approximation.result), std::move(truth.result));
    c.raster_timing = std::move(approximation.timing);
    c.truth_timing = std::move(truth.timing);
    return c;
}

void label_approximation(nlohmann::json& report, const std::string& renderer, const std::string& gl_device) {
    report["approximation"] = renderer;
    if (renderer != "gl") return;
    report["renderers"]["gl"] = report["renderers"]["raster"];
    report["renderers"]["gl"]["context"] = gl_context_json(gl_device);
    report["renderers"].erase("raster");
}

} // namespace rt
