// The command with the gl renderer: the same bits from llvmpipe with 1 and 2 threads; sizes beyond the GL's
// limits exit 4 naming the key; without an EGL vendor, or with a GL below 3.3, gl exits 4 with the EGL error and
// raster still works; a shader that does not compile or a program that does not link exits 5 with the driver's
// info log; run reports gl's counters and renders no AOVs, and records gl's context, timings, metrics and parity;
// check --renderer gl writes its reports; --gl-device refuses what is not a device; sweep --renderer gl names its time columns after gl.
#include "gl_scenes.h"
#include "run_command.h"

#include "core/image_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <utility>

#include <cstring>

using namespace rt;

namespace {

std::string scene_file(const std::string& name) { return test::source_dir("scenes/" + name + ".json"); }

const std::string small = " --set camera.width=100 --set camera.height=75";

} // namespace

TEST_CASE("gl renders the same bits with LP_NUM_THREADS=1 and 2", "[gl]") {
    if (!test::have_gl()) return;
    // point-light shadows (cube, pcf); a reflection map with a trilinear ground
    std::string name = GENERATE("fig15_11_shadow_mapping", "fig15_7_reflection_mapping");
    CAPTURE(name);
    auto dir = test::temp_dir("gl-threads-" + name);
    for (const char* n : {"1", "2"}) {
        (void)setenv("LP_NUM_THREADS", n, 1);
        std::string out = (dir / (std::string("t") + n + ".exr")).string();
        auto r = test::run_rastertruth(std::string("render ") + scene_file(name) + " --renderer gl -o " + out + small,
                                       dir);
        REQUIRE(r.exit_code == 0);
    }
    (void)unsetenv("LP_NUM_THREADS");
    Image one = read_image((dir / "t1.exr").string()), two = read_image((dir / "t2.exr").string());
    REQUIRE(one.rgba.size() == two.rgba.size());
    CHECK(std::memcmp(one.rgba.data(), two.rgba.data(), one.rgba.size() * sizeof(glm::vec4)) == 0);
}

TEST_CASE("sizes beyond the GL's limits exit 4 naming the key", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-limits");
    struct Case {
        const char* scene;
        const char* set;
        const char* key;
    };
    Case c = GENERATE(Case{"fig15_11_shadow_mapping", "lights.0.shadow.map_size=65536", "lights.0.shadow.map_size"},
                      Case{"fig15_7_reflection_mapping", "reflection.cube_size=65536", "reflection.cube_size"});
    auto r = test::run_rastertruth("render " + scene_file(c.scene) + " --renderer gl -o " + (dir / "x.exr").string() +
                                       small + " --set " + c.set,
                                   dir);
    CAPTURE(r.err);
    CHECK(r.exit_code == 4);
    CHECK(r.err.find(c.key) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "x.exr"));
}

TEST_CASE("a texture wider than GL_MAX_TEXTURE_SIZE exits 4 naming it", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-wide-texture");
    int width = gl_info().max_texture_size + 1;
    write_image((dir / "wide.png").string(), Image(width, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
    std::ifstream in(scene_file("fig15_4_projector"));
    nlohmann::json scene = nlohmann::json::parse(in);
    scene["textures"][0] = {{"name", "slide"}, {"type", "image"}, {"file", (dir / "wide.png").string()}};
    std::ofstream((dir / "wide.json").string()) << scene.dump(2);
    auto r = test::run_rastertruth("render " + (dir / "wide.json").string() + " --renderer gl -o " +
                                       (dir / "x.exr").string() + small,
                                   dir);
    CAPTURE(r.err);
    CHECK(r.exit_code == 4);
    CHECK(r.err.find("textures.0") != std::string::npos);
    CHECK(r.err.find("slide") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "x.exr"));
}

TEST_CASE("without an EGL vendor, gl exits 4 with the EGL error and raster still renders", "[gl]") {
    auto dir = test::temp_dir("gl-none");
    std::string env = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json ";
    std::string args = "render " + scene_file("fig15_1_basic_texturing") + small + " -o " + (dir / "x.exr").string();
    int gl = std::system((env + RT_BINARY + " " + args + " --renderer gl 2>" + (dir / "err.txt").string()).c_str());
    CHECK(WEXITSTATUS(gl) == 4);
    CHECK(test::slurp(dir / "err.txt").find("EGL") != std::string::npos);
    int raster = std::system((env + RT_BINARY + " " + args + " --renderer raster >/dev/null").c_str());
    CHECK(WEXITSTATUS(raster) == 0);
}

TEST_CASE("with a GL below 3.3, gl exits 4 with the GL error and raster still renders", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-old");
    std::string env = "MESA_GL_VERSION_OVERRIDE=3.2 ";  // Mesa then offers no 3.3 core context
    std::string args = "render " + scene_file("fig15_1_basic_texturing") + small + " -o " + (dir / "x.exr").string();
    int gl = std::system((env + RT_BINARY + " " + args + " --renderer gl 2>" + (dir / "err.txt").string()).c_str());
    if (WEXITSTATUS(gl) == 0) {
        WARN("skipped: the driver ignores MESA_GL_VERSION_OVERRIDE (not Mesa)");
        return;
    }
    std::string err = test::slurp(dir / "err.txt");
    CAPTURE(err);
    CHECK(WEXITSTATUS(gl) == 4);
    CHECK(err.find("3.3") != std::string::npos);
    CHECK(err.find("EGL error") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "x.exr"));
    int raster = std::system((env + RT_BINARY + " " + args + " --renderer raster >/dev/null").c_str());
    CHECK(WEXITSTATUS(raster) == 0);
}

