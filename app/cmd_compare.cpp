// `rastertruth compare REFERENCE TEST [--json FILE|-] [--map FILE] [--diff FILE [--diff-scale S]] [--csv FILE]
// [--mask FILE [--mask-channel C]] [--channels LIST[:LIST]] [--ignore-alpha] [--metric LIST] [--fail M=V]...
// [--warn M=V]... [--failpercent P] [--warnpercent P] [--hardfail T] [--failthresh T]`: the metrics of any two
// images OpenImageIO reads (idiff's flags and ours side by side: docs/metrics.md, "idiff's flags"). Basic metrics on the stored values (as
// idiff compares them); SSIM and LDR-FLIP on the display-encoded values (8-bit files as stored, float files
// clamped and sRGB-encoded). Exit codes are idiff's: 2 when a pixel is NaN / Inf, alpha differs by more than
// --failthresh (unless --ignore-alpha), a --fail threshold is exceeded, or the implicit pixel test fails: more
// than --failpercent (default 0) % of pixels differ by more than --failthresh (default 1e-6); that test is off
// when --fail / --warn are given without --failthresh or --failpercent. 1 for a --warn; 3 size mismatch; 4 input
// error (a file, a channel that does not match, a threshold on a metric that was not computed).
// `--json -` writes the JSON to stdout, and the text that is otherwise on stdout to stderr.
#include "app/commands.h"
#include "app/compare_inputs.h"
#include "app/exit_codes.h"
#include "app/metric_flags.h"
#include "app/report_json.h"
#include "app/threshold_options.h"
#include "compare/error_image.h"
#include "compare/flip.h"
#include "compare/heatmap.h"
#include "compare/metrics.h"
#include "compare/ssim.h"
#include "core/image_io.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <optional>

