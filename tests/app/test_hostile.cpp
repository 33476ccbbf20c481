// The bad-input catalogue (issue 14): hostile files, keys and faults, each ending in exit 4 with a message that
// names the file or key, and nothing written where the output would go.
#include "app/isolated.h"
#include "app/output_lock.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/temp_files.h"
#include "run_command.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <poll.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <sys/wait.h>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using rt::test::run_rastertruth;
using rt::test::temp_dir;

namespace {

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

const std::string small_scene_body = R"("objects": [{"type": "sphere"}], "lights": [{"type": "point"}])";

std::string scene_with_camera(const std::string& camera) {
    return R"({"camera": {"width": 16, "height": 16, )" + camera + "}, " + small_scene_body + "}";
}

// Runs `run SCENE -o DIR/out ARGS`; checks exit 4, that stderr names `key`, and that DIR/out holds nothing.
void expect_input_error(const fs::path& dir, const std::string& scene, const std::string& key,
                        const std::string& args = "") {
    auto r = run_rastertruth("run " + scene + " -o " + (dir / "out").string() + " " + args, dir);
    INFO(r.err);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains(key));
    CHECK_FALSE(fs::exists(dir / "out"));
}

// A minimal glTF with one triangle whose POSITION accessor and bufferView take the given fields.
std::string gltf_triangle(const std::string& accessor_extra, const std::string& view_extra) {
    // 36 bytes: three vec3 of float, base64 of zeros
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"}],
      "bufferViews": [{"buffer": 0, )" + view_extra + R"(}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", )" + accessor_extra + "}]}";
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::string png_chunk(const std::string& type, const std::string& data) {
    return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}

// A PNG of a few dozen bytes whose header claims `size` x `size` RGB pixels (no pixel data follows).
std::string png_header_only(std::uint32_t size) {
    std::string ihdr = be32(size) + be32(size) + std::string{8, 2, 0, 0, 0};
    const std::string idat("\x78\x9c\x63\x00\x00\x00\x01\x00\x01", 9);  // zlib of one zero byte
    return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", idat) + png_chunk("IEND", "");
}

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) v |= std::uint8_t(bytes[i + 2]);
        for (std::size_t k = 0; k < 4; ++k) out += i + k <= bytes.size() ? digits[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

// `rastertruth ARGS` started in the background (stdout and stderr into DIR/o.txt and DIR/e.txt); its pid.
pid_t spawn_rastertruth(const std::string& args, const fs::path& dir) {
    const std::string cmd = "exec " RT_BINARY " " + args + " >" + (dir / "o.txt").string() + " 2>" +
                            (dir / "e.txt").string() + " </dev/null";
    const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
    pid_t pid = 0;
    REQUIRE(::posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) == 0);
    return pid;
}

// The first child process of `pid` (waiting up to a minute for one), or 0.
pid_t first_child(pid_t pid) {
    const fs::path list = "/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children";
    for (int i = 0; i < 60000; ++i) {
        long child = 0;
        if (std::ifstream(list) >> child) return pid_t(child);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return 0;
}

int wait_status(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

} // namespace

TEST_CASE("glTF offsets near 2^64 are an input error, not a read outside the buffer", "[hostile]") {
    auto dir = temp_dir("hostile-gltf-overflow");
    write_text(dir / "view.gltf", gltf_triangle(R"("count": 3)", R"("byteOffset": 18446744073709551600, "byteLength": 36)"));
    expect_input_error(dir, (dir / "view.gltf").string(), "meshes.0.primitives.0.attributes.POSITION");
    write_text(dir / "acc.gltf", gltf_triangle(R"("count": 3, "byteOffset": 18446744073709551604)", R"("byteLength": 36)"));
    expect_input_error(dir, (dir / "acc.gltf").string(), "reads past the end of its bufferView");
    write_text(dir / "count.gltf", gltf_triangle(R"("count": 768614336404564650)", R"("byteLength": 36)"));
    expect_input_error(dir, (dir / "count.gltf").string(), "reads past the end of its bufferView");
    write_text(dir / "huge.gltf", gltf_triangle(R"("count": 4611686018427387904)", R"("byteLength": 36)"));
    expect_input_error(dir, (dir / "huge.gltf").string(), "reads past the end of its bufferView");
    std::string zeros = gltf_triangle(R"("count": 4611686018427387904)", R"("byteLength": 36)");
    zeros.replace(zeros.find(R"("bufferView": 0, )"), 17, "");  // an accessor of zeros: only the budget bounds it
    write_text(dir / "zeros.gltf", zeros);
    expect_input_error(dir, (dir / "zeros.gltf").string(), "memory budget");
}

TEST_CASE("camera values that would give Embree invalid rays are rejected naming the key", "[hostile]") {
    auto dir = temp_dir("hostile-camera");
    const std::array<std::pair<const char*, const char*>, 7> cases{{
        {R"("near": 1e-6)", "camera.near"},
        {R"("near": 1e-5, "far": 1, "eye": [0, 0, 1e6])", "camera.near"},
        {R"("far": 1e8)", "camera.far"},
        {R"("fov_y_deg": 179.9999)", "camera.fov_y_deg"},
        {R"("eye": [0, 0, 1e-30])", "camera.target"},
        {R"("eye": [0, 0, 5], "up": [0, 1e-9, 1])", "camera.up"},
        {R"("eye": [0, 0, 1e30])", "camera.eye.2"},
    }};
    for (const auto& [camera, key] : cases) {
        write_text(dir / "cam.json", scene_with_camera(camera));
        expect_input_error(dir, (dir / "cam.json").string(), key);
    }
}

TEST_CASE("the widest accepted camera renders with finite rays", "[hostile]") {
    auto dir = temp_dir("hostile-camera-ok");
    write_text(dir / "cam.json", scene_with_camera(R"("near": 1, "far": 1e6, "fov_y_deg": 179)"));
    auto r = run_rastertruth("run " + (dir / "cam.json").string() + " -o " + (dir / "out").string(), dir);
    INFO(r.err);
    CHECK(r.exit_code <= 2);
    CHECK(fs::exists(dir / "out" / "truth.exr"));
}

TEST_CASE("nesting deeper than 256 levels is an input error, in a scene, a --set value and a glTF", "[hostile]") {
    auto dir = temp_dir("hostile-depth");
    const std::size_t deep = 100000;
    write_text(dir / "deep.json", std::string(deep, '[') + std::string(deep, ']'));
    expect_input_error(dir, (dir / "deep.json").string(), "deeper than 256");
    write_text(dir / "ok.json", scene_with_camera(R"("near": 0.1)"));
    const std::size_t deep_arg = 30000;  // one argument is at most 128 KiB (MAX_ARG_STRLEN)
    write_text(dir / "set.txt", "camera.eye=" + std::string(deep_arg, '[') + std::string(deep_arg, ']'));
    expect_input_error(dir, (dir / "ok.json").string(), "camera.eye", "--set \"$(cat " + (dir / "set.txt").string() + ")\"");
    std::string nodes;
    for (std::size_t i = 0; i < deep; ++i) nodes += (i ? ",{\"children\":[" : "{\"children\":[") + std::to_string(i + 1) + "]}";
    nodes += ",{}";
    write_text(dir / "chain.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [)" + nodes + "]}");
    expect_input_error(dir, (dir / "chain.gltf").string(), "deeper than 256");
}

TEST_CASE("devices, FIFOs and folders are not read as inputs", "[hostile]") {
    auto dir = temp_dir("hostile-files");
    REQUIRE(::mkfifo((dir / "fifo.png").c_str(), 0600) == 0);
    auto texture = [&](const std::string& file) {
        return R"({"camera": {"width": 16, "height": 16}, "textures": [{"name": "t", "type": "image", "file": ")" + file +
               R"("}], "materials": [{"name": "m", "diffuse_texture": "t"}], "objects": [{"type": "sphere", "material": "m"}]})";
    };
    write_text(dir / "zero.json", texture("/dev/zero"));
    expect_input_error(dir, (dir / "zero.json").string(), "textures.0.file");
    write_text(dir / "fifo.json", texture("fifo.png"));
    expect_input_error(dir, (dir / "fifo.json").string(), "not a regular file");
    write_text(dir / "env.json", R"({"camera": {"width": 16, "height": 16}, "environment": {"image": "fifo.png"}})");
    expect_input_error(dir, (dir / "env.json").string(), "not a regular file");
    fs::create_directories(dir / "x.gltf");
    expect_input_error(dir, (dir / "x.gltf").string(), "is a directory");
    auto r = run_rastertruth("compare /dev/zero " + (dir / "fifo.png").string(), dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains("/dev/zero") && Contains("not a regular file"));
}

