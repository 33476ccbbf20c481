// report.html in a real browser: headless Chromium loads it, takes a screenshot, and the page's own script
// reports that every image decoded and no script error happened (it sets the title and a status element).
// The gl renderer's section (its image, error map, GLSL and parity with the raster) is there only when gl ran.
#include "tests/app/run_command.h"

#include <catch2/catch.hpp>

#include <cstdlib>

namespace fs = std::filesystem;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

const char* chromium = "/usr/bin/chromium";

std::string chromium_command(const fs::path& profile, const std::string& mode, const fs::path& html,
                             const std::string& fragment = "") {
    return std::string(chromium) +
           " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
           " --disable-component-update --disable-sync --user-data-dir=" + profile.string() +
           " --window-size=1400,1000 --virtual-time-budget=5000 " + mode + " 'file://" + html.string() + fragment + "'";
}

// The DOM of `html` after Chromium ran its scripts.
std::string dump_dom(const fs::path& dir, const fs::path& html, const std::string& fragment = "") {
    const std::string dom = (dir / "dom.html").string();
    std::system((chromium_command(dir / "profile-dom", "--dump-dom", html, fragment) + " >" + dom + " 2>/dev/null").c_str());
    return slurp(dom);
}

// How many times `needle` occurs in `text`.
int occurrences(const std::string& text, const std::string& needle) {
    int n = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
    return n;
}

// N of the page's "images-ok N" status, or -1.
int images_ok(const std::string& dom) {
    std::size_t at = dom.find("images-ok ");
    return at == std::string::npos ? -1 : std::atoi(dom.c_str() + at + 10);
}

const std::string small = " --set camera.width=64 --set camera.height=48 --repeat 1";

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
    CHECK(text.find("id=\"gl-section\"") == std::string::npos);  // gl did not run
    CHECK(text.find("class=\"glsl\"") == std::string::npos);
}

TEST_CASE("report.html shows the gl image, error map, GLSL and parity only when gl ran", "[app][chromium][gl]") {
    if (!fs::exists(chromium)) {
        WARN("skipped: " << chromium << " is absent (install Debian's chromium; scripts/setup.sh does)");
        return;
    }
    const fs::path dir = temp_dir("chromium-gl");
    auto plain = run_rastertruth("run fig15_11_shadow_mapping -o " + (dir / "plain").string() + small, dir);
    REQUIRE(plain.exit_code == 0);
    auto run = run_rastertruth("run fig15_11_shadow_mapping --renderers raster,gl -o " + (dir / "gl").string() + small, dir);
    if (run.exit_code == 4) {
        WARN("skipped: no EGL display for the gl renderer: " << run.err);
        return;
    }
    REQUIRE(run.exit_code == 0);
    const std::string without = dump_dom(dir / "plain", dir / "plain" / "report.html");
    const std::string with = dump_dom(dir / "gl", dir / "gl" / "report.html");
    INFO(with.substr(0, 400));
    CHECK(with.find("<title>rastertruth: report ok</title>") != std::string::npos);
    CHECK(without.find("id=\"gl-section\"") == std::string::npos);
    CHECK(with.find("id=\"gl-section\"") != std::string::npos);
    // the gl image and its error map, decoded, besides the images both pages have
    CHECK(images_ok(with) == images_ok(without) + 2);
    CHECK(with.find("id=\"gl-error\"") != std::string::npos);
    // GLSL of the plan's one technique (shadow), escaped, and of no other
    CHECK(with.find("data-effect=\"shadow\"") != std::string::npos);
    CHECK(with.find("sampler2DShadow") != std::string::npos);
    CHECK(with.find("data-effect=\"reflection\"") == std::string::npos);
    CHECK(with.find("data-effect=\"texture\"") == std::string::npos);
    const std::string file = slurp(dir / "gl" / "report.html");  // as written, before the browser parses it
    CHECK(file.find("light&#39;s image") != std::string::npos);       // the shader's text escaped
    CHECK(file.find("dy &lt;= r") != std::string::npos);
    CHECK(file.find("dy <= r") == std::string::npos);
    // the sentence on the driver's rules with this run's parity numbers
    CHECK(with.find("filtering and rasterization rules may differ") != std::string::npos);
    CHECK(with.find("id=\"gl-parity\"") != std::string::npos);
    CHECK(with.find("mask shadow_boundary") != std::string::npos);
}

TEST_CASE("report.html shows the shadow map, the cube map and the masks, and a toggle shows a mask's overlay",
          "[app][chromium]") {
    if (!fs::exists(chromium)) {
        WARN("skipped: " << chromium << " is absent (install Debian's chromium; scripts/setup.sh does)");
        return;
    }
    const fs::path dir = temp_dir("chromium-products");
    auto run = run_rastertruth("run fig15_8_moved_cube --set lights.0.cast_shadows=true --heatmap-scale log -o " +
                                   (dir / "out").string() + small, dir);
    REQUIRE(run.exit_code == 0);
    const fs::path html = dir / "out" / "report.html";
    const std::string plain = dump_dom(dir, html);
    INFO(plain.substr(0, 400));
    REQUIRE(plain.find("<title>rastertruth: report ok</title>") != std::string::npos);
    // every image decoded, the new ones among them
    CHECK(images_ok(plain) == occurrences(plain, "<img "));
    for (const char* id : {"img-shadow_map_0_sun.png", "img-reflection_map_1_sphere.png", "depth-legend"})
        CHECK(plain.find(std::string("id=\"") + id + "\"") != std::string::npos);
    for (const char* file : {"shadow_map_0_sun.png", "reflection_map_1_sphere.png", "mask_mirror.png", "raster.png"})
        CHECK(fs::exists(dir / "out" / file));
    CHECK(plain.find("href=\"raster.png\"") != std::string::npos);  // a click opens the full-size image
    CHECK(plain.find("id=\"histogram\"") != std::string::npos);
    CHECK(plain.find("from the probe at (0, 1, 0)") != std::string::npos);
    CHECK(plain.find("log10 scale from 0.0001 to 1") != std::string::npos);
    // one overlay per mask on each of raster, truth, error; all hidden until toggled
    CHECK(occurrences(plain, "class=\"overlay\" data-mask=\"mirror\"") == 3);
    CHECK(plain.find("data-masks=") == std::string::npos);
    // ticking the mirror toggle (through the page's own click handler) shows its three overlays
    const std::string shown = dump_dom(dir, html, "#show=mirror");
    INFO(shown.substr(0, 400));
    CHECK(shown.find("data-masks=\"mirror\"") != std::string::npos);
    auto hidden_overlays = [](const std::string& dom, const std::string& mask) {  // overlay <img> tags with hidden
        int n = 0;
        const std::string tag = "class=\"overlay\" data-mask=\"" + mask + "\"";
        for (std::size_t at = dom.find(tag); at != std::string::npos; at = dom.find(tag, at + 1))
            if (dom.substr(at, dom.find('>', at) - at).find(" hidden") != std::string::npos) ++n;
        return n;
    };
    CHECK(hidden_overlays(plain, "mirror") == 3);
    CHECK(hidden_overlays(shown, "mirror") == 0);
    CHECK(hidden_overlays(shown, "shadow") == 3);  // other masks stay hidden
}
