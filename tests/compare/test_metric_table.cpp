// The metric table (compare/metric_table.h) against what the code writes and what docs/metrics.md documents.
#include "compare/metric_table.h"
#include "compare/pair_metrics.h"
#include "compare/thresholds.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>

namespace {

rt::Image flat(float v) {
    rt::Image img(16, 16);
    for (auto& p : img.rgba) p = glm::vec4(v, v, v, 1.0f);
    return img;
}

// The numeric keys pair_metrics_json() writes with every family computed.
std::set<std::string> written_keys() {
    rt::Image a = flat(0.25f), b = flat(0.5f);
    rt::MetricOptions o;
    o.which = rt::parse_metric_set("all");
    rt::PairMaps maps = rt::compute_maps(a, b, a, b, o);
    const nlohmann::json j = rt::pair_metrics_json(rt::compute_metrics(a, b, o.threshold), maps, o);
    std::set<std::string> keys;
    for (const auto& [key, value] : j.items())
        if (!value.is_object()) keys.insert(key);  // max_at is a position, not a metric
    return keys;
}

} // namespace

TEST_CASE("the metric table has a row for every key a comparison writes, and no other", "[compare][metric_table]") {
    std::set<std::string> table;
    for (const rt::MetricInfo& m : rt::metric_table()) table.insert(m.key);
    std::set<std::string> written = written_keys();
    written.insert("alpha_max");  // compare's own, from the alpha channels (app/compare_inputs.cpp)
    CHECK(table == written);
}

TEST_CASE("threshold names and directions come from the table", "[compare][metric_table]") {
    CHECK(rt::threshold_metrics() == rt::metric_keys(&rt::MetricInfo::threshold));
    for (const char* counted : {"pixels", "threshold", "psnr_peak", "shift_radius"})
        CHECK(std::find(rt::threshold_metrics().begin(), rt::threshold_metrics().end(), counted) ==
              rt::threshold_metrics().end());
    const nlohmann::json m = {{"all", {{"ssim", 0.5}, {"psnr", 30.0}, {"rmse", 0.1}}}};
    CHECK(rt::evaluate_thresholds({{"ssim", 0.6, rt::Severity::fail}}, m).exit_code == 2);  // higher is better
    CHECK(rt::evaluate_thresholds({{"psnr", 29.0, rt::Severity::fail}}, m).exit_code == 0);
    CHECK(rt::evaluate_thresholds({{"rmse", 0.05, rt::Severity::fail}}, m).exit_code == 2);  // lower is better
    REQUIRE(rt::find_metric("flip_mean"));
    CHECK(rt::find_metric("flip_mean")->family == rt::MetricFamily::flip);
    CHECK(rt::find_metric("flip_meen") == nullptr);
}

TEST_CASE("docs/metrics.md documents every metric key", "[compare][metric_table][docs]") {
    std::ifstream in(std::string(RT_SOURCE_DIR) + "/docs/metrics.md");
    REQUIRE(in);
    std::stringstream text;
    text << in.rdbuf();
    for (const rt::MetricInfo& m : rt::metric_table()) {
        INFO(m.key);
        CHECK(text.str().find(std::string("`") + m.key + "`") != std::string::npos);
    }
}
