#include "app/threshold_options.h"

namespace rt {

void add_threshold_options(CLI::App& cmd, ThresholdOptions& o) {
    cmd.add_option("--fail", o.fail, "Fail (exit 2) when METRIC=VALUE is exceeded; METRIC or masks.NAME.METRIC")
        ->expected(1)
        ->take_all();
    cmd.add_option("--warn", o.warn, "Warn (exit 1) when METRIC=VALUE is exceeded; METRIC or masks.NAME.METRIC")
        ->expected(1)
        ->take_all();
    cmd.add_option("--failpercent", o.failpercent, "Fail when more than this percentage of pixels exceed --failthresh")
        ->check(CLI::Range(0.0, 100.0));
    cmd.add_flag("--allow-nonfinite", o.allow_nonfinite, "Do not fail on NaN or Inf pixels (they are still counted)");
}

std::vector<Threshold> thresholds_from(const ThresholdOptions& o, std::optional<double> default_failpercent) {
    std::vector<Threshold> out;
    if (!o.allow_nonfinite) out.push_back({"nonfinite", 0.0, Severity::fail});
    const std::optional<double> percent = o.failpercent ? o.failpercent : default_failpercent;
    if (percent) out.push_back({"percent_over", *percent, Severity::fail});
    for (const std::string& s : o.fail) out.push_back(parse_threshold(s, Severity::fail, "--fail"));
    for (const std::string& s : o.warn) out.push_back(parse_threshold(s, Severity::warn, "--warn"));
    return out;
}

} // namespace rt
