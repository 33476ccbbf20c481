// Thresholds: parsing, direction (ssim and psnr higher is better), masks, exit codes.
#include "compare/thresholds.h"
#include "core/error.h"

#include <catch2/catch.hpp>

namespace {

nlohmann::json sample_metrics() {
    return {{"all", {{"rmse", 0.03}, {"ssim", 0.95}, {"psnr", nullptr}, {"nonfinite", 0}}},
            {"masks", {{"shadow", {{"rmse", 0.05}}}}}};
}

const std::vector<std::string>& masks() {
    static const std::vector<std::string> names = {"shadow", "shadow_boundary", "mirror"};
    return names;
}

} // namespace

TEST_CASE("thresholds parse metric, mask and value", "[compare][thresholds]") {
    const rt::Threshold t = rt::parse_threshold("masks.shadow.rmse=0.02", rt::Severity::fail, "--fail", masks());
    CHECK(t.metric == "masks.shadow.rmse");
    CHECK(t.limit == 0.02);
    CHECK_THROWS_AS(rt::parse_threshold("rmse", rt::Severity::fail), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("rmsee=1", rt::Severity::fail), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("rmse=abc", rt::Severity::fail), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("masks.rmse=1", rt::Severity::fail, "--fail", masks()), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("rmse=inf", rt::Severity::fail), rt::InputError);
}

TEST_CASE("thresholds give idiff's exit codes", "[compare][thresholds]") {
    using rt::Severity;
    const nlohmann::json m = sample_metrics();
    auto code = [&](std::vector<rt::Threshold> t) { return rt::evaluate_thresholds(t, m).exit_code; };
    CHECK(code({}) == 0);
    CHECK(code({{"rmse", 0.05, Severity::fail}}) == 0);
    CHECK(code({{"rmse", 0.02, Severity::warn}}) == 1);
    CHECK(code({{"rmse", 0.02, Severity::warn}, {"masks.shadow.rmse", 0.04, Severity::fail}}) == 2);
    CHECK(code({{"ssim", 0.9, Severity::fail}}) == 0);   // higher is better
    CHECK(code({{"ssim", 0.99, Severity::fail}}) == 2);
    CHECK(code({{"psnr", 40.0, Severity::fail}}) == 0);  // null psnr is +inf: identical images
    CHECK(code({{"masks.mirror.rmse", 0.0, Severity::fail, true}}) == 0);  // absent optional mask: holds
}

TEST_CASE("the verdict JSON names each threshold and whether it held", "[compare][thresholds]") {
    const rt::Verdict v = rt::evaluate_thresholds({{"masks.shadow.rmse", 0.02, rt::Severity::fail},
                                                   {"masks.mirror.rmse", 0.0, rt::Severity::warn, true}},
                                                  sample_metrics());
    const nlohmann::json j = rt::to_json(v);
    CHECK(j["verdict"] == "failure");
    CHECK(j["exit_code"] == 2);
    CHECK(j["thresholds"][0]["metric"] == "masks.shadow.rmse");
    CHECK(j["thresholds"][0]["kind"] == "fail");
    CHECK(j["thresholds"][0]["value"] == 0.05);
    CHECK(j["thresholds"][0]["held"] == false);
    CHECK(j["thresholds"][1]["present"] == false);
    CHECK(j["thresholds"][1]["held"] == true);
}

TEST_CASE("a threshold on an unknown mask or metric is refused, naming the valid names", "[compare][thresholds]") {
    using Catch::Contains;
    CHECK_THROWS_WITH(rt::parse_threshold("masks.shadw_boundary.rmse=0.1", rt::Severity::fail, "--fail", masks()),
                      Contains("shadw_boundary") && Contains("shadow, shadow_boundary, mirror"));
    CHECK_THROWS_WITH(rt::parse_threshold("rmsee=1", rt::Severity::fail), Contains("rmsee") && Contains("mae, rmse, psnr"));
    CHECK_THROWS_WITH(rt::parse_threshold("masks.shadow.rmse=1", rt::Severity::fail), Contains("no masks"));
    CHECK_THROWS_AS(rt::parse_threshold("masks.shadow??.rmse=1", rt::Severity::fail, "--fail", masks()), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("rmse?=1", rt::Severity::fail), rt::InputError);
}

