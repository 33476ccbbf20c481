#include "app/metric_flags.h"

#include "core/error.h"

#include <fmt/format.h>

namespace rt {

void add_metric_flags(CLI::App& cmd, MetricFlags& f) {
    cmd.add_option("--metric", f.metric,
                   "Metrics to compute: default (basic,ssim,flip,shift), all (adds hdr,hdrflip), or a list of "
                   "basic,ssim,flip,shift,hdr,hdrflip")
        ->capture_default_str();
    cmd.add_option("--ppd", f.ppd, fmt::format("FLIP: pixels per degree, at most {:g} (default from the viewing "
                                               "set-up: 67.02)", max_flip_ppd))
        ->check(CLI::PositiveNumber)
        ->check(CLI::Range(0.0, double(max_flip_ppd)));
    cmd.add_option("--viewing-distance", f.distance_m, "FLIP: observer to monitor, metres")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd.add_option("--monitor-width", f.monitor_width_m, "FLIP: monitor width, metres")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd.add_option("--monitor-resolution", f.monitor_pixels, "FLIP: monitor pixels across")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd.add_option("--shift-radius", f.shift_radius, "Shift-tolerant error: search radius, pixels")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
}

MetricOptions metric_options(const MetricFlags& f) {
    MetricOptions o;
    o.which = parse_metric_set(f.metric);
    o.ppd = f.ppd ? *f.ppd : flip_ppd(f.distance_m, f.monitor_pixels, f.monitor_width_m);
    if (!(o.ppd <= max_flip_ppd))
        throw InputError("", "--viewing-distance", fmt::format("the viewing set-up gives {:g} pixels per degree, more "
                                                               "than FLIP's limit of {:g} (--ppd)", o.ppd, max_flip_ppd));
    o.shift_radius = f.shift_radius;
    return o;
}

void print_verdict(const Verdict& v, std::FILE* out) { print_verdict(v, "", v.exit_code, out); }

void print_verdict(const Verdict& v, const std::string& gate_lines, int exit_code, std::FILE* out) {
    for (const ThresholdResult& r : v.results) {
        const char* kind = r.held ? "ok  " : r.threshold.severity == Severity::fail ? "FAIL" : "WARN";
        const std::string key = threshold_key(r.threshold);
        if (!r.present) fmt::print(out, "  {} {} (absent, optional)\n", kind, key);
        else fmt::print(out, "  {} {} = {:.6g} (limit {:g})\n", kind, key, r.value, r.threshold.limit);
    }
    fmt::print(out, "{}{}\n", gate_lines, exit_code == 0 ? "PASS" : exit_code == 1 ? "WARNING" : "FAILURE");
}

} // namespace rt
