// End to end: the `rastertruth` command as a user runs it.
#include "tests/app/run_command.h"
#include "tests/shared_data.h"

#include "core/image.h"
#include "core/image_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

const char* small = "--set camera.width=48 --set camera.height=40";

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

// A minimal valid scene file; `extra` is spliced into the top-level object.
std::string scene_json(const std::string& extra = "") {
    return R"({"camera": {"eye": [0, 1, 4], "target": [0, 0, 0], "width": 32, "height": 24},
  "materials": [{"name": "grey", "diffuse": [0.5, 0.5, 0.5]}],
  "objects": [{"type": "sphere", "radius": 1, "material": "grey"}],
  "lights": [{"type": "point", "position": [2, 3, 4], "intensity": 20}])" + extra + "\n}\n";
}

// Every time of a renderer in report.json: the medians in time_ms and, per pass and in total, the seven fields
// of time_stats with `repeat` samples, ordered min <= q1 <= median <= q3 <= max.
void check_time_stats(const nlohmann::json& renderer, int repeat) {
    const auto& medians = renderer["time_ms"];
    const auto& stats = renderer["time_stats"];
    CHECK(stats["repeat"] == repeat);
    CHECK(stats["quantiles"].get<std::string>().find("type 7") != std::string::npos);
    std::vector<std::pair<nlohmann::json, nlohmann::json>> times = {{medians["total"], stats["total"]}};
    REQUIRE(stats["passes"].size() == medians["passes"].size());
    for (const auto& [pass, ms] : medians["passes"].items()) times.emplace_back(ms, stats["passes"][pass]);
    for (const auto& [median, s] : times) {
        INFO(s.dump());
        for (const char* key : {"median", "min", "max", "q1", "q3", "samples", "cold"}) REQUIRE(s.contains(key));
        CHECK(s["samples"].size() == std::size_t(repeat));
        CHECK(s["median"] == median);
        CHECK(s["min"].get<double>() <= s["q1"].get<double>());
        CHECK(s["q1"].get<double>() <= s["median"].get<double>());
        CHECK(s["median"].get<double>() <= s["q3"].get<double>());
        CHECK(s["q3"].get<double>() <= s["max"].get<double>());
        CHECK(s["cold"].get<double>() >= 0.0);
    }
}

} // namespace

TEST_CASE("run writes every file and the documented keys", "[app][e2e]") {
    fs::path dir = temp_dir("run-default");
    auto r = run_rastertruth(std::string("run fig15_1_basic_texturing -o ") + (dir / "out").string() + " " + small +
                                 " --repeat 2",
                             dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    for (const char* f : {"raster.exr", "truth.exr", "raster.png", "truth.png", "error.png", "report.json", "report.html"})
        CHECK(fs::exists(dir / "out" / f));
    CHECK(r.out.find("report.html") != std::string::npos);

    auto report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["scene"] == "fig15_1_basic_texturing");
    CHECK(report["width"] == 48);
    CHECK(report["height"] == 40);
    CHECK(report["effects"] == nlohmann::json::array({"texture"}));
    for (const char* renderer : {"raster", "truth"}) {
        const auto& t = report["renderers"][renderer]["time_ms"];
        CHECK(t["total"].get<double>() > 0.0);
        CHECK_FALSE(t["passes"].empty());
        check_time_stats(report["renderers"][renderer], 2);
    }
    CHECK(r.out.find("2 runs") != std::string::npos);
    CHECK(report["renderers"]["raster"]["counters"]["passes.main"] == 1);
    CHECK(report["renderers"]["truth"]["counters"]["rays.primary"] == 48 * 40);
    CHECK(report["metrics"]["masks"].is_object());
    for (const char* key : {"mae", "rmse", "psnr", "max", "max_at", "percent_over"})
        CHECK(report["metrics"]["all"].contains(key));
    CHECK(report["parameters"]["camera"]["width"] == 48);
    CHECK(report["reproducibility"]["build_type"].is_string());
    CHECK(report["reproducibility"]["threads"].get<int>() >= 1);

    // No temporary files are left beside the outputs.
    for (const auto& e : fs::directory_iterator(dir / "out"))
        CHECK(e.path().filename().string().find(".tmp") == std::string::npos);

    // The EXR holds the AOVs.
    rt::Image truth = rt::read_image((dir / "out" / "truth.exr").string());
    CHECK(truth.width == 48);
}

TEST_CASE("run refuses a --repeat below 1 with a message naming it, before anything is written", "[app][e2e][timing]") {
    fs::path dir = temp_dir("run-repeat");
    auto bad = run_rastertruth("run --repeat 0 -o " + (dir / "bad").string(), dir);
    CHECK(bad.exit_code != 0);
    CHECK(bad.err.find("--repeat") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "bad"));
}

TEST_CASE("render writes one renderer's image", "[app][e2e]") {
    fs::path dir = temp_dir("render");
    for (const char* renderer : {"raster", "truth"}) {
        fs::path file = dir / (std::string(renderer) + ".png");
        auto r = run_rastertruth(std::string("render fig15_1_basic_texturing --renderer ") + renderer + " -o " +
                                     file.string() + " " + small + " --repeat 2",
                                 dir);
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        CHECK(r.out.find("median") != std::string::npos);
        CHECK(r.out.find("2 runs") != std::string::npos);
        rt::Image img = rt::read_image(file.string());
        CHECK(img.width == 48);
        CHECK(img.height == 40);
    }
}