namespace {

// `render --renderer gl` of fig15_1 with its 15.1 shader file replaced by `texture_glsl`
// (RASTERTRUTH_GL_SHADERS): the exit code and stderr; checks that no image was written.
std::pair<int, std::string> render_with_texture_shader(const std::string& folder, const std::string& texture_glsl) {
    auto dir = test::temp_dir(folder);
    std::filesystem::create_directories(dir / "shaders");
    std::ofstream(dir / "shaders" / "texture_15_1.glsl") << texture_glsl;
    std::string env = "RASTERTRUTH_GL_SHADERS=" + (dir / "shaders").string() + " ";
    std::string args = "render " + scene_file("fig15_1_basic_texturing") + small + " -o " + (dir / "x.exr").string();
    int gl = std::system((env + RT_BINARY + " " + args + " --renderer gl 2>" + (dir / "err.txt").string()).c_str());
    CHECK_FALSE(std::filesystem::exists(dir / "x.exr"));
    return {WEXITSTATUS(gl), test::slurp(dir / "err.txt")};
}

} // namespace

TEST_CASE("a shader that does not compile exits 5 with the driver's info log", "[gl]") {
    if (!test::have_gl()) return;
    auto [code, err] = render_with_texture_shader("gl-bad-shader", "vec3 diffuse_albedo(vec2 uv) { return undeclared_name; }\n");
    CAPTURE(err);
    CHECK(code == 5);
    CHECK(err.find("does not compile") != std::string::npos);
    CHECK(err.find("undeclared_name") != std::string::npos);  // the info log names it
}

TEST_CASE("a program that does not link exits 5 with the driver's info log", "[gl]") {
    if (!test::have_gl()) return;
    // Compiles (a declared function may be defined in another shader of the program), but nothing defines it.
    auto [code, err] = render_with_texture_shader("gl-bad-link", "vec3 albedo_defined_nowhere(vec2 uv);\n"
                                                                 "vec3 diffuse_albedo(vec2 uv) { return albedo_defined_nowhere(uv); }\n");
    CAPTURE(err);
    CHECK(code == 5);
    CHECK(err.find("does not link") != std::string::npos);
    CHECK(err.find("albedo_defined_nowhere") != std::string::npos);  // the info log names it
}

TEST_CASE("run reports gl's counters with its programs' compile time, and renders no AOVs", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-counters");
    auto r = test::run_rastertruth("run " + scene_file("fig15_11_shadow_mapping") + small +
                                       " --renderers raster,gl --repeat 2 -o " + (dir / "out").string(),
                                   dir);
    REQUIRE(r.exit_code == 0);
    std::ifstream in(dir / "out" / "report.json");
    nlohmann::json counters = nlohmann::json::parse(in)["renderers"]["gl"]["counters"];
    CAPTURE(counters.dump());
    CHECK(counters["passes.shadow"] == 6);
    CHECK(counters["passes.main"] == 1);
    // built in the warm-up, reused by the timed runs, reported by each
    CHECK(counters["gl.compile_us"].get<std::uint64_t>() > 0);
    CHECK(counters["gl.cpu_us.main"].get<std::uint64_t>() > 0);
    Image gl = read_image((dir / "out" / "gl.exr").string());
    CHECK(gl.aovs.empty());  // nothing compares gl's AOVs: run renders none
}