TEST_CASE("names longer than the system allows are no such file, not an internal error", "[hostile]") {
    // fuzz_suite's crash: a case's scene of 900 characters made std::filesystem::exists throw (ENAMETOOLONG).
    auto dir = temp_dir("hostile-long-names");
    const std::string long_name(900, 's');
    write_text(dir / "suite.json", R"({"cases": [{"name": "long", "scene": ")" + long_name + R"(", "fail": {"rmse": 1}}]})");
    auto r = run_rastertruth("check " + (dir / "suite.json").string() + " --junit " + (dir / "junit.xml").string(), dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.out, Contains("no such file"));
    CHECK(fs::exists(dir / "junit.xml"));
    expect_input_error(dir, long_name, "no built-in scene");
    write_text(dir / "gltf.json", R"({"camera": {"width": 16, "height": 16}, "objects": [{"type": "gltf", "file": ")" +
                                      long_name + R"(.gltf"}]})");
    expect_input_error(dir, (dir / "gltf.json").string(), "objects.0.file");
    r = run_rastertruth("check " + long_name + ".json", dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains("cannot read suite file"));
}

TEST_CASE("sizes over the memory budget are refused before anything is allocated", "[hostile]") {
    auto dir = temp_dir("hostile-memory");
    write_text(dir / "big.png", png_header_only(20000));
    CHECK(fs::file_size(dir / "big.png") < 80);
    auto r = run_rastertruth("compare " + (dir / "big.png").string() + " " + (dir / "big.png").string() + " --max-memory 1G", dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains("big.png") && Contains("memory budget"));
    write_text(dir / "huge.png", png_header_only(100000));
    r = run_rastertruth("compare " + (dir / "huge.png").string() + " " + (dir / "huge.png").string(), dir);
    CHECK(r.exit_code == 4);
    write_text(dir / "tex.json", R"({"textures": [{"name": "t", "type": "checkerboard", "resolution": 16384}]})");
    expect_input_error(dir, (dir / "tex.json").string(), "textures.0.resolution", "--max-memory 4G");
    write_text(dir / "env.json", R"({"environment": {"image": "x.exr", "size": 8192}})");
    expect_input_error(dir, (dir / "env.json").string(), "environment.size", "--max-memory 4G");
    expect_input_error(dir, (dir / "env.json").string(), "--max-memory", "--max-memory 12X");
}

