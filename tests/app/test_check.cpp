// Thresholds and CI end to end: compare's exit codes, CSV, NaN; `check` with passing, warning and failing cases.
#include "tests/app/run_command.h"

#include "core/image.h"
#include "core/image_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fs = std::filesystem;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

struct Pair {
    std::string a, b;
};

// Two 16 x 8 EXRs that differ by 0.5 in G at one pixel (0.78% of the pixels).
Pair write_pair(const fs::path& dir) {
    rt::Image a(16, 8, glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)), b = a;
    b.at(3, 2) = glm::vec4(0.1f, 0.6f, 0.1f, 1.0f);
    rt::write_image((dir / "a.exr").string(), a);
    rt::write_image((dir / "b.exr").string(), b);
    return {(dir / "a.exr").string(), (dir / "b.exr").string()};
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

} // namespace

TEST_CASE("compare: --fail --warn and --failpercent give idiff exit codes and the JSON names each", "[app][check]") {
    const fs::path dir = temp_dir("thresholds");
    const Pair p = write_pair(dir);
    const std::string ab = "compare " + p.a + " " + p.b + " ";
    CHECK(run_rastertruth(ab + "--failpercent 1", dir).exit_code == 0);  // 0.78% of pixels over
    CHECK(run_rastertruth(ab + "--failpercent 0.5", dir).exit_code == 2);
    CHECK(run_rastertruth(ab + "--failpercent 1 --warn max=0.4", dir).exit_code == 1);
    CHECK(run_rastertruth(ab + "--failpercent 1 --warn max=0.6 --fail rmse=0.01", dir).exit_code == 2);
    CHECK(run_rastertruth(ab + "--failpercent 1 --fail ssim=0.5", dir).exit_code == 0);
    CHECK(run_rastertruth(ab + "--fail nosuch=1", dir).exit_code == 4);
    auto r = run_rastertruth(ab + "--failpercent 1 --warn max=0.4 --json " + (dir / "m.json").string(), dir);
    const auto check = nlohmann::json::parse(slurp(dir / "m.json"))["check"];
    CHECK(check["verdict"] == "warning");
    bool named = false;
    for (const auto& t : check["thresholds"])
        if (t["metric"] == "max")
            named = t["held"] == false && t["kind"] == "warn" && t["value"].get<double>() == Approx(0.5);
    CHECK(named);
}

TEST_CASE("compare: --csv appends one row per comparison and the header once", "[app][check]") {
    const fs::path dir = temp_dir("csv");
    const Pair p = write_pair(dir);
    const std::string csv = (dir / "m.csv").string();
    run_rastertruth("compare " + p.a + " " + p.b + " --csv " + csv, dir);
    run_rastertruth("compare " + p.a + " " + p.a + " --csv " + csv, dir);
    const std::string text = slurp(csv);
    CHECK(count(text, "reference,test,mask,mae,rmse") == 1);
    CHECK(count(text, "\n") == 3);
    CHECK(text.find(",failure\n") != std::string::npos);
    CHECK(text.find(",pass\n") != std::string::npos);
}

TEST_CASE("compare: a NaN pixel is counted and fails unless allowed", "[app][check]") {
    const fs::path dir = temp_dir("nan");
    rt::Image a(16, 16, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f)), b = a;
    b.at(5, 5).g = std::numeric_limits<float>::quiet_NaN();
    rt::write_image((dir / "a.exr").string(), a);
    rt::write_image((dir / "b.exr").string(), b);
    const std::string ab = "compare " + (dir / "a.exr").string() + " " + (dir / "b.exr").string();
    auto r = run_rastertruth(ab + " --json " + (dir / "m.json").string(), dir);
    CHECK(r.exit_code == 2);
    CHECK(r.out.find("1 pixels with NaN or Inf") != std::string::npos);
    const auto m = nlohmann::json::parse(slurp(dir / "m.json"))["metrics"]["all"];
    CHECK(m["nonfinite"] == 1);
    CHECK(m["mae"] == 0.0);  // the other pixels agree: NaN is not averaged in
    CHECK(run_rastertruth(ab + " --allow-nonfinite", dir).exit_code == 0);
}

