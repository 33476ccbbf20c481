#include "app/threshold_options.h"

namespace rt {

void add_threshold_options(CLI::App& cmd, ThresholdOptions& o) {
    const char* help = "Fail (exit 2) when METRIC=VALUE is exceeded; METRIC, masks.NAME.METRIC or masks.NAME?.METRIC";
    cmd.add_option("--fail", o.fail, help)->expected(1)->take_all();
    cmd.add_option("--warn", o.warn, "Warn (exit 1) when METRIC=VALUE is exceeded; keys as --fail")
        ->expected(1)
        ->take_all();
    cmd.add_option("--failpercent", o.failpercent, "Fail when more than this percentage of pixels exceed --failthresh")
        ->check(CLI::Range(0.0, 100.0));
    cmd.add_flag("--allow-nonfinite", o.allow_nonfinite, "Do not fail on NaN or Inf pixels (they are still counted)");
}

namespace {

// The implicit pixel test stands aside for metric thresholds, unless --failthresh asks for it.
std::optional<double> pixel_test_percent(const ThresholdOptions& o, std::optional<double> implicit) {
    if (o.failpercent) return o.failpercent;
    const bool metric_thresholds = !o.fail.empty() || !o.warn.empty();
    return metric_thresholds && !o.failthresh_given ? std::nullopt : implicit;
}

} // namespace

std::vector<Threshold> thresholds_from(const ThresholdOptions& o, const std::vector<std::string>& masks,
                                       std::optional<double> implicit_failpercent) {
    std::vector<Threshold> out;
    if (!o.allow_nonfinite) out.push_back({"nonfinite", 0.0, Severity::fail});
    if (const auto percent = pixel_test_percent(o, implicit_failpercent))
        out.push_back({"percent_over", *percent, Severity::fail});
    for (const std::string& s : o.fail) out.push_back(parse_threshold(s, Severity::fail, "--fail", masks));
    for (const std::string& s : o.warn) out.push_back(parse_threshold(s, Severity::warn, "--warn", masks));
    return out;
}

} // namespace rt
