// check for CI systems (docs/ci.md): golden baselines, speed gates, --case, and JUnit that dashboards show.
#include "tests/app/run_command.h"

#include "app/gates.h"
#include "app/junit.h"
#include "core/error.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

namespace fs = std::filesystem;
using nlohmann::json;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

// A one-case suite on fig15_1 at 32 x 32 with the given extra "fail" entries (JSON object members).
fs::path write_suite(const fs::path& dir, const std::string& fail) {
    std::ofstream(dir / "suite.json") << R"({"suite": "gates", "cases": [{"name": "tex", "scene": "fig15_1_basic_texturing",
      "set": ["camera.width=32", "camera.height=32"], "fail": {"rmse": 1.0)" << fail << "}}]}";
    return dir / "suite.json";
}

// Scales every time of one time_stats entry ({median, min, max, q1, q3, cold, samples}) by `factor`.
void scale_times(json& stats, double factor) {
    for (const char* k : {"median", "min", "max", "q1", "q3", "cold"}) stats[k] = stats[k].get<double>() * factor;
    for (auto& s : stats["samples"]) s = s.get<double>() * factor;
}

json time_stats(double q1, double median, double q3) {
    return {{"q1", q1}, {"median", median}, {"q3", q3}};
}

json report_with_total(double q1, double median, double q3) {
    return {{"renderers", {{"raster", {{"time_stats", {{"total", time_stats(q1, median, q3)},
                                                      {"passes", {{"main", time_stats(q1, median, q3)}}}}}}}}},
            {"metrics", {{"all", {{"rmse", 0.01}, {"ssim", 0.9}}}, {"masks", json::object()}}}};
}

} // namespace

TEST_CASE("gates: parsing takes ratios and values where each belongs and names the valid shapes", "[app][ci]") {
    const rt::Gate t = rt::parse_gate("time.raster.total", "1.3x", rt::Severity::fail, "--fail");
    CHECK(t.kind == rt::GateKind::time_ratio);
    CHECK(t.first == "raster");
    CHECK(t.rest == "total");
    CHECK(t.limit == 1.3);
    CHECK(rt::parse_gate("time.truth.primary_rays", "250", rt::Severity::warn, "--warn").kind == rt::GateKind::time_limit);
    CHECK(rt::parse_gate("baseline.metrics.masks.shadow.rmse", "1.05x", rt::Severity::fail, "k").rest ==
          "masks.shadow.rmse");
    CHECK(rt::parse_gate("baseline.truth.rmse", "1e-4", rt::Severity::fail, "k").kind == rt::GateKind::baseline_image);
    CHECK_THROWS_AS(rt::parse_gate("baseline.truth.rmse", "1.1x", rt::Severity::fail, "k"), rt::InputError);
    CHECK_THROWS_AS(rt::parse_gate("baseline.metrics.rmse", "0.01", rt::Severity::fail, "k"), rt::InputError);
    CHECK_THROWS_AS(rt::parse_gate("baseline.truth.ssim", "0.9", rt::Severity::fail, "k"), rt::InputError);  // not basic
    CHECK_THROWS_AS(rt::parse_gate("time.raster", "1.3x", rt::Severity::fail, "k"), rt::InputError);
    CHECK_THROWS_AS(rt::parse_gate("time.raster.total", "-1", rt::Severity::fail, "k"), rt::InputError);
    CHECK_THROWS_AS(rt::parse_gate("time.raster.total", "fast", rt::Severity::fail, "k"), rt::InputError);
    CHECK(rt::split_threshold_text("time.raster.total<=1.3x", "--fail") ==
          std::pair<std::string, std::string>("time.raster.total", "1.3x"));
    CHECK(rt::split_threshold_text("rmse=0.1", "--fail") == std::pair<std::string, std::string>("rmse", "0.1"));
}

TEST_CASE("gates: a time ratio fails only when this run's spread lies wholly above the baseline's", "[app][ci]") {
    const rt::Gate g = rt::parse_gate("time.raster.total", "1.3x", rt::Severity::fail, "--fail");
    const json base = report_with_total(9.0, 10.0, 11.0);
    // Twice as slow, tight spread: q1 19 > 1.3 x 11 = 14.3.
    json now = report_with_total(19.0, 20.0, 21.0);
    rt::GateResult r = rt::evaluate_gate(g, {&now, &base, nullptr});
    CHECK_FALSE(r.held);
    CHECK(r.value == Approx(2.0));
    // A median 1.4x the baseline's whose q1 (14.0) lies inside 1.3 x the baseline's q3 (14.3): noise, holds.
    now = report_with_total(14.0, 14.0, 30.0);
    r = rt::evaluate_gate(g, {&now, &base, nullptr});
    CHECK(r.held);
    CHECK(r.value == Approx(1.4));
    // An absolute limit reads the median, in ms, and needs no baseline.
    const rt::Gate ms = rt::parse_gate("time.raster.main", "13.5", rt::Severity::fail, "--fail");
    CHECK(rt::evaluate_gate(ms, {&now, nullptr, nullptr}).held == false);
    CHECK(rt::evaluate_gate(ms, {&base, nullptr, nullptr}).held);
    // Names that are not in the report are input errors, never a pass.
    CHECK_THROWS_AS(rt::evaluate_gate(rt::parse_gate("time.raster.shadow", "1", rt::Severity::fail, "k"),
                                      {&now, nullptr, nullptr}), rt::InputError);
    CHECK_THROWS_AS(rt::evaluate_gate(rt::parse_gate("time.gl.total", "1", rt::Severity::fail, "k"),
                                      {&now, nullptr, nullptr}), rt::InputError);
    CHECK_THROWS_AS(rt::evaluate_gate(g, {&now, nullptr, nullptr}), rt::InputError);  // a ratio without a baseline
}

