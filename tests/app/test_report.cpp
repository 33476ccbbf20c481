// report.html: self-contained and escaped.
#include "app/report_html.h"

#include <catch2/catch.hpp>

TEST_CASE("html_escape escapes the five HTML metacharacters", "[app][report]") {
    CHECK(rt::html_escape("<b a=\"1\">'x' & y</b>") == "&lt;b a=&quot;1&quot;&gt;&#39;x&#39; &amp; y&lt;/b&gt;");
    CHECK(rt::html_escape("plain") == "plain");
}

TEST_CASE("report.html embeds its images and escapes scene strings", "[app][report]") {
    nlohmann::json report = {
        {"scene", "<script>alert(1)</script>"},
        {"width", 4},
        {"height", 2},
        {"triangles", 12},
        {"effects", {"texture"}},
        {"metrics", {{"all", {{"mae", 0.5}, {"psnr", nullptr}}}}},
        {"heatmap", {{"map", "inferno"}, {"max", 0.1}, {"quantity", "q"}}},
        {"renderers",
         {{"raster", {{"time_ms", {{"total", 1.0}, {"passes", {{"main", 1.0}}}}}, {"counters", {{"passes.main", 1}}}}},
          {"truth", {{"time_ms", {{"total", 2.0}, {"passes", {{"primary_rays", 2.0}}}}}, {"counters", {{"rays.primary", 8}}}}}}},
        {"reproducibility", {{"commit", "abc"}}},
        {"parameters", {{"name", "<x>"}}},
    };
    std::string html = rt::report_html(report, {"PNG1", "PNG2", "PNG3", "PNG4", "", ""});
    CHECK(html.find("<script>alert(1)</script>") == std::string::npos);
    CHECK(html.find("&lt;script&gt;alert(1)&lt;/script&gt;") != std::string::npos);
    CHECK(html.find("data:image/png;base64,UE5HMQ==") != std::string::npos);  // "PNG1" in base64
    CHECK(html.find("section 15.1") != std::string::npos);
    CHECK(html.find("primary_rays") != std::string::npos);
    CHECK(html.find("&infin;") != std::string::npos);  // an infinite PSNR shows as infinity
}
