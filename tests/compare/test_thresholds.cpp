// Thresholds: parsing, direction (ssim and psnr higher is better), masks, exit codes.
#include "compare/thresholds.h"
#include "core/error.h"

#include <catch2/catch.hpp>

namespace {

nlohmann::json sample_metrics() {
    return {{"all", {{"rmse", 0.03}, {"ssim", 0.95}, {"psnr", nullptr}, {"nonfinite", 0}}},
            {"masks", {{"shadow", {{"rmse", 0.05}}}}}};
}

} // namespace

TEST_CASE("thresholds parse metric, mask and value", "[compare][thresholds]") {
    const rt::Threshold t = rt::parse_threshold("masks.shadow.rmse=0.02", rt::Severity::fail);
    CHECK(t.metric == "masks.shadow.rmse");
    CHECK(t.limit == 0.02);
    CHECK_THROWS_AS(rt::parse_threshold("rmse", rt::Severity::fail), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("rmsee=1", rt::Severity::fail), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("rmse=abc", rt::Severity::fail), rt::InputError);
    CHECK_THROWS_AS(rt::parse_threshold("masks.rmse=1", rt::Severity::fail), rt::InputError);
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
    CHECK(code({{"masks.mirror.rmse", 0.0, Severity::fail}}) == 0);  // absent mask: holds
}

TEST_CASE("the verdict JSON names each threshold and whether it held", "[compare][thresholds]") {
    const rt::Verdict v = rt::evaluate_thresholds({{"masks.shadow.rmse", 0.02, rt::Severity::fail},
                                                   {"masks.mirror.rmse", 0.0, rt::Severity::warn}},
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