TEST_CASE("an image inside a glTF is checked against the memory budget before it is decoded", "[hostile]") {
    auto dir = temp_dir("hostile-gltf-image");
    auto gltf = [](const std::string& mime, const std::string& bytes) {
        return R"({"asset": {"version": "2.0"}, "images": [{"uri": "data:)" + mime + ";base64," + base64(bytes) + R"("}],
          "textures": [{"source": 0}], "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]})";
    };
    write_text(dir / "big.gltf", gltf("image/png", png_header_only(20000)));
    CHECK(fs::file_size(dir / "big.gltf") < 400);
    // 20000 x 20000 x 48 bytes = 19.2 GB to decode and convert: refused under any budget below that
    expect_input_error(dir, (dir / "big.gltf").string(), "images.0", "--max-memory 8G");
    expect_input_error(dir, (dir / "big.gltf").string(), "memory budget", "--max-memory 8G");
    write_text(dir / "bmp.gltf", gltf("image/bmp", "BM" + std::string(60, '\0')));
    expect_input_error(dir, (dir / "bmp.gltf").string(), "neither PNG nor JPEG");
    write_text(dir / "cut.gltf", gltf("image/png", png_header_only(16).substr(0, 20)));  // cut inside IHDR
    expect_input_error(dir, (dir / "cut.gltf").string(), "no readable png header");
    // an image in a bufferView far past its 36-byte buffer: tinygltf would hand over that pointer unchecked
    write_text(dir / "view.gltf", R"({"asset": {"version": "2.0"}, "images": [{"bufferView": 0, "mimeType": "image/png"}],
      "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"}],
      "bufferViews": [{"buffer": 0, "byteOffset": 1000000000000, "byteLength": 64}]})");
    expect_input_error(dir, (dir / "view.gltf").string(), "reads past the end of buffer 0");
    write_text(dir / "small.gltf", gltf("image/png", png_header_only(16)));  // a header that fits, bad data
    auto r = run_rastertruth("run " + (dir / "small.gltf").string() + " -o " + (dir / "out").string(), dir);
    INFO(r.err);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, !Contains("memory budget"));
}

