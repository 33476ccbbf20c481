// `rastertruth sweep` and `sweep-merge` end to end, at tiny resolutions.
#include "tests/app/run_command.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;
using json = nlohmann::json;

namespace {

const std::string two_by_two = "sweep fig15_1_basic_texturing --set camera.width=40 --set camera.height=32 --repeat 1 "
                               "--vary raster.interpolation=perspective,affine --vary materials.0.filter=nearest,bilinear";

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::stringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        rows.emplace_back();
        std::stringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
        if (!line.empty() && line.back() == ',') rows.back().push_back("");
    }
    return rows;
}

// The CSV without its time columns (names ending in _ms), the part that must not depend on the run.
std::vector<std::vector<std::string>> untimed(const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::vector<std::string>> out(rows.size());
    for (std::size_t c = 0; c < rows[0].size(); ++c) {
        const std::string& name = rows[0][c];
        if (name.size() > 3 && name.compare(name.size() - 3, 3, "_ms") == 0) continue;
        for (std::size_t r = 0; r < rows.size(); ++r) out[r].push_back(rows[r][c]);
    }
    return out;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t c = 0; c < header.size(); ++c)
        if (header[c] == name) return c;
    FAIL("no column " << name);
    return 0;
}

json untimed_rows(const json& doc) {
    json rows = doc.at("rows");
    for (json& r : rows) r.erase("raster"), r.erase("truth");
    return rows;
}

} // namespace

TEST_CASE("a 2x2 sweep writes four rows with the documented columns, plots and index.html", "[sweep][e2e]") {
    fs::path dir = temp_dir("sweep-2x2");
    auto r = run_rastertruth(two_by_two + " -o " + (dir / "out").string(), dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("point 4/4") != std::string::npos);
    CHECK(r.err.find("left") != std::string::npos);

    auto rows = csv_rows(slurp(dir / "out" / "sweep.csv"));
    REQUIRE(rows.size() == 5);
    const auto& h = rows[0];
    for (const char* c : {"point", "raster.interpolation", "materials.0.filter", "truth_config", "raster.total_ms",
                          "raster.main_ms", "truth.total_ms", "truth.primary_rays_ms", "all.rmse", "all.mae", "all.psnr"})
        CHECK(column(h, c) < h.size());
    CHECK(h[1] == "raster.interpolation");
    CHECK(h[2] == "materials.0.filter");
    std::size_t interp = column(h, "raster.interpolation"), filter = column(h, "materials.0.filter");
    CHECK(rows[1][interp] == "perspective");
    CHECK(rows[1][filter] == "nearest");
    CHECK(rows[4][interp] == "affine");
    CHECK(rows[4][filter] == "bilinear");

    // The filter changes the truth (both renderers sample with it), the interpolation doesn't: two truths,
    // each rendered once and shared (the same time) by both interpolations.
    std::size_t config = column(h, "truth_config"), truth_ms = column(h, "truth.total_ms"), rmse = column(h, "all.rmse");
    CHECK(rows[1][config] == "0");
    CHECK(rows[2][config] == "1");
    CHECK(rows[3][config] == "0");
    CHECK(rows[1][truth_ms] == rows[3][truth_ms]);
    CHECK(rows[2][truth_ms] == rows[4][truth_ms]);
    // Affine interpolation bends the ground plane's checks: more error than perspective-correct, per filter.
    CHECK(std::stod(rows[3][rmse]) > std::stod(rows[1][rmse]));
    CHECK(std::stod(rows[4][rmse]) > std::stod(rows[2][rmse]));

    json doc = json::parse(slurp(dir / "out" / "sweep.json"));
    CHECK(doc["rows"].size() == 4);
    CHECK(doc["points_total"] == 4);
    CHECK(doc["truth_configs"] == 2);
    CHECK(doc["machine"]["cpu"].is_string());
    CHECK(doc["reproducibility"]["threads"].get<int>() >= 1);
    CHECK(doc["reproducibility"]["build_type"].is_string());
    CHECK(doc["pareto"]["all.rmse"].is_array());
    CHECK_FALSE(doc["pareto"]["all.rmse"].empty());
    for (const char* f : {"index.html", "time_vs_all.rmse.svg", "time_vs_all.rmse.png", "all.rmse_vs_raster.interpolation.svg",
                          "all.rmse_vs_materials.0.filter.png"})
        CHECK(fs::exists(dir / "out" / f));
    CHECK(slurp(dir / "out" / "time_vs_all.rmse.svg").find("Pareto front") != std::string::npos);
    CHECK(slurp(dir / "out" / "index.html").find("time_vs_all.rmse.svg") != std::string::npos);
}