TEST_CASE("gates: a baseline metric ratio bounds lower-is-better from above and ssim from below", "[app][ci]") {
    const json base = report_with_total(1, 1, 1);
    json now = base;
    now["metrics"]["all"]["rmse"] = 0.0106;  // 1.06x
    now["metrics"]["all"]["ssim"] = 0.86;    // 0.9 / 0.86 = 1.047
    const auto gate = [](const char* key) { return rt::parse_gate(key, "1.05x", rt::Severity::fail, "--fail"); };
    CHECK_FALSE(rt::evaluate_gate(gate("baseline.metrics.rmse"), {&now, &base, nullptr}).held);
    CHECK(rt::evaluate_gate(gate("baseline.metrics.ssim"), {&now, &base, nullptr}).held);
    now["metrics"]["all"]["ssim"] = 0.85;  // 0.9 / 0.85 = 1.059
    CHECK_FALSE(rt::evaluate_gate(gate("baseline.metrics.ssim"), {&now, &base, nullptr}).held);
    CHECK_THROWS_AS(rt::evaluate_gate(gate("baseline.metrics.masks.shadow.rmse"), {&now, &base, nullptr}),
                    rt::InputError);
}

TEST_CASE("check --baseline catches a change that moves both renderers alike, which the metrics cannot", "[app][ci]") {
    const fs::path dir = temp_dir("baseline-moves");
    const fs::path suite = write_suite(dir, R"(, "baseline.truth.rmse": 1e-6, "baseline.raster.rmse": 1e-6)");
    const std::string base = " --repeat 1 --baseline " + (dir / "base").string();
    auto written = run_rastertruth("check " + suite.string() + base + " --update-baseline", dir);
    INFO(written.out << written.err);
    REQUIRE(written.exit_code == 0);
    CHECK(fs::exists(dir / "base" / "tex" / "raster.exr"));
    CHECK(fs::exists(dir / "base" / "tex" / "truth.exr"));
    CHECK(fs::exists(dir / "base" / "tex" / "report.json"));
    auto same = run_rastertruth("check " + suite.string() + base + " -o " + (dir / "out").string(), dir);
    INFO(same.out << same.err);
    CHECK(same.exit_code == 0);
    const json report = json::parse(slurp(dir / "out" / "tex" / "report.json"));
    CHECK(report["baseline"]["images"]["truth"]["rmse"] == 0.0);
    CHECK(report["check"]["gates"].size() == 2);
    // Twice the checks on the texture: both renderers change alike, the raster-vs-truth RMSE stays under 1.0,
    // and only the baseline sees it.
    auto moved = run_rastertruth("check " + suite.string() + base + " --set textures.0.checks=16", dir);
    INFO(moved.out << moved.err);
    CHECK(moved.exit_code == 2);
    CHECK(moved.out.find("EXCEEDED baseline.truth.rmse") != std::string::npos);
    CHECK(moved.out.find("EXCEEDED baseline.raster.rmse") != std::string::npos);
    fs::create_directories(dir / "plain");
    const fs::path metrics_only = write_suite(dir / "plain", "");
    auto plain = run_rastertruth("check " + metrics_only.string() + " --repeat 1 --set textures.0.checks=16", dir);
    CHECK(plain.exit_code == 0);  // the same change without a baseline passes: what baselines are for
}

// End to end with the real timer: a 3x slowdown, since the same sub-millisecond case varies by about 1.5x from one
// check to the next on a loaded machine (the 2x case with its spread is the unit test above).
TEST_CASE("check --baseline with a time gate catches a slowdown", "[app][ci]") {
    const fs::path dir = temp_dir("baseline-speed");
    const fs::path suite = write_suite(dir, R"(, "time.raster.total": "1.3x", "time.truth.total": "1.3x")");
    const std::string base = " --repeat 5 --baseline " + (dir / "base").string();
    REQUIRE(run_rastertruth("check " + suite.string() + base + " --update-baseline", dir).exit_code == 0);
    // The baseline's raster made three times as fast is this run made three times as slow against it.
    const fs::path report = dir / "base" / "tex" / "report.json";
    json b = json::parse(slurp(report));
    scale_times(b["renderers"]["raster"]["time_stats"]["total"], 1.0 / 3.0);
    std::ofstream(report) << b.dump();
    auto r = run_rastertruth("check " + suite.string() + base + " --junit " + (dir / "j.xml").string(), dir);
    INFO(r.out << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.find("EXCEEDED time.raster.total fail 1.3x") != std::string::npos);
    CHECK(slurp(dir / "j.xml").find("<failure message=\"") != std::string::npos);
}