TEST_CASE("input errors that used to be reported as internal exit 4", "[hostile]") {
    auto dir = temp_dir("hostile-exit4");
    write_text(dir / "big.json", R"({"camera": {"near": 1e400}})");
    expect_input_error(dir, (dir / "big.json").string(), "big.json");
    write_text(dir / "a.png", png_header_only(16));
    auto r = run_rastertruth("compare " + (dir / "a.png").string() + " " + (dir / "a.png").string() + " --ppd 1e10", dir);
    CHECK(r.exit_code == 4);
    CHECK_THAT(r.err, Contains("--ppd"));
    expect_input_error(dir, "fig15_1_basic_texturing", "-o", "-o ''");
}

TEST_CASE("light and mirror names never reach file names raw", "[hostile]") {
    auto dir = temp_dir("hostile-names");
    fs::create_directories(dir / "x");
    write_text(dir / "names.json", R"({"camera": {"width": 16, "height": 16}, "objects": [{"type": "plane"}],
      "lights": [{"name": "x/../..", "type": "spot", "position": [0, 3, 0], "cast_shadows": true, "shadow": {"map_size": 16}},
                 {"name": "x/../..", "type": "spot", "position": [1, 3, 0], "cast_shadows": true, "shadow": {"map_size": 16}}]})");
    auto r = run_rastertruth("run " + (dir / "names.json").string() + " -o " + (dir / "out").string(), dir);
    INFO(r.err);
    REQUIRE(r.exit_code <= 2);
    CHECK(fs::exists(dir / "out" / "shadow_map_0_x______.exr"));
    CHECK(fs::exists(dir / "out" / "shadow_map_1_x______.exr"));
    int outside = 0;
    for (const auto& e : fs::directory_iterator(dir)) outside += e.path().extension() == ".exr";
    CHECK(outside == 0);
}

TEST_CASE("a full file system is exit 4 naming the file, with no file half written", "[hostile]") {
    auto dir = temp_dir("hostile-full");
    write_text(dir / "s.json", scene_with_camera(R"("near": 0.1)"));
    // RLIMIT_FSIZE of 8 KiB: every larger write(2) fails (EFBIG), as on a full disk (ENOSPC)
    std::string cmd = "ulimit -f 8; " RT_BINARY " run " + (dir / "s.json").string() + " -o " + (dir / "out").string() +
                      " >" + (dir / "o.txt").string() + " 2>" + (dir / "e.txt").string();
    fs::remove_all(dir / "out");
    int status = std::system(("bash -c '" + cmd + "'").c_str());
    std::string err = rt::test::slurp(dir / "e.txt");
    INFO(err);
    CHECK(WEXITSTATUS(status) == 4);
    CHECK_THAT(err, Contains("cannot write") && Contains("(EFBIG)") && Contains(dir.string()));
    for (const auto& e : fs::directory_iterator(dir / "out")) {
        INFO(e.path());
        CHECK(e.path().string().find(".tmp-") == std::string::npos);
        CHECK(e.path().filename() != ".rastertruth.lock");
        CHECK(fs::file_size(e.path()) > 0);
    }
}

TEST_CASE("a second run into a locked output folder is refused", "[hostile]") {
    auto dir = temp_dir("hostile-lock");
    {
        rt::OutputLock held(dir.string());
        CHECK(fs::exists(dir / ".rastertruth.lock"));
        CHECK_THROWS_AS(rt::OutputLock(dir.string()), rt::InputError);
    }
    CHECK_FALSE(fs::exists(dir / ".rastertruth.lock"));  // removed when the run ends
    rt::OutputLock later(dir.string());
    CHECK(fs::exists(dir / ".rastertruth.lock"));
}

