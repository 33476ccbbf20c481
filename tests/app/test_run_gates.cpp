// Gates that need no baseline in `run` (app/gates.h): attribution.* and total_error.* read this run's report;
// --fail / --warn split between them and the metric thresholds; a gate whose input the run will not have is exit 4
// before anything is rendered or written.
#include "app/gates.h"
#include "core/error.h"
#include "tests/app/run_command.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

using namespace rt;
using namespace rt::test;

namespace {

Gate fail_gate(const std::string& key, const std::string& value) { return parse_gate(key, value, Severity::fail, "--fail"); }

// A report with a total error over all pixels and one mask.
nlohmann::json report_with_total_error() {
    return {{"total_error",
             {{"all", {{"rmse", 0.25}, {"ssim", 0.75}}}, {"masks", {{"shadow", {{"rmse", 0.5}}}}}}}};
}

std::string fig15_11() { return source_dir("scenes/fig15_11_shadow_mapping.json") + " --set camera.width=48 --set camera.height=36"; }

} // namespace

TEST_CASE("total_error gates bound the raster's error against the supersampled reference", "[gates][reference]") {
    const nlohmann::json report = report_with_total_error();
    const GateInputs in{&report, nullptr, nullptr};
    GateResult r = evaluate_gate(fail_gate("total_error.rmse", "0.3"), in);
    CHECK(r.value == 0.25);
    CHECK(r.held);
    CHECK_FALSE(evaluate_gate(fail_gate("total_error.rmse", "0.2"), in).held);
    CHECK(evaluate_gate(fail_gate("total_error.masks.shadow.rmse", "0.5"), in).value == 0.5);  // at the limit holds
    CHECK(evaluate_gate(fail_gate("total_error.masks.shadow.rmse", "0.5"), in).held);
    // ssim: higher is better, so the limit is a floor.
    CHECK(evaluate_gate(fail_gate("total_error.ssim", "0.7"), in).held);
    CHECK_FALSE(evaluate_gate(fail_gate("total_error.ssim", "0.8"), in).held);
    CHECK_FALSE(needs_baseline(fail_gate("total_error.rmse", "1")));

    CHECK_THROWS_AS(fail_gate("total_error.rmse", "1.1x"), InputError);   // a value of this run, not a ratio
    CHECK_THROWS_AS(fail_gate("total_error.speed", "1"), InputError);     // no such metric
    CHECK_THROWS_AS(fail_gate("total_error.pixels", "1"), InputError);    // not a threshold metric
    CHECK_THROWS_AS(fail_gate("total_error.mask.shadow.rmse", "1"), InputError);
    CHECK_THROWS_WITH(evaluate_gate(fail_gate("total_error.masks.mirror.rmse", "1"), in), Catch::Contains("masks: shadow"));
    const nlohmann::json plain = {{"metrics", {{"all", {{"rmse", 0.1}}}}}};
    CHECK_THROWS_WITH(evaluate_gate(fail_gate("total_error.rmse", "1"), {&plain, nullptr, nullptr}),
                      Catch::Contains("--reference supersampled"));
}

TEST_CASE("split_gates keeps metric thresholds as text and parses the gates", "[gates]") {
    const GatesAndThresholds s = split_gates({"rmse=0.1", "attribution.shadow.alone.rmse<=0.2", "masks.shadow.max=1"},
                                             {"total_error.rmse=0.3", "ssim=0.9"});
    CHECK(s.fail == std::vector<std::string>{"rmse=0.1", "masks.shadow.max=1"});
    CHECK(s.warn == std::vector<std::string>{"ssim=0.9"});
    REQUIRE(s.gates.size() == 2);
    CHECK((s.gates[0].kind == GateKind::attribution && s.gates[0].limit == 0.2 && s.gates[0].severity == Severity::fail));
    CHECK((s.gates[1].kind == GateKind::total_error && s.gates[1].limit == 0.3 && s.gates[1].severity == Severity::warn));

    CHECK_NOTHROW(require_gate_sources(s.gates, GateSources{false, true, true}, "scene.json"));
    CHECK_THROWS_WITH(require_gate_sources(s.gates, GateSources{false, false, true}, "scene.json"),
                      Catch::Contains("--attribute"));
    CHECK_THROWS_WITH(require_gate_sources(s.gates, GateSources{false, true, false}, "scene.json"),
                      Catch::Contains("truth.samples_per_pixel"));
    CHECK_THROWS_WITH(require_gate_sources({fail_gate("baseline.truth.rmse", "1")}, GateSources{}, "scene.json"),
                      Catch::Contains("--baseline"));
}

TEST_CASE("run --fail on an attribution key fails above it, passes below, and needs --attribute",
          "[gates][attribution][run]") {
    std::filesystem::path dir = temp_dir("run-attribution-gate");
    const auto run = [&](const std::string& flags) {
        return run_rastertruth("run " + fig15_11() + " --repeat 1 -o " + (dir / "out").string() + " " + flags, dir);
    };
    CommandResult loose = run("--attribute --fail attribution.shadow.alone.rmse=1");
    INFO(loose.out << loose.err);
    REQUIRE(loose.exit_code == 0);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    const double alone = report["attribution"]["shadow"]["alone"]["all"]["rmse"].get<double>();
    REQUIRE(alone > 0.0);
    CHECK(report["check"]["gates"][0]["value"].get<double>() == alone);
    CHECK(report["check"]["verdict"] == "pass");

    char half[32];
    std::snprintf(half, sizeof half, "%.17g", alone / 2.0);
    CommandResult tight = run(std::string("--attribute --warn attribution.shadow.alone.rmse=") + half);
    INFO(tight.out << tight.err);
    CHECK(tight.exit_code == 1);
    CHECK(tight.out.find("EXCEEDED attribution.shadow.alone.rmse warn") != std::string::npos);
    CHECK(tight.out.find("WARNING") != std::string::npos);
    report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["check"]["exit_code"] == 1);
    CHECK(report["check"]["gates"][0]["held"] == false);

    // Without --attribute, or with a gate that needs a baseline: exit 4, and nothing is written.
    std::filesystem::remove_all(dir / "out");
    CommandResult without = run("--fail attribution.shadow.alone.rmse=1");
    CHECK(without.exit_code == 4);
    CHECK(without.err.find("run --attribute") != std::string::npos);
    CommandResult baseline = run("--fail baseline.truth.rmse=1");
    CHECK(baseline.exit_code == 4);
    CHECK(baseline.err.find("--baseline") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("run --fail on total_error reads the supersampled reference's error", "[gates][reference][run]") {
    std::filesystem::path dir = temp_dir("run-total-error-gate");
    const std::string out = (dir / "out").string();
    CommandResult r = run_rastertruth("run " + fig15_11() + " --set truth.samples_per_pixel=4 --repeat 1 -o " + out +
                                          " --fail total_error.rmse=1 --fail total_error.masks.shadow.rmse=1",
                                      dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    REQUIRE(report["check"]["gates"].size() == 2);
    CHECK(report["check"]["gates"][0]["value"] == report["total_error"]["all"]["rmse"]);
    CHECK(report["check"]["gates"][1]["value"] == report["total_error"]["masks"]["shadow"]["rmse"]);
    CHECK(report["total_error"]["all"]["rmse"].get<double>() > 0.0);

    std::filesystem::remove_all(dir / "out");
    CommandResult centre = run_rastertruth("run " + fig15_11() + " --repeat 1 -o " + out + " --fail total_error.rmse=1", dir);
    CHECK(centre.exit_code == 4);
    CHECK(centre.err.find("--reference supersampled") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
    std::filesystem::remove_all(dir);
}