TEST_CASE("sharded and merged equals unsharded, timings aside", "[sweep][e2e][merge]") {
    fs::path dir = temp_dir("sweep-shards");
    std::string whole = (dir / "whole").string(), a = (dir / "a").string(), b = (dir / "b").string(), m = (dir / "m").string();
    REQUIRE(run_rastertruth(two_by_two + " -o " + whole, dir).exit_code == 0);
    auto r0 = run_rastertruth(two_by_two + " --shard 0/2 -o " + a, dir);
    auto r1 = run_rastertruth(two_by_two + " --shard 1/2 -o " + b, dir);
    REQUIRE(r0.exit_code == 0);
    REQUIRE(r1.exit_code == 0);
    CHECK(csv_rows(slurp(fs::path(a) / "sweep.csv")).size() == 3);
    auto merged = run_rastertruth("sweep-merge " + b + " " + a + " -o " + m, dir);
    INFO(merged.out << merged.err);
    REQUIRE(merged.exit_code == 0);

    CHECK(untimed(csv_rows(slurp(fs::path(m) / "sweep.csv"))) == untimed(csv_rows(slurp(fs::path(whole) / "sweep.csv"))));
    json jm = json::parse(slurp(fs::path(m) / "sweep.json")), jw = json::parse(slurp(fs::path(whole) / "sweep.json"));
    CHECK(untimed_rows(jm) == untimed_rows(jw));
    CHECK(jm["sweep"] == jw["sweep"]);
    CHECK(jm["truth_configs"] == jw["truth_configs"]);
    CHECK(fs::exists(fs::path(m) / "index.html"));

    // A part missing: exit 4, naming the missing points.
    auto partial = run_rastertruth("sweep-merge " + a + " -o " + (dir / "p").string(), dir);
    CHECK(partial.exit_code == 4);
    CHECK(partial.err.find("1, 3") != std::string::npos);

    // A part whose point numbers were changed: part 0/2 holds points 0 and 2.
    auto tampered = [&](const std::string& name, const std::function<void(json&)>& edit) {
        const fs::path t = dir / name;
        fs::create_directories(t);
        json doc = json::parse(slurp(fs::path(a) / "sweep.json"));
        edit(doc["rows"]);
        std::ofstream(t / "sweep.json") << doc.dump(2);
        return run_rastertruth("sweep-merge " + t.string() + " " + b + " -o " + (dir / ("m-" + name)).string(), dir);
    };
    auto outside = tampered("outside", [](json& rows) { rows[1]["point"] = 5; });  // 0, 1, 3, 5: four points
    CHECK(outside.exit_code == 4);
    CHECK(outside.err.find("point 5 is outside") != std::string::npos);
    auto not_owned = tampered("not-owned", [](json& rows) { rows[1]["point"] = 3; });
    CHECK(not_owned.exit_code == 4);
    CHECK(not_owned.err.find("point 3 is not of this part's shard 0/2") != std::string::npos);
    auto swapped = tampered("swapped", [](json& rows) { rows[0]["point"] = 2, rows[1]["point"] = 0; });
    CHECK(swapped.exit_code == 4);
    CHECK(swapped.err.find("values are not those") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "m-swapped" / "sweep.json"));
}