namespace rt {

namespace {

struct CompareOptions {
    std::string reference;
    std::string test;
    std::string json_file;
    std::string map_file;
    std::string diff_file;    // --diff: |reference - test| as float RGB, idiff -o -abs
    float diff_scale = 1.0f;  // --diff-scale: the difference multiplied by this, idiff -scale
    std::string flip_map_file;
    std::string ssim_map_file;
    std::string csv_file;
    std::string mask_file;
    std::string mask_channel;
    std::string channels;  // "": R,G,B (or grey) of each file, see compare_inputs.h
    bool ignore_alpha = false;
    float threshold = 1e-6f;
    std::optional<double> hardfail;     // --hardfail T: fail when any pixel's error exceeds T (idiff -hardfail)
    std::optional<double> warnpercent;  // --warnpercent P: warn when over P % of pixels exceed --failthresh
    float heatmap_max = 0.1f;
    HeatmapScale heatmap_scale = HeatmapScale::linear;
    MetricFlags metrics;
    ThresholdOptions thresholds;
};

// The HDR-aware metrics that were computed (docs/metrics.md, HDR-aware metrics).
void print_hdr_metrics(std::FILE* out, const nlohmann::json& j) {
    if (j.contains("relmse"))
        fmt::print(out, "  Relative MSE = {:.6g}, log RMSE = {:.6g}, SSIM (Reinhard tone-mapped) = {}\n",
                   j["relmse"].get<double>(), j["log_rmse"].get<double>(),
                   j["ssim_tonemapped"].is_null() ? std::string("null") : fmt::format("{:.6f}", j["ssim_tonemapped"].get<double>()));
    if (j.contains("hdrflip_mean"))
        fmt::print(out, "  HDR-FLIP mean = {:.6f}, max = {:.6f}, {} exposures from {:.4f} to {:.4f}\n",
                   j["hdrflip_mean"].get<double>(), j["hdrflip_max"].get<double>(), j["hdrflip_exposures"].get<int>(),
                   j["hdrflip_start_exposure"].get<double>(), j["hdrflip_stop_exposure"].get<double>());
}

void print_metrics(std::FILE* out, const Metrics& m, const nlohmann::json& j) {
    fmt::print(out, "  Mean error = {:.6g}\n  RMS error = {:.6g}\n  Peak SNR = {:.6g}\n", m.mae, m.rmse, m.psnr);
    fmt::print(out, "  Max error  = {:.6g} @ ({}, {}, {})\n", m.max, m.max_x, m.max_y, channel_name(m.max_channel));
    fmt::print(out, "  {} pixels ({:.3g}%) over {:g}\n", m.pixels_over, m.percent_over, m.threshold);
    if (m.nonfinite > 0) fmt::print(out, "  {} pixels with NaN or Inf\n", m.nonfinite);
    if (j.contains("ssim") && j["ssim"].is_null()) fmt::print(out, "  SSIM = null (no pixel counted)\n");
    else if (j.contains("ssim")) fmt::print(out, "  SSIM = {:.6f}\n", j["ssim"].get<double>());
    if (j.contains("flip_mean"))
        fmt::print(out, "  FLIP mean = {:.6f}, weighted median = {:.6f}, quartiles {:.6f} / {:.6f}, max = {:.6f}\n",
                   j["flip_mean"].get<double>(), j["flip_weighted_median"].get<double>(), j["flip_q1"].get<double>(),
                   j["flip_q3"].get<double>(), j["flip_max"].get<double>());
    print_hdr_metrics(out, j);
}

// |reference - test| times --diff-scale, RGB as float, alpha 1.
Image scaled_difference(const ComparePair& p, float scale) {
    Image d = error_image(p.reference, p.test);
    for (glm::vec4& px : d.rgba) px = glm::vec4(glm::vec3(px) * scale, 1.0f);
    return d;
}

void write_maps(const CompareOptions& o, const ComparePair& p, const PairMaps& maps) {
    if (!o.diff_file.empty()) write_image(o.diff_file, scaled_difference(p, o.diff_scale));
    if (!o.map_file.empty()) write_image(o.map_file, heatmap(error_image(p.reference, p.test), o.heatmap_max, "inferno", o.heatmap_scale));
    if (!o.flip_map_file.empty() && !maps.flip.empty())
        write_image(o.flip_map_file, flip_magma(maps.flip, maps.width, maps.height));
    if (!o.ssim_map_file.empty() && !maps.ssim.empty())
        write_image(o.ssim_map_file, ssim_image(maps.ssim, maps.width, maps.height));
}

// The flags' thresholds, then alpha_max <= --failthresh (fail) unless --ignore-alpha, then idiff's
// -hardfail (max, fail) and -warnpercent (percent_over, warn).
std::vector<Threshold> compare_thresholds(const CompareOptions& o) {
    std::vector<Threshold> t = thresholds_from(o.thresholds, {}, 0.0);
    if (!o.ignore_alpha) t.push_back({"alpha_max", double(o.threshold), Severity::fail});
    if (o.hardfail) t.push_back({"max", *o.hardfail, Severity::fail});
    if (o.warnpercent) t.push_back({"percent_over", *o.warnpercent, Severity::warn});
    return t;
}

void print_channels(std::FILE* out, const ComparePair& p) {
    fmt::print(out, "  Channels: {} vs {}\n", fmt::join(p.reference_channels, ","), fmt::join(p.test_channels, ","));
    if (!p.unmatched.empty()) fmt::print(out, "  Not compared: {}\n", fmt::join(p.unmatched, ", "));
}

int compare(const CompareOptions& o) {
    const std::vector<Threshold> thresholds = compare_thresholds(o);
    MetricOptions mo = metric_options(o.metrics);
    mo.threshold = o.threshold;
    const ComparePair p = load_compare_pair({o.reference, o.test, o.channels, o.mask_file, o.mask_channel});
    const float* mask = p.mask.empty() ? nullptr : p.mask.data();
    const Metrics m = compute_metrics(p.reference, p.test, o.threshold, mask);
    const PairMaps maps = compute_maps(p.reference, p.test, p.reference_display, p.test_display, mo);
    nlohmann::json all = pair_metrics_json(m, maps, mo, mask);
    all["alpha_max"] = alpha_max(p);
    const Verdict verdict = evaluate_thresholds(thresholds, {{"all", all}, {"masks", nlohmann::json::object()}});
    const bool json_to_stdout = o.json_file == "-";
    std::FILE* text = json_to_stdout ? stderr : stdout;
    fmt::print(text, "Comparing \"{}\" and \"{}\"\n", o.reference, o.test);
    print_channels(text, p);
    print_metrics(text, m, all);
    write_maps(o, p, maps);
    if (!o.json_file.empty()) {
        nlohmann::json doc = {{"reference", o.reference}, {"test", o.test}, {"mask", o.mask_file},
                              {"channels", {{"reference", p.reference_channels}, {"test", p.test_channels}}}, {"flip_ppd", mo.ppd}, {"metrics", {{"all", all}}},
                              {"check", to_json(verdict)}, {"reproducibility", reproducibility_json(0)}};
        if (json_to_stdout) fmt::print("{}\n", doc.dump(2));
        else write_file_atomic(o.json_file, doc.dump(2) + "\n");
    }
    if (!o.csv_file.empty()) append_csv_row(o.csv_file, o.reference, o.test, o.mask_file, all, verdict);
    print_verdict(verdict, text);
    return verdict.exit_code;
}

} // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<CompareOptions>();
    CLI::App* cmd = app.add_subcommand("compare", "Compare two images (REFERENCE first), as idiff does");
    cmd->add_option("reference", options->reference, "Reference image")->required();
    cmd->add_option("test", options->test, "Test image")->required();
    cmd->add_option("--json", options->json_file, "Write the metrics as JSON (metrics.all, check); - for stdout");
    cmd->add_option("--map", options->map_file, "Write the error heat map (.png or .exr)");
    cmd->add_option("--diff", options->diff_file, "Write |reference - test| as float RGB (.exr), as idiff -o -abs");
    cmd->add_option("--diff-scale", options->diff_scale, "Multiply the --diff image by this, as idiff -scale")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--hardfail", options->hardfail, "Fail when any pixel's error exceeds this, as idiff -hardfail")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--warnpercent", options->warnpercent,
                    "Warn when more than this percentage of pixels exceed --failthresh, as idiff -warnpercent")
        ->check(CLI::Range(0.0, 100.0));
    cmd->add_option("--flip-map", options->flip_map_file, "Write FLIP's magma error map (.png or .exr)");
    cmd->add_option("--ssim-map", options->ssim_map_file, "Write the SSIM map as grey 1 - SSIM (.png or .exr)");
    cmd->add_option("--csv", options->csv_file, "Append one row of metrics to this CSV file (header once)");
    cmd->add_option("--mask", options->mask_file, "Compare only pixels whose mask image's value is > 0.5");
    cmd->add_option("--mask-channel", options->mask_channel,
                    "The mask image's channel (default: its only channel, or R), e.g. shadow_boundary.mask");
    cmd->add_option("--channels", options->channels,
                    "Channels to compare: 3 (or 1, as grey) in both files, e.g. diffuse.R,diffuse.G,diffuse.B, or "
                    "REF_LIST:TEST_LIST (default: R,G,B, or a grey file's channel)");
    cmd->add_flag("--ignore-alpha", options->ignore_alpha, "Do not fail when the alpha channels differ");
    CLI::Option* failthresh =
        cmd->add_option("--threshold,--failthresh", options->threshold,
                        "A pixel counts as over when any channel differs by more than this")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
    cmd->add_option("--heatmap-max", options->heatmap_max, "Error at the top of the heat map's fixed scale")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    add_heatmap_scale_option(*cmd, options->heatmap_scale);
    add_metric_flags(*cmd, options->metrics);
    add_threshold_options(*cmd, options->thresholds);
    cmd->callback([options, failthresh, &exit_code] {
        options->thresholds.failthresh_given = failthresh->count() > 0;
        exit_code = compare(*options);
    });
}

} // namespace rt