TEST_CASE("maps an earlier run left in the folder are removed and report.json lists this run's files", "[hostile]") {
    auto dir = temp_dir("hostile-stale");
    fs::create_directories(dir / "out");
    write_text(dir / "out" / "reflection_map_sphere.exr", "stale");
    write_text(dir / "out" / "notes.txt", "mine");
    write_text(dir / "s.json", scene_with_camera(R"("near": 0.1)"));
    auto r = run_rastertruth("run " + (dir / "s.json").string() + " -o " + (dir / "out").string(), dir);
    REQUIRE(r.exit_code <= 2);
    CHECK_FALSE(fs::exists(dir / "out" / "reflection_map_sphere.exr"));
    CHECK(fs::exists(dir / "out" / "notes.txt"));
    CHECK_FALSE(fs::exists(dir / "out" / ".rastertruth.lock"));
    CHECK_THAT(rt::test::slurp(dir / "out" / "report.json"), Contains("\"files\"") && Contains("\"truth.exr\""));
}

TEST_CASE("temporary files are removed when a signal ends the run", "[hostile]") {
    auto dir = temp_dir("hostile-temp");
    write_text(dir / "a.tmp-1", "partial");
    int slot = rt::remember_temp_file((dir / "a.tmp-1").string());
    REQUIRE(slot >= 0);
    rt::remove_temp_files_now();
    rt::forget_temp_file(slot);
    CHECK_FALSE(fs::exists(dir / "a.tmp-1"));
}

TEST_CASE("a real SIGINT in the middle of writing leaves no temporary file and ends the run by SIGINT", "[hostile]") {
    auto dir = temp_dir("hostile-sigint");
    write_text(dir / "s.json", R"({"camera": {"width": 1024, "height": 1024}, )" + small_scene_body + "}");
    fs::create_directories(dir / "out");
    int watch = ::inotify_init1(IN_CLOEXEC);
    REQUIRE(watch >= 0);
    REQUIRE(::inotify_add_watch(watch, (dir / "out").c_str(), IN_CREATE) >= 0);
    pid_t pid = spawn_rastertruth("run " + (dir / "s.json").string() + " -o " + (dir / "out").string() + " --repeat 1", dir);
    // The signal goes out as soon as the first temporary of an atomic write appears, while it is being written.
    bool seen = false;
    alignas(inotify_event) char buf[4096];
    pollfd p{watch, POLLIN, 0};
    while (!seen && ::poll(&p, 1, 120000) > 0) {
        ssize_t n = ::read(watch, buf, sizeof buf);
        for (ssize_t at = 0; at < n && !seen;) {
            const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
            seen = e->len > 0 && std::string(e->name).find(".tmp-") != std::string::npos;
            at += ssize_t(sizeof(inotify_event) + e->len);
        }
    }
    ::close(watch);
    REQUIRE(seen);
    ::kill(pid, SIGINT);
    int status = wait_status(pid);
    INFO(rt::test::slurp(dir / "e.txt"));
    CHECK(WIFSIGNALED(status));  // the documented end of an interrupted run: by SIGINT (a shell shows 130)
    CHECK(WTERMSIG(status) == SIGINT);
    for (const auto& e : fs::directory_iterator(dir / "out")) {  // only complete files under final names
        INFO(e.path());
        CHECK(e.path().string().find(".tmp-") == std::string::npos);
        CHECK(e.path().filename() != ".rastertruth.lock");
        const std::string ext = e.path().extension().string();
        if (ext == ".exr" || ext == ".png") CHECK_NOTHROW(rt::read_image(e.path().string()));
        if (ext == ".json") CHECK_NOTHROW(nlohmann::json::parse(rt::test::slurp(e.path())));
    }
}