TEST_CASE("check: a baseline gate without --baseline, or a missing baseline, is an input error", "[app][ci]") {
    const fs::path dir = temp_dir("baseline-missing");
    const fs::path suite = write_suite(dir, R"(, "baseline.metrics.rmse": "1.05x")");
    auto none = run_rastertruth("check " + suite.string(), dir);
    CHECK(none.exit_code == 4);
    CHECK(none.err.find("baseline.metrics.rmse") != std::string::npos);
    CHECK(none.err.find("--baseline") != std::string::npos);
    auto missing = run_rastertruth("check " + suite.string() + " --repeat 1 --baseline " + (dir / "nothing").string(), dir);
    CHECK(missing.exit_code == 4);
    CHECK(missing.out.find("--update-baseline") != std::string::npos);
    auto bad = run_rastertruth("check " + suite.string() + " --fail 'time.raster.total<=fast'", dir);
    CHECK(bad.exit_code == 4);
    CHECK(bad.err.find("--fail") != std::string::npos);
    auto update_alone = run_rastertruth("check " + suite.string() + " --update-baseline", dir);
    CHECK(update_alone.exit_code == 4);  // a usage error, as every bad flag
}

TEST_CASE("check --case selects cases by glob, and none selected names the cases", "[app][ci]") {
    const fs::path dir = temp_dir("case-glob");
    const std::string suite = std::string(RT_SOURCE_DIR) + "/scenes/ci/suite.json";
    auto r = run_rastertruth("check " + suite + " --repeat 1 --case 'fig15_1_*_64x64'", dir);
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("(1 cases)") != std::string::npos);
    CHECK(r.out.find("fig15_1_basic_texturing_64x64 PASS") != std::string::npos);
    CHECK(r.out.find("1 case in ") != std::string::npos);
    CHECK(r.out.find(": 1 passed, 0 warned, 0 failed, 0 errors") != std::string::npos);
    auto none = run_rastertruth("check " + suite + " --case 'nothing*'", dir);
    CHECK(none.exit_code == 4);
    CHECK(none.err.find("fig15_1_basic_texturing_128x96") != std::string::npos);
}

TEST_CASE("JUnit: a warning is <skipped> with its reason, failures carry attachments, totals count each", "[app][ci]") {
    const std::string xml = rt::junit_xml("s", {{"p", 1.0, 0, "ok rmse\n", {}},
                                                {"w", 1.0, 1, "EXCEEDED max warn\n", {"out/w/error.png"}},
                                                {"f", 1.0, 2, "EXCEEDED rmse fail\n", {"out/f/error.png"}},
                                                {"e", 1.0, 4, "bad <key>\n", {}}});
    CHECK(xml.find("tests=\"4\" failures=\"1\" errors=\"1\" skipped=\"1\"") != std::string::npos);
    CHECK(xml.find("<skipped message=\"WARNING (the case ran): EXCEEDED max warn\"/>") != std::string::npos);
    CHECK(xml.find("<failure message=\"EXCEEDED rmse fail\">") != std::string::npos);
    CHECK(xml.find("<error message=\"bad &lt;key&gt;\">") != std::string::npos);
    CHECK(xml.find("[[ATTACHMENT|out/f/error.png]]") != std::string::npos);
    CHECK(xml.find("[[ATTACHMENT|out/w/error.png]]") != std::string::npos);
}

TEST_CASE("check: an invalid suite still writes JUnit, as one <error> case", "[app][ci]") {
    const fs::path dir = temp_dir("junit-bad-suite");
    std::ofstream(dir / "suite.json") << "{\"cases\": [{\"name\": \"x\", \"scene\": \"s\", \"fail\": {\"rmsq\": 1}}]}";
    auto r = run_rastertruth("check " + (dir / "suite.json").string() + " --junit " + (dir / "j.xml").string(), dir);
    CHECK(r.exit_code == 4);
    const std::string xml = slurp(dir / "j.xml");
    CHECK(xml.find("errors=\"1\"") != std::string::npos);
    CHECK(xml.find("name=\"suite\"") != std::string::npos);
    CHECK(xml.find("cases.0.fail.rmsq") != std::string::npos);
}

TEST_CASE("check -o attaches a failing case's images in JUnit, and the files exist", "[app][ci]") {
    const fs::path dir = temp_dir("junit-attach");
    const fs::path suite = write_suite(dir, R"(, "ssim": 1.01)");
    auto r = run_rastertruth("check " + suite.string() + " --repeat 1 -o " + (dir / "out").string() + " --junit " +
                                 (dir / "j.xml").string(), dir);
    CHECK(r.exit_code == 2);
    const std::string xml = slurp(dir / "j.xml");
    for (const char* file : {"error.png", "raster.png", "truth.png"}) {
        CHECK(xml.find("[[ATTACHMENT|" + (dir / "out" / "tex" / file).string() + "]]") != std::string::npos);
        CHECK(fs::exists(dir / "out" / "tex" / file));
    }
}