TEST_CASE("an EGL device beyond the devices, a negative index or a word exits 4 naming --gl-device", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-device");
    for (const char* device : {"99", "banana", "-1"}) {
        CAPTURE(device);
        auto r = test::run_rastertruth("render " + scene_file("fig15_11_shadow_mapping") +
                                           " --set camera.width=16 --set camera.height=12 --repeat 1 --renderer gl"
                                           " --gl-device " + device + " -o " + (dir / "x.exr").string(),
                                       dir);
        CHECK(r.exit_code == 4);
        CHECK(r.err.find("--gl-device") != std::string::npos);
        CHECK_FALSE(std::filesystem::exists(dir / "x.exr"));
    }
}

TEST_CASE("run records gl's context, timings, metrics per mask and parity with the raster", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-report");
    auto r = test::run_rastertruth("run " + scene_file("fig15_11_shadow_mapping") +
                                       " --set camera.width=48 --set camera.height=36 --renderers raster,gl --repeat 2 -o " +
                                       (dir / "out").string(),
                                   dir);
    REQUIRE(r.exit_code == 0);
    std::ifstream in(dir / "out" / "report.json");
    nlohmann::json report = nlohmann::json::parse(in);
    const nlohmann::json& gl = report["renderers"]["gl"];
    CHECK(gl["context"]["GL_RENDERER"].get<std::string>() != "");
    CHECK(gl["context"]["GL_VERSION"].get<std::string>().find("Core Profile") != std::string::npos);
    CHECK(gl["context"]["device"] == "surfaceless");
    CHECK(gl["time_stats"]["passes"]["main"]["samples"].size() == 2);  // --repeat 2 after the warm-up
    CHECK(gl["time_ms"]["passes"]["shadow"].get<double>() > 0.0);
    CHECK(report["metrics"]["gl"]["masks"].contains("shadow"));
    const nlohmann::json& parity = report["parity"]["gl_vs_raster"];
    CHECK(parity["reference"] == "raster");
    CHECK(parity["all"]["ssim"].get<double>() >= 0.99);
    CHECK(parity["masks"].contains("shadow_boundary"));
}

TEST_CASE("check --renderer gl compares gl with the truth and writes each case's report", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-check");
    std::ofstream(dir / "suite.json")
        << R"({"suite": "t", "cases": [{"name": "shadow", "scene": ")" << scene_file("fig15_11_shadow_mapping")
        << R"(", "set": ["camera.width=48", "camera.height=36"], "fail": {"ssim": 0.5}}]})";
    auto r = test::run_rastertruth("check " + (dir / "suite.json").string() + " --renderer gl --repeat 1 -o " +
                                       (dir / "out").string(),
                                   dir);
    CAPTURE(r.out, r.err);
    REQUIRE(r.exit_code == 0);
    std::ifstream in(dir / "out" / "shadow" / "report.json");
    nlohmann::json report = nlohmann::json::parse(in);
    CHECK(report["approximation"] == "gl");
    CHECK(report["renderers"]["gl"]["counters"]["passes.shadow"] == 6);
    CHECK_FALSE(report["renderers"].contains("raster"));
    std::string html = test::slurp(dir / "out" / "shadow" / "report.html");
    CHECK(html.find("gl (approximation)") != std::string::npos);
    CHECK(html.find("6 depth passes") != std::string::npos);  // the prose reads gl's counters
}

TEST_CASE("sweep --renderer gl names its time columns after gl", "[gl]") {
    if (!test::have_gl()) return;
    auto dir = test::temp_dir("gl-sweep");
    auto r = test::run_rastertruth("sweep " + scene_file("fig15_1_basic_texturing") +
                                       " --renderer gl --set camera.width=48 --set camera.height=36 --repeat 1"
                                       " --vary materials.0.filter=nearest,bilinear -o " + (dir / "s").string(),
                                   dir);
    REQUIRE(r.exit_code == 0);
    std::string csv = test::slurp(dir / "s" / "sweep.csv");
    std::string header = csv.substr(0, csv.find('\n'));
    CAPTURE(header);
    CHECK(header.find("gl.total_ms") != std::string::npos);
    CHECK(header.find("gl.main_ms") != std::string::npos);
    CHECK(header.find("raster.total_ms") == std::string::npos);
    CHECK(header.find("truth.total_ms") != std::string::npos);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 3);  // header and two points
}
