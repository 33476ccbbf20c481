// `rastertruth render SCENE --renderer raster|truth -o FILE`: one renderer's image, .exr (linear, with AOVs)
// or .png (sRGB).
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/progress.h"
#include "app/scene_options.h"
#include "app/threads.h"
#include "core/effect_plan.h"
#include "core/image_io.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <fmt/format.h>

namespace rt {

namespace {

struct RenderOptions {
    SceneOptions scene;
    std::string renderer = "raster";
    std::string out_file;
};

int render(const RenderOptions& o) {
    ThreadLimit limit(o.scene.threads);
    Scene scene = load_scene_from_options(o.scene);
    EffectPlan plan = plan_effects(scene);
    RenderResult result;
    {
        ProgressLine progress;
        progress.stage(o.renderer);
        result = o.renderer == "truth" ? render_truth(scene, plan) : render_raster(scene, plan);
    }
    write_image(o.out_file, result.image);
    fmt::print("{}: {} ({} x {}) in {:.1f} ms\n", o.renderer, o.out_file, scene.camera.width, scene.camera.height,
               result.total_ms);
    return exit_code::pass;
}

} // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand("render", "Render SCENE with one renderer into an image file");
    cmd->add_option("scene", options->scene.scene, "Scene file (JSON or glTF) or built-in scene name")->required();
    cmd->add_option("--renderer", options->renderer, "Which renderer")
        ->check(CLI::IsMember({"raster", "truth"}))
        ->capture_default_str();
    cmd->add_option("-o,--out", options->out_file, "Output image (.exr or .png)")->check(non_empty_path())->required();
    add_scene_options(*cmd, options->scene);
    cmd->callback([options, &exit_code] { exit_code = render(*options); });
}

} // namespace rt