TEST_CASE("masks.NAME?.METRIC is optional: it holds where the mask is absent, and is checked where present",
          "[compare][thresholds]") {
    const rt::Threshold t = rt::parse_threshold("masks.mirror?.rmse=0.01", rt::Severity::fail, "--fail", masks());
    CHECK(t.optional);
    CHECK(t.metric == "masks.mirror.rmse");
    CHECK(rt::threshold_key(t) == "masks.mirror?.rmse");
    const rt::Verdict absent = rt::evaluate_thresholds({t}, sample_metrics());
    CHECK(absent.exit_code == 0);
    CHECK_FALSE(absent.results[0].present);
    CHECK(rt::to_json(absent)["thresholds"][0]["metric"] == "masks.mirror?.rmse");
    const rt::Threshold s = rt::parse_threshold("masks.shadow?.rmse=0.01", rt::Severity::fail, "--fail", masks());
    CHECK(rt::evaluate_thresholds({s}, sample_metrics()).exit_code == 2);  // present: 0.05 > 0.01
}

TEST_CASE("a threshold that would check nothing is an InputError naming the key", "[compare][thresholds]") {
    using Catch::Contains;
    const nlohmann::json m = sample_metrics();
    // A required mask the comparison lacks: names the masks it has and the optional syntax.
    CHECK_THROWS_WITH(rt::evaluate_thresholds({{"masks.mirror.rmse", 0.1, rt::Severity::fail}}, m),
                      Contains("masks.mirror.rmse") && Contains("its masks: shadow") && Contains("masks.mirror?.rmse"));
    // A metric that was not computed (--metric left it out): names what was.
    CHECK_THROWS_WITH(rt::evaluate_thresholds({{"flip_mean", 0.1, rt::Severity::fail}}, m),
                      Contains("flip_mean") && Contains("computed: rmse, psnr, nonfinite, ssim"));
    // No pixel counted (a mask that selects none).
    const nlohmann::json empty = {{"all", {{"rmse", 0.0}, {"pixels", 0}}}, {"masks", nlohmann::json::object()}};
    CHECK_THROWS_WITH(rt::evaluate_thresholds({{"rmse", 0.1, rt::Severity::fail}}, empty), Contains("no pixel"));
    const nlohmann::json empty_mask = {{"all", {{"rmse", 0.0}, {"pixels", 4}}}, {"masks", {{"shadow", {{"rmse", 0.0}, {"pixels", 0}}}}}};
    CHECK_THROWS_WITH(rt::evaluate_thresholds({{"masks.shadow.rmse", 0.1, rt::Severity::fail}}, empty_mask),
                      Contains("covers no pixel"));
    CHECK(rt::evaluate_thresholds({{"masks.shadow.rmse", 0.1, rt::Severity::fail, true}}, empty_mask).exit_code == 0);
}

TEST_CASE("a null SSIM (nothing counted) fails its threshold, a null PSNR is +inf", "[compare][thresholds]") {
    const nlohmann::json m = {{"all", {{"ssim", nullptr}, {"psnr", nullptr}, {"psnr_peak1", nullptr}}}};
    CHECK(rt::evaluate_thresholds({{"ssim", 0.0, rt::Severity::fail}}, m).exit_code == 2);
    CHECK(rt::evaluate_thresholds({{"psnr", 99.0, rt::Severity::fail}}, m).exit_code == 0);
    CHECK(rt::evaluate_thresholds({{"psnr_peak1", 99.0, rt::Severity::fail}}, m).exit_code == 0);
}
