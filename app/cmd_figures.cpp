// `rastertruth figures [-o DIR] [--width W] [--height H]`: chapter 15's figures with a technique, each rendered
// from a shipped scene, as a gallery (app/figure_gallery.h). Exit 0; 4 when the folder cannot be written.
#include "app/commands.h"
#include "app/figure_gallery.h"

#include <fmt/format.h>

namespace rt {

void add_figures_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<GalleryOptions>();
    CLI::App* cmd = app.add_subcommand("figures", "Render chapter 15's figures (15.1 to 15.11) as a gallery: "
                                                  "index.html and one page per figure");
    cmd->add_option("-o,--out", options->out_dir, "Output folder")->capture_default_str();
    cmd->add_option("--width", options->width, "Image width of every figure")->check(CLI::Range(8, 4096))->capture_default_str();
    cmd->add_option("--height", options->height, "Image height of every figure")->check(CLI::Range(8, 4096))->capture_default_str();
    cmd->callback([options, &exit_code] {
        fmt::print("gallery: {}\n", write_gallery(*options));
        exit_code = 0;
    });
}

} // namespace rt
