// `rastertruth figures`: one page per figure of app/figure_gallery.h and an index, every image they show
// written beside them, every page with the report's explanations of its plan.
#include "app/figure_gallery.h"
#include "tests/app/run_command.h"

#include <catch2/catch.hpp>

#include <set>

namespace fs = std::filesystem;
using rt::test::run_rastertruth;
using rt::test::slurp;
using rt::test::temp_dir;

namespace {

// The src and href targets of a page that are local files (not data: URIs, not anchors).
std::vector<std::string> local_links(const std::string& html) {
    std::vector<std::string> out;
    for (const std::string attribute : {"src=\"", "href=\""})
        for (auto at = html.find(attribute); at != std::string::npos; at = html.find(attribute, at + 1)) {
            const auto begin = at + attribute.size(), end = html.find('"', begin);
            const std::string target = html.substr(begin, end - begin);
            if (end != std::string::npos && !target.empty() && target.find_first_of("#:") == std::string::npos)
                out.push_back(target);
        }
    return out;
}

} // namespace

TEST_CASE("figures writes an index and one page per figure, with no missing image", "[app][figures]") {
    const fs::path dir = temp_dir("figures");
    auto run = run_rastertruth("figures -o " + (dir / "g").string() + " --width 32 --height 24", dir);
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    const std::string index = slurp(dir / "g" / "index.html");
    std::set<std::string> figures;
    for (const rt::FigureSpec& f : rt::figure_specs()) {
        INFO("figure " << f.figure);
        figures.insert(f.figure);
        const fs::path page = dir / "g" / (f.page + ".html");
        REQUIRE(fs::exists(page));
        CHECK(index.find("href=\"" + f.page + ".html\"") != std::string::npos);
        const std::string html = slurp(page);
        CHECK(html.find("<h1>Figure " + f.figure + "</h1>") != std::string::npos);
        bool rendered = html.find("Not rendered") == std::string::npos;
        // only a scene whose shared test material is absent may go unrendered
        if (!rendered) CHECK(html.find("shared/data") != std::string::npos);
        if (rendered) {
            CHECK(html.find("raster.png") != std::string::npos);
            CHECK(html.find("class=\"effect\"") != std::string::npos);
        }
        for (const std::string& file : local_links(html)) {
            INFO("link " << file);
            CHECK(fs::exists(dir / "g" / file));
        }
    }
    for (const std::string& file : local_links(index)) {
        INFO("index link " << file);
        CHECK(fs::exists(dir / "g" / file));
    }
    // every figure of chapter 15 with a technique has a page: 15.1 to 15.11 but the photograph of 15.5
    CHECK(figures == std::set<std::string>{"15.1", "15.2", "15.3", "15.4", "15.6", "15.7", "15.8", "15.9", "15.10", "15.11"});
}
