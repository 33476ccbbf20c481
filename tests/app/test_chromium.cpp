// report.html in a real browser: headless Chromium loads it, takes a screenshot, and the page's own script
// reports that every image decoded and no script error happened (it sets the title and a status element).
#include "tests/app/run_command.h"

#include <catch2/catch.hpp>

#include <cstdlib>

namespace fs = std::filesystem;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

const char* chromium = "/usr/bin/chromium";

std::string chromium_command(const fs::path& profile, const std::string& mode, const fs::path& html) {
    return std::string(chromium) +
           " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
           " --disable-component-update --disable-sync --user-data-dir=" + profile.string() +
           " --window-size=1400,1000 --virtual-time-budget=5000 " + mode + " file://" + html.string();
}

} // namespace

TEST_CASE("report.html renders its images without script errors in headless Chromium", "[app][chromium]") {
    if (!fs::exists(chromium)) {
        WARN("skipped: " << chromium << " is absent (install Debian's chromium; scripts/setup.sh does)");
        return;
    }
    const fs::path dir = temp_dir("chromium");
    auto run = run_rastertruth("run fig15_1_basic_texturing -o " + (dir / "out").string() + " --set camera.width=64 --set camera.height=48 --repeat 1", dir);
    REQUIRE(run.exit_code == 0);
    const fs::path html = dir / "out" / "report.html";
    const std::string shot = "--screenshot=" + (dir / "shot.png").string();
    std::system((chromium_command(dir / "profile1", shot, html) + " >/dev/null 2>&1").c_str());
    CHECK(fs::exists(dir / "shot.png"));
    CHECK(fs::file_size(dir / "shot.png") > 10000);
    const std::string dom = (dir / "dom.html").string();
    std::system((chromium_command(dir / "profile2", "--dump-dom", html) + " >" + dom + " 2>/dev/null").c_str());
    const std::string text = slurp(dom);
    INFO(text.substr(0, 400));
    CHECK(text.find("<title>rastertruth: report ok</title>") != std::string::npos);
    CHECK(text.find("images-ok") != std::string::npos);
    CHECK(text.find("<title>rastertruth: script error") == std::string::npos);
}
