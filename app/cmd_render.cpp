// `rastertruth render SCENE --renderer raster|truth|reference|gl -o FILE [--repeat N]`: one renderer's image,
// .exr (linear, with AOVs) or .png (sRGB), from the warm-up run of N + 1 (core/timing.h repeat_render); prints the
// spread. `reference` is the supersampled truth (raytrace/supersampled.h) at truth.samples_per_pixel.
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/gl_renderer.h"
#include "app/gl_run.h"
#include "app/progress.h"
#include "app/scene_options.h"
#include "app/threads.h"
#include "app/timing_json.h"
#include "core/effect_plan.h"
#include "core/image_io.h"
#include "core/timing.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "raytrace/supersampled.h"

#include <fmt/format.h>

namespace rt {

namespace {

struct RenderOptions {
    SceneOptions scene;
    std::string renderer = "raster";
    std::string out_file;
    std::string gl_device = "auto";
    int repeat = default_repeat;
};

int render(const RenderOptions& o) {
    ThreadLimit limit(o.scene.threads);
    Scene scene = load_scene_from_options(o.scene);
    EffectPlan plan = plan_effects(scene);
    TimedRender timed;
    {
        ProgressLine progress;
        auto render_once = [&] {
            if (o.renderer == "truth") return render_truth(scene, plan);
            if (o.renderer == "reference") return render_supersampled(scene, plan);
            return render_approximation(o.renderer, scene, plan, o.gl_device, true);
        };
        timed = repeat_render(render_once, o.repeat,
                              [&](int run, int runs) { progress.stage(fmt::format("{} {}/{}", o.renderer, run + 1, runs)); });
    }
    write_image(o.out_file, timed.result.image);
    fmt::print("{}: {} ({} x {}) in {}\n", o.renderer, o.out_file, scene.camera.width, scene.camera.height,
               spread_text(timed.timing.total));
    return exit_code::pass;
}

} // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand("render", "Render SCENE with one renderer into an image file");
    cmd->add_option("scene", options->scene.scene, "Scene file (JSON or glTF) or built-in scene name")->required();
    cmd->add_option("--renderer", options->renderer, "Which renderer")
        ->check(CLI::IsMember({"raster", "truth", "reference", "gl"}))
        ->capture_default_str();
    cmd->add_option("-o,--out", options->out_file, "Output image (.exr or .png)")->check(non_empty_path())->required();
    add_gl_device_option(*cmd, options->gl_device);
    add_scene_options(*cmd, options->scene);
    add_repeat_option(*cmd, options->repeat);
    cmd->callback([options, &exit_code] { exit_code = render(*options); });
}

} // namespace rt