// README's GNU parallel recipe (Debian's `parallel`, which scripts/setup.sh installs), with the test's binary.
TEST_CASE("sharded with GNU parallel and merged equals unsharded, timings aside", "[sweep][e2e][merge]") {
    if (std::system("command -v parallel >/dev/null 2>&1") != 0) {
        WARN("skipped: GNU parallel is not installed (Debian package parallel; scripts/setup.sh installs it)");
        return;
    }
    const fs::path dir = temp_dir("sweep-parallel");
    const std::string whole = (dir / "whole").string(), parts = (dir / "parts").string();
    REQUIRE(run_rastertruth(two_by_two + " -o " + whole, dir).exit_code == 0);
    const std::string command = "parallel --will-cite --halt now,fail=1 " + std::string(RT_BINARY) + " " + two_by_two +
                                " --threads 1 --shard {}/3 -o " + parts + "/{} ::: 0 1 2 >" + (dir / "p.txt").string() +
                                " 2>&1";
    const int status = std::system(command.c_str());
    INFO(slurp(dir / "p.txt"));
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    auto merged = run_rastertruth("sweep-merge " + parts + "/0 " + parts + "/1 " + parts + "/2 -o " +
                                      (dir / "m").string(), dir);
    INFO(merged.out << merged.err);
    REQUIRE(merged.exit_code == 0);
    CHECK(untimed(csv_rows(slurp(dir / "m" / "sweep.csv"))) == untimed(csv_rows(slurp(fs::path(whole) / "sweep.csv"))));
    CHECK(untimed_rows(json::parse(slurp(dir / "m" / "sweep.json"))) ==
          untimed_rows(json::parse(slurp(fs::path(whole) / "sweep.json"))));
}

TEST_CASE("an unknown key or an unparsable value exits 4 naming it, before anything is written", "[sweep][e2e]") {
    fs::path dir = temp_dir("sweep-bad");
    struct Case {
        std::string vary, named;
    };
    for (const Case& c : {Case{"materials.0.filtr=nearest,bilinear", "materials.0.filtr"},
                          Case{"camera.width=32,abc", "camera.width"},
                          Case{"raster.interpolation=perspective,diagonal", "raster.interpolation"},
                          Case{"camera.width", "camera.width"}}) {
        fs::path out = dir / "out";
        auto r = run_rastertruth("sweep fig15_1_basic_texturing --set camera.width=16 --set camera.height=16 --vary " + c.vary + " -o " + out.string(), dir);
        INFO(c.vary << ": " << r.err);
        CHECK(r.exit_code == 4);
        CHECK(r.err.find(c.named) != std::string::npos);
        CHECK_FALSE(fs::exists(out / "sweep.csv"));
    }
    auto r = run_rastertruth("sweep --vary camera.width=16 --shard 2/2", dir);
    CHECK(r.exit_code == 4);
    CHECK(r.err.find("--shard") != std::string::npos);
}

TEST_CASE("sweep --attribute adds each point's error split per effect to the CSV", "[sweep][e2e][attribution]") {
    fs::path dir = temp_dir("sweep-attribute");
    auto r = run_rastertruth("sweep fig15_11_shadow_mapping --set camera.width=48 --set camera.height=36 --repeat 1 "
                             "--vary lights.0.shadow.map_size=128,1024 --attribute -o " + (dir / "out").string(),
                             dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    auto rows = csv_rows(slurp(dir / "out" / "sweep.csv"));
    REQUIRE(rows.size() == 3);
    const auto& h = rows[0];
    std::size_t rmse = column(h, "all.rmse"), alone = column(h, "attribution.shadow.alone.all.mse");
    std::size_t remainder = column(h, "attribution.remainder.all.mse");
    std::size_t removed = column(h, "attribution.shadow.removed_by_exact.masks.shadow_boundary.rmse");
    CHECK(column(h, "attribution.shadow.time_ms.alone") < h.size());
    for (std::size_t p = 1; p <= 2; ++p) {
        // total MSE = the shadow map's alone + the remainder.
        double total = std::stod(rows[p][rmse]);
        CHECK(std::stod(rows[p][alone]) + std::stod(rows[p][remainder]) == Approx(total * total).margin(1e-12));
    }
    // A 128² map misses more of the boundary than a 1024² one: fixing it removes more.
    CHECK(std::stod(rows[1][removed]) > std::stod(rows[2][removed]));

    auto gl = run_rastertruth("sweep fig15_11_shadow_mapping --renderer gl --attribute --vary camera.width=8,16 -o " +
                                  (dir / "gl").string(),
                              dir);
    CHECK(gl.exit_code == 4);
    CHECK(gl.err.find("--attribute") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "gl"));
    fs::remove_all(dir);
}
