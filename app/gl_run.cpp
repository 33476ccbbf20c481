#include "app/gl_run.h"

#include "app/gl_renderer.h"
#include "app/report_json.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/timing.h"

#include <filesystem>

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
    auto render_once = [&] { return render_gl(scene, c.plan, device); };
    TimedRender timed = repeat > 0 ? repeat_render(render_once, repeat) : TimedRender{render_once(), {}};
    const RenderResult& gl = timed.result;
    Comparison g = compare_renders(scene, c.plan, gl, c.truth, c.metric_options);
    nlohmann::json r = renderer_json(gl, timed.timing);
    r["context"] = gl_context_json(device);
    report["renderers"]["gl"] = r;
    report["metrics"]["gl"] = comparison_metrics_json(g);
    report["parity"]["gl_vs_raster"] = parity_json(scene, c, gl);
    write_gl_images(dir, g);
}

} // namespace rt
