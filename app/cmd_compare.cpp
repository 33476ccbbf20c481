// `rastertruth compare REFERENCE TEST [--json FILE] [--map FILE]`: the metrics of any two images OpenImageIO
// reads, on their stored values (as idiff compares them). Exit 2 when a pixel differs by more than
// --threshold (idiff's -failthresh, default 1e-6), 3 when the sizes differ, 4 for a file error.
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/report_json.h"
#include "compare/error_image.h"
#include "compare/heatmap.h"
#include "compare/metrics.h"
#include "core/image_io.h"

#include <fmt/format.h>

namespace rt {

namespace {

struct CompareOptions {
    std::string reference;
    std::string test;
    std::string json_file;
    std::string map_file;
    float threshold = 1e-6f;
    float heatmap_max = 0.1f;
};

void print_metrics(const Metrics& m) {
    fmt::print("  Mean error = {:.6g}\n  RMS error = {:.6g}\n  Peak SNR = {:.6g}\n", m.mae, m.rmse, m.psnr);
    fmt::print("  Max error  = {:.6g} @ ({}, {}, {})\n", m.max, m.max_x, m.max_y, channel_name(m.max_channel));
    fmt::print("  {} pixels ({:.3g}%) over {:g}\n", m.pixels_over, m.percent_over, m.threshold);
    if (m.nonfinite > 0) fmt::print("  {} pixels with NaN or Inf\n", m.nonfinite);
}

int compare(const CompareOptions& o) {
    Image reference = read_image(o.reference, Decode::as_stored);
    Image test = read_image(o.test, Decode::as_stored);
    Metrics m = compute_metrics(reference, test, o.threshold);
    fmt::print("Comparing \"{}\" and \"{}\"\n", o.reference, o.test);
    print_metrics(m);
    if (!o.map_file.empty()) write_image(o.map_file, heatmap(error_image(reference, test), o.heatmap_max));
    if (!o.json_file.empty()) {
        nlohmann::json doc = {{"reference", o.reference}, {"test", o.test},
                              {"metrics", {{"all", to_json(m)}}}, {"reproducibility", reproducibility_json(0)}};
        write_file_atomic(o.json_file, doc.dump(2) + "\n");
    }
    bool pass = m.pixels_over == 0 && m.nonfinite == 0;
    fmt::print("{}\n", pass ? "PASS" : "FAILURE");
    return pass ? exit_code::pass : exit_code::failure;
}

} // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<CompareOptions>();
    CLI::App* cmd = app.add_subcommand("compare", "Compare two images (REFERENCE first), as idiff does");
    cmd->add_option("reference", options->reference, "Reference image")->required();
    cmd->add_option("test", options->test, "Test image")->required();
    cmd->add_option("--json", options->json_file, "Write the metrics as JSON (metrics.all)");
    cmd->add_option("--map", options->map_file, "Write the error heat map (.png or .exr)");
    cmd->add_option("--threshold,--failthresh", options->threshold,
                    "A pixel fails when any channel differs by more than this")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--heatmap-max", options->heatmap_max, "Error at the top of the heat map's fixed scale")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->callback([options, &exit_code] { exit_code = compare(*options); });
}

} // namespace rt
