// The run's two references (app/reference.h, issue 15): `run --reference supersampled` renders the anti-aliased
// truth, reports the raster's total error against it beside the technique error, and what aliasing adds; the
// counters prove each sample's secondary rays were cast; `--reference pixel_centre` takes it all away again.
#include "tests/app/run_command.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

using namespace rt::test;

namespace {

const std::string mirror_scene = "scenes/fig15_8_moved_cube.json";
const std::string small = " --set camera.width=48 --set camera.height=36 --repeat 1";

nlohmann::json report_of(const std::filesystem::path& dir) {
    return nlohmann::json::parse(slurp(dir / "report.json"));
}

} // namespace

TEST_CASE("run --reference supersampled gives the total error and what aliasing adds", "[reference]") {
    std::filesystem::path dir = temp_dir("reference");
    CommandResult r = run_rastertruth("run " + source_dir(mirror_scene) + " -o " + (dir / "out").string() + small +
                                          " --reference supersampled --set truth.samples_per_pixel=16",
                                      dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("total error (against the 16-sample box reference): rmse") != std::string::npos);
    CHECK(r.out.find("aliasing (total - technique error): rmse") != std::string::npos);
    nlohmann::json report = report_of(dir / "out");
    const nlohmann::json& ref = report["reference"];
    CHECK(ref["kind"] == "supersampled");
    CHECK(ref["samples_per_pixel"] == 16);
    CHECK(ref["pixel_filter"] == "box");
    CHECK(ref["pixel_filter_radius"] == 0.5);
    CHECK(ref["seed"] == 0);
    CHECK(report["parameters"]["truth"]["samples_per_pixel"] == 16);

    // Every sample is a full path: 16 primary rays per pixel, and reflected rays from the mirror's samples.
    const nlohmann::json& counters = report["renderers"]["reference"]["counters"];
    CHECK(counters["rays.primary"] == 48 * 36 * 16);
    CHECK(counters["rays.reflection"].get<long>() > report["renderers"]["truth"]["counters"]["rays.reflection"].get<long>());
    CHECK(report["renderers"]["reference"]["time_ms"]["passes"].contains("sample_passes"));

    // Both errors over the same masks; aliasing is their difference, exactly.
    const nlohmann::json &technique = report["metrics"], &total = report["total_error"], &aliasing = report["aliasing"];
    REQUIRE(total["masks"].size() == technique["masks"].size());
    for (const auto& [mask, m] : technique["masks"].items()) {
        INFO(mask);
        REQUIRE(total["masks"].contains(mask));
        CHECK(aliasing["masks"][mask]["rmse"].get<double>() ==
              total["masks"][mask]["rmse"].get<double>() - m["rmse"].get<double>());
    }
    CHECK(aliasing["all"]["rmse"].get<double>() == total["all"]["rmse"].get<double>() - technique["all"]["rmse"].get<double>());
    // One sample per pixel aliases at silhouettes: there the raster is further from the anti-aliased reference.
    CHECK(aliasing["masks"]["silhouette"]["rmse"].get<double>() > 0.0);
    CHECK(total["all"]["rmse"].get<double>() != technique["all"]["rmse"].get<double>());

    for (const char* f : {"reference.exr", "reference.png", "error_total.png"})
        CHECK(std::filesystem::is_regular_file(dir / "out" / f));
    std::string html = slurp(dir / "out" / "report.html");
    CHECK(html.find("<table id=\"references\">") != std::string::npos);
    CHECK(html.find("id=\"error-total\"") != std::string::npos);

    // --reference pixel_centre into the same folder: no reference, its files removed.
    REQUIRE(run_rastertruth("run " + source_dir(mirror_scene) + " -o " + (dir / "out").string() + small +
                                " --set truth.samples_per_pixel=16 --reference pixel_centre",
                            dir)
                .exit_code == 0);
    report = report_of(dir / "out");
    CHECK(report["reference"]["kind"] == "pixel_centre");
    CHECK_FALSE(report.contains("total_error"));
    CHECK_FALSE(report["renderers"].contains("reference"));
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "reference.exr"));
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "error_total.png"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("run --reference supersampled without a sample count takes 64, and refuses a bad value", "[reference]") {
    std::filesystem::path dir = temp_dir("reference-default");
    CommandResult r = run_rastertruth("run " + source_dir("scenes/fig15_1_basic_texturing.json") + " -o " +
                                          (dir / "out").string() +
                                          " --set camera.width=24 --set camera.height=16 --repeat 1 --reference supersampled",
                                      dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    nlohmann::json report = report_of(dir / "out");
    CHECK(report["reference"]["samples_per_pixel"] == 64);
    CHECK(report["renderers"]["reference"]["counters"]["rays.primary"] == 24 * 16 * 64);
    CHECK(report["total_error"]["masks"].contains("texture_minified"));

    CommandResult bad = run_rastertruth("run fig15_1_basic_texturing --reference antialiased -o " + (dir / "bad").string(), dir);
    CHECK(bad.exit_code != 0);
    CHECK(bad.err.find("antialiased") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "bad"));
    CommandResult spp = run_rastertruth("run fig15_1_basic_texturing --set truth.samples_per_pixel=0 -o " + (dir / "bad").string(), dir);
    CHECK(spp.exit_code == 4);
    CHECK(spp.err.find("truth.samples_per_pixel") != std::string::npos);
    std::filesystem::remove_all(dir);
}