TEST_CASE("scenes lists the default scene", "[app][e2e]") {
    fs::path dir = temp_dir("scenes");
    auto r = run_rastertruth("scenes", dir);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("fig15_1_basic_texturing") != std::string::npos);
    CHECK(r.out.find("(default)") != std::string::npos);
}

TEST_CASE("bad input exits 4 with a message naming the file and key", "[app][e2e]") {
    fs::path dir = temp_dir("bad-input");
    struct Case {
        std::string name, file_text, args, expect;
    };
    std::vector<Case> cases = {
        {"missing file", "", "run " + (dir / "nope.json").string(), "nope.json"},
        {"malformed JSON", "{\"camera\": {\n  \"eye\": [0, 1,, 4]\n}}", "", ":2"},
        {"unknown key", scene_json(R"(, "camrea": {})"), "", "camrea"},
        {"wrong type", scene_json(), "--set camera.width=abc", "camera.width"},
        {"out of range", scene_json(), "--set camera.fov_y_deg=200", "camera.fov_y_deg"},
        {"unknown enum", scene_json(), "--set raster.interpolation=cubic", "raster.interpolation"},
        {"override of an unknown key", scene_json(), "--set camera.zoom=2", "camera.zoom"},
        {"override without =", scene_json(), "--set camera.width", "camera.width"},
        {"unknown material", R"({"objects": [{"type": "box", "material": "gold"}]})", "", "gold"},
    };
    for (const Case& c : cases) {
        SECTION(c.name) {
            fs::path scene = dir / "scene.json";
            write_text(scene, c.file_text);
            std::string args = c.args.rfind("run ", 0) == 0 ? c.args
                                                            : "run " + scene.string() + " -o " + (dir / "out").string() + " " + c.args;
            auto r = run_rastertruth(args, dir);
            INFO(r.out << r.err);
            CHECK(r.exit_code == 4);
            CHECK(r.err.find(c.expect) != std::string::npos);
            CHECK_FALSE(fs::exists(dir / "out" / "report.json"));
        }
    }
}

TEST_CASE("compare: identical images pass, different fail, sizes differ exit 3", "[app][e2e]") {
    fs::path dir = temp_dir("compare");
    rt::Image a(16, 8, glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
    rt::Image b = a;
    b.at(3, 2) = glm::vec4(0.1f, 0.6f, 0.1f, 1.0f);
    rt::Image c(8, 8, glm::vec4(0.1f));
    rt::write_image((dir / "a.exr").string(), a);
    rt::write_image((dir / "b.exr").string(), b);
    rt::write_image((dir / "c.exr").string(), c);
    std::string A = (dir / "a.exr").string(), B = (dir / "b.exr").string(), C = (dir / "c.exr").string();

    CHECK(run_rastertruth("compare " + A + " " + A, dir).exit_code == 0);
    auto r = run_rastertruth("compare " + A + " " + B + " --json " + (dir / "m.json").string() + " --map " +
                                 (dir / "map.png").string(),
                             dir);
    CHECK(r.exit_code == 2);
    auto m = nlohmann::json::parse(slurp(dir / "m.json"))["metrics"]["all"];
    CHECK(m["max"].get<double>() == Approx(0.5));
    CHECK(m["max_at"]["x"] == 3);
    CHECK(m["max_at"]["y"] == 2);
    CHECK(m["mae"].get<double>() == Approx(0.5 / (16 * 8 * 3)));
    CHECK(fs::exists(dir / "map.png"));
    CHECK(run_rastertruth("compare " + A + " " + C, dir).exit_code == 3);
    CHECK(run_rastertruth("compare " + A + " " + (dir / "missing.exr").string(), dir).exit_code == 4);
    CHECK(run_rastertruth("compare " + A, dir).exit_code == 4);  // usage error
}

TEST_CASE("run --metric hdr,hdrflip adds the HDR-aware metrics per mask and names their encoding", "[app][e2e][hdr]") {
    fs::path dir = temp_dir("run-hdr");
    auto r = run_rastertruth(std::string("run fig15_1_basic_texturing -o ") + (dir / "out").string() + " " + small +
                                 " --repeat 1 --metric hdr,hdrflip",
                             dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const auto report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    const auto& m = report["metrics"];
    CHECK(m["encoding"].contains("hdr"));
    CHECK(m["encoding"].contains("hdrflip"));
    for (const char* key : {"relmse", "log_rmse", "ssim_tonemapped", "hdrflip_mean", "hdrflip_max", "hdrflip_exposures"})
        CHECK(m["all"].contains(key));
    CHECK(m["masks"]["silhouette"].contains("hdrflip_mean"));
    CHECK(m["masks"]["silhouette"]["hdrflip_exposures"] == m["all"]["hdrflip_exposures"]);
    CHECK_FALSE(m["all"].contains("ssim"));  // a list computes the families it names (and basic)
}