TEST_CASE("compare: a mask image limits the metrics to its pixels", "[app][check]") {
    const fs::path dir = temp_dir("maskfile");
    const Pair p = write_pair(dir);
    rt::Image mask(16, 8, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    mask.at(0, 0) = glm::vec4(1.0f);  // a pixel where the images agree
    rt::write_image((dir / "mask.exr").string(), mask);
    auto r = run_rastertruth("compare " + p.a + " " + p.b + " --mask " + (dir / "mask.exr").string() + " --json " +
                                 (dir / "m.json").string(),
                             dir);
    CHECK(r.exit_code == 0);
    const auto m = nlohmann::json::parse(slurp(dir / "m.json"))["metrics"]["all"];
    CHECK(m["pixels"] == 1);
    CHECK(m["max"] == 0.0);
}

TEST_CASE("check: pass and warning and failure cases give the table and JUnit file and worst exit code", "[app][check]") {
    const fs::path dir = temp_dir("check");
    const std::string size = R"("set": ["camera.width=32", "camera.height=32"])";
    std::ofstream(dir / "suite.json") << R"({"suite": "three", "cases": [
  {"name": "passes", "scene": "fig15_1_basic_texturing", )" << size << R"(, "fail": {"rmse": 1.0, "ssim": 0.0}},
  {"name": "warns", "scene": "fig15_1_basic_texturing", )" << size << R"(, "warn": {"max": 0.0}},
  {"name": "fails", "scene": "fig15_1_basic_texturing", )" << size << R"(, "fail": {"ssim": 1.01}}
]})";
    auto r = run_rastertruth("check " + (dir / "suite.json").string() + " --junit " + (dir / "junit.xml").string() +
                                 " -o " + (dir / "out").string() + " --repeat 2",
                             dir);
    INFO(r.out << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.find("passes") != std::string::npos);
    CHECK(r.out.find("PASS") != std::string::npos);
    CHECK(r.out.find("WARN") != std::string::npos);
    CHECK(r.out.find("FAIL") != std::string::npos);
    const std::string junit = slurp(dir / "junit.xml");
    CHECK(junit.find("tests=\"3\" failures=\"1\" errors=\"0\"") != std::string::npos);
    CHECK(count(junit, "<testcase ") == 3);
    CHECK(count(junit, "<failure ") == 1);
    CHECK(fs::exists(dir / "out" / "fails" / "report.html"));
    const auto summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
    CHECK(summary["cases"][1]["verdict"] == "WARN");
    CHECK(summary["exit_code"] == 2);
    // The table's seconds are the median render times of the repeated runs, each case's report has them all.
    const auto report = nlohmann::json::parse(slurp(dir / "out" / "passes" / "report.json"));
    const auto& raster = report["renderers"]["raster"]["time_stats"]["total"];
    const auto& truth = report["renderers"]["truth"]["time_stats"]["total"];
    CHECK(raster["samples"].size() == 2);
    CHECK(truth["samples"].size() == 2);
    CHECK(summary["cases"][0]["median_seconds"].get<double>() ==
          Approx((raster["median"].get<double>() + truth["median"].get<double>()) / 1000.0));
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f\n", summary["cases"][0]["median_seconds"].get<double>());
    CHECK(r.out.find(seconds) != std::string::npos);
}

TEST_CASE("check: a bad suite exits 4 naming the key", "[app][check]") {
    const fs::path dir = temp_dir("badsuite");
    std::ofstream(dir / "suite.json") << "{\"cases\": [\n {\"name\": \"x\", \"scene\": \"s\",\n  \"fail\": {\"rmsq\": 1}}]}";
    auto r = run_rastertruth("check " + (dir / "suite.json").string(), dir);
    CHECK(r.exit_code == 4);
    CHECK(r.err.find("cases.0.fail.rmsq") != std::string::npos);
    CHECK(r.err.find(":3:") != std::string::npos);
}

TEST_CASE("the shipped CI suite passes today and catches affine interpolation", "[app][check]") {
    const fs::path dir = temp_dir("ci-suite");
    const std::string suite = std::string(RT_SOURCE_DIR) + "/scenes/ci/suite.json";
    auto ok = run_rastertruth("check " + suite + " --repeat 1", dir);
    INFO(ok.out << ok.err);
    CHECK(ok.exit_code == 0);
    auto bad = run_rastertruth("check " + suite + " --repeat 1 --set raster.interpolation=affine", dir);
    INFO(bad.out);
    CHECK(bad.exit_code == 2);
}

TEST_CASE("compare: --channels selects the channels of a multi-channel EXR", "[app][check]") {
    const fs::path dir = temp_dir("channels");
    rt::Image a(8, 8, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), b = a;
    a.add_aov("diffuse", {"R", "G", "B"}, 0.25f);
    b.add_aov("diffuse", {"R", "G", "B"}, 0.25f).data[1] = 0.75f;  // pixel 0, G: differs by 0.5
    rt::write_image((dir / "a.exr").string(), a);
    rt::write_image((dir / "b.exr").string(), b);
    const std::string ab = "compare " + (dir / "a.exr").string() + " " + (dir / "b.exr").string();
    CHECK(run_rastertruth(ab, dir).exit_code == 0);  // R, G, B agree
    auto r = run_rastertruth(ab + " --channels diffuse.R,diffuse.G,diffuse.B --json " + (dir / "m.json").string(), dir);
    CHECK(r.exit_code == 2);
    const auto m = nlohmann::json::parse(slurp(dir / "m.json"))["metrics"]["all"];
    CHECK(m["max"].get<double>() == Approx(0.5));
    CHECK(m["max_at"]["channel"] == "G");
    CHECK(run_rastertruth(ab + " --channels diffuse.X,diffuse.G,diffuse.B", dir).exit_code == 4);
}