TEST_CASE("a full tmpfs (ENOSPC) is exit 4 naming the file, with no file half written", "[hostile]") {
    auto dir = temp_dir("hostile-enospc");
    write_text(dir / "s.json", scene_with_camera(R"("near": 0.1)"));
    // A 16 KiB tmpfs mounted in a user and mount namespace of its own: no root needed, gone when the run ends,
    // so the listing is taken inside it.
    const fs::path mnt = dir / "mnt";
    fs::create_directories(mnt);
    write_text(dir / "full.sh", "mount -t tmpfs -o size=16k tmpfs " + mnt.string() + " || exit 99\n" + "touch " +
                                    (dir / "mounted").string() + "\n" RT_BINARY " run " + (dir / "s.json").string() +
                                    " -o " + (mnt / "out").string() + " >" + (dir / "o.txt").string() + " 2>" +
                                    (dir / "e.txt").string() + "\nrc=$?\nfind " + mnt.string() +
                                    " -type f -printf '%s %p\\n' >" + (dir / "ls.txt").string() + "\nexit $rc\n");
    int status = std::system(("unshare --user --map-root-user --mount sh " + (dir / "full.sh").string()).c_str());
    if (!fs::exists(dir / "mounted")) {
        WARN("no user namespaces here (unshare or mount failed): the tmpfs ENOSPC case did not run");
        return;
    }
    std::string err = rt::test::slurp(dir / "e.txt");
    INFO(err);
    CHECK(WEXITSTATUS(status) == 4);
    CHECK_THAT(err, Contains("cannot write") && Contains("(ENOSPC)") && Contains((dir / "mnt" / "out").string()));
    std::istringstream listing(rt::test::slurp(dir / "ls.txt"));
    std::size_t size = 0;
    std::string path;
    int files = 0;
    while (listing >> size >> path) {
        INFO(path);
        ++files;
        CHECK(path.find(".tmp-") == std::string::npos);
        CHECK(fs::path(path).filename() != ".rastertruth.lock");
        CHECK(size > 0);
    }
    CHECK(files >= 1);  // the files written before the disk filled, each complete
}

TEST_CASE("a child's crash is reported as how it died, and its result otherwise", "[hostile]") {
    rt::IsolatedResult ok = rt::run_isolated([] { return std::string("result"); });
    CHECK(ok.finished);
    CHECK(ok.output == "result");
    rt::IsolatedResult crash = rt::run_isolated([]() -> std::string {
        std::signal(SIGSEGV, SIG_DFL);  // Catch's own handler would report the crash as this test's failure
        std::raise(SIGSEGV);
        return "never";
    });
    CHECK_FALSE(crash.finished);
    CHECK(crash.signal == SIGSEGV);
    CHECK(crash.failure == "killed by signal 11 (SIGSEGV)");
    CHECK(crash.output.empty());
    rt::IsolatedResult thrown = rt::run_isolated([]() -> std::string { throw 42; });
    CHECK_FALSE(thrown.finished);
    CHECK_THAT(thrown.failure, Contains("exited with status 70"));
}

TEST_CASE("a check case that crashes is a JUnit <error> and the other cases still run", "[hostile]") {
    auto dir = temp_dir("hostile-check-crash");
    write_text(dir / "suite.json", R"({"suite": "crash", "cases": [
      {"name": "crashes", "scene": "fig15_1_basic_texturing", "set": ["camera.width=512", "camera.height=512"]},
      {"name": "runs", "scene": "fig15_1_basic_texturing", "set": ["camera.width=32", "camera.height=32"]}]})");
    pid_t pid = spawn_rastertruth("check " + (dir / "suite.json").string() + " --junit " + (dir / "junit.xml").string() +
                                      " --repeat 3",
                                  dir);
    pid_t child = first_child(pid);  // the first case's process: crashed from outside, as a segfault would
    REQUIRE(child > 0);
    ::kill(child, SIGSEGV);
    int status = wait_status(pid);
    const std::string out = rt::test::slurp(dir / "o.txt");
    INFO(out << rt::test::slurp(dir / "e.txt"));
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 5);
    // "killed by signal 11 (SIGSEGV)"; under ASan its handler turns the signal into an abort (SIGABRT)
    CHECK_THAT(out, Contains("the case ended without a result, killed by signal"));
    const std::string junit = rt::test::slurp(dir / "junit.xml");
    CHECK_THAT(junit, Contains("tests=\"2\" failures=\"0\" errors=\"1\""));
    CHECK_THAT(junit, Contains("name=\"crashes\"") && Contains("<error "));
    CHECK_THAT(junit, Contains("name=\"runs\"") && Contains("<system-out>"));
}