// idiff's flags mapped to ours (docs/metrics.md, "idiff's flags"), on the 16 x 8 pair with one pixel 0.5 apart
// (0.78 % of the pixels). The exit codes are those OpenImageIO 2.4.7's idiff gives with the flags in the left
// column (recorded here), checked live too when idiff is installed. idiff warns by default when any pixel
// exceeds its -warn threshold (-warnpercent 0); ours warns only when --warnpercent is given, so it is given.
TEST_CASE("compare: --hardfail and --warnpercent give idiff's exit codes", "[app][check]") {
    const fs::path dir = temp_dir("idiff-flags");
    const Pair p = write_pair(dir);
    struct Case {
        const char* idiff;
        const char* ours;
        int exit_code;
    };
    const Case cases[] = {{"-failpercent 1 -hardfail 0.4", "--failpercent 1 --warnpercent 0 --hardfail 0.4", 2},
                          {"-failpercent 1 -hardfail 0.6", "--failpercent 1 --warnpercent 0 --hardfail 0.6", 1},
                          {"-failpercent 1 -warnpercent 0.5", "--failpercent 1 --warnpercent 0.5", 1},
                          {"-failpercent 1 -warnpercent 1", "--failpercent 1 --warnpercent 1", 0}};
    const bool live = fs::exists("/usr/bin/idiff");
    if (!live) WARN("skipped the live idiff check: /usr/bin/idiff is absent (Debian's openimageio-tools)");
    for (const Case& c : cases) {
        INFO(c.ours);
        CHECK(run_rastertruth("compare " + p.a + " " + p.b + " " + c.ours, dir).exit_code == c.exit_code);
        if (!live) continue;
        const int status = std::system(("/usr/bin/idiff " + std::string(c.idiff) + " " + p.a + " " + p.b +
                                        " >/dev/null 2>&1").c_str());
        CHECK(WEXITSTATUS(status) == c.exit_code);
    }
}

TEST_CASE("compare: --diff writes |a - b| scaled as float, as idiff -o -abs -scale", "[app][check]") {
    const fs::path dir = temp_dir("diff-image");
    const Pair p = write_pair(dir);
    const fs::path diff = dir / "diff.exr";
    auto r = run_rastertruth("compare " + p.a + " " + p.b + " --diff " + diff.string() + " --diff-scale 2", dir);
    CHECK(r.exit_code == 2);  // the implicit pixel test: one pixel differs
    const rt::Image d = rt::read_image(diff.string());
    REQUIRE(d.width == 16);
    CHECK(d.at(3, 2).g == 1.0f);  // 2 x 0.5
    float elsewhere = 0.0f;
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x)
            if (x != 3 || y != 2) elsewhere = std::max({elsewhere, d.at(x, y).r, d.at(x, y).g, d.at(x, y).b});
    CHECK(elsewhere == 0.0f);
    CHECK(d.at(3, 2).r == 0.0f);
    if (!fs::exists("/usr/bin/idiff")) return;
    std::system(("/usr/bin/idiff -o " + (dir / "idiff.exr").string() + " -abs -scale 2 " + p.a + " " + p.b +
                 " >/dev/null 2>&1").c_str());
    CHECK(run_rastertruth("compare " + (dir / "idiff.exr").string() + " " + diff.string() + " --ignore-alpha", dir)
              .exit_code == 0);  // the same bits as idiff's own difference image
}

TEST_CASE("compare: --json - writes the JSON alone on stdout and the text on stderr", "[app][check]") {
    const fs::path dir = temp_dir("json-stdout");
    const Pair p = write_pair(dir);
    auto r = run_rastertruth("compare " + p.a + " " + p.b + " --json -", dir);
    CHECK(r.exit_code == 2);
    const auto doc = nlohmann::json::parse(r.out);  // throws unless stdout is the JSON and nothing else
    CHECK(doc["metrics"]["all"]["max"].get<double>() == Approx(0.5));
    CHECK(r.err.find("Comparing") != std::string::npos);
    CHECK(r.err.find("FAILURE") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "-"));
}
