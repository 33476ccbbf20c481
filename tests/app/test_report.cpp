// report.html: self-contained and escaped.
#include "app/report_html.h"
#include "app/timing_json.h"
#include "compare/metric_table.h"

#include <catch2/catch.hpp>

namespace {

// Report images with only the four main PNGs set.
rt::ReportImages main_pngs(const char* raster, const char* truth, const char* error, const char* legend) {
    rt::ReportImages images;
    images.raster_png = raster, images.truth_png = truth, images.error_png = error, images.legend_png = legend;
    return images;
}

// The smallest report report_html() reads: one timed pass per renderer, with `effects` and `metrics`.
nlohmann::json minimal_report(const nlohmann::json& effects, const nlohmann::json& metrics) {
    return {
        {"scene", "s"}, {"width", 4}, {"height", 2}, {"triangles", 12}, {"effects", effects}, {"metrics", metrics},
        {"heatmap", {{"map", "inferno"}, {"max", 0.1}, {"quantity", "q"}}},
        {"renderers",
         {{"raster", {{"time_ms", {{"total", 1.0}, {"passes", {{"main", 1.0}}}}}, {"counters", nlohmann::json::object()}}},
          {"truth", {{"time_ms", {{"total", 2.0}, {"passes", {{"primary_rays", 2.0}}}}}, {"counters", nlohmann::json::object()}}}}},
        {"reproducibility", {{"commit", "abc"}}},
        {"parameters", nlohmann::json::object()},
    };
}

} // namespace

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
    std::string html = rt::report_html(report, main_pngs("PNG1", "PNG2", "PNG3", "PNG4"));
    CHECK(html.find("<script>alert(1)</script>") == std::string::npos);
    CHECK(html.find("&lt;script&gt;alert(1)&lt;/script&gt;") != std::string::npos);
    CHECK(html.find("data:image/png;base64,UE5HMQ==") != std::string::npos);  // "PNG1" in base64
    CHECK(html.find("section 15.1") != std::string::npos);
    CHECK(html.find("primary_rays") != std::string::npos);
    CHECK(html.find("&infin;") != std::string::npos);  // an infinite PSNR shows as infinity
    CHECK(html.find("One run per renderer") != std::string::npos);  // no time_stats: no spread columns filled
}

TEST_CASE("report.html shows each time's spread and labels estimates", "[app][report]") {
    rt::RenderTiming truth{2, rt::summarize(std::vector<double>{2.0, 4.0}, 9.0),
                           {{"primary_rays", rt::summarize(std::vector<double>{1.5, 2.5}, 7.0)},
                            {"shadow_rays", rt::summarize(std::vector<double>{0.5, 1.5}, 2.0)}}};
    nlohmann::json t = rt::render_timing_json(truth);
    CHECK(t["passes"]["shadow_rays"]["estimate"] == true);
    CHECK_FALSE(t["passes"]["primary_rays"].contains("estimate"));
    nlohmann::json report = {
        {"scene", "s"}, {"width", 4}, {"height", 2}, {"triangles", 12}, {"effects", {"shadow"}},
        {"metrics", {{"all", {{"mae", 0.5}}}}},
        {"heatmap", {{"map", "inferno"}, {"max", 0.1}, {"quantity", "q"}}},
        {"renderers",
         {{"raster", {{"time_ms", {{"total", 1.0}, {"passes", {{"main", 1.0}}}}}, {"counters", nlohmann::json::object()},
                      {"time_stats", rt::render_timing_json({2, rt::summarize(std::vector<double>{1.0, 1.0}, 3.0),
                                                             {{"main", rt::summarize(std::vector<double>{1.0, 1.0}, 3.0)}}})}}},
          {"truth", {{"time_ms", rt::median_times_json(truth)}, {"counters", nlohmann::json::object()}, {"time_stats", t}}}}},
        {"reproducibility", {{"commit", "abc"}}},
        {"parameters", nlohmann::json::object()},
    };
    std::string html = rt::report_html(report, main_pngs("PNG1", "PNG2", "PNG3", "PNG4"));
    CHECK(html.find("then 2 timed times") != std::string::npos);
    CHECK(html.find("<td>truth</td><td>total</td><td>3.00</td><td>2.50 .. 3.50</td><td>2.00 .. 4.00</td><td>9.00</td><td>2</td>") !=
          std::string::npos);
    CHECK(html.find("<td>shadow_rays</td><td>1.00</td><td>0.75 .. 1.25</td><td>0.50 .. 1.50</td><td>2.00</td><td>2</td><td>"
                    "<strong>estimate</strong>") != std::string::npos);
}

TEST_CASE("report.html's metric tables follow compare's metric table", "[app][report][metric_table]") {
    nlohmann::json all = {{"mae", 0.5}, {"rmse", 0.25}, {"psnr_peak1", 12.0}, {"ssim", 0.75}, {"hdrflip_exposures", 3}};
    nlohmann::json report = minimal_report({"texture"},
                                           {{"all", all}, {"masks", {{"texture_minified", {{"rmse", 0.125}, {"pixels", 4}}}}}});
    std::string html = rt::report_html(report, main_pngs("PNG1", "PNG2", "PNG3", "PNG4"));
    // The key-value table: every key the comparison holds, in the table's order, and no other.
    std::string kv = "<tr><th>mae</th><td>0.5</td></tr>\n<tr><th>rmse</th><td>0.25</td></tr>\n"
                     "<tr><th>psnr_peak1</th><td>12</td></tr>\n<tr><th>ssim</th><td>0.75</td></tr>\n"
                     "<tr><th>hdrflip_exposures</th><td>3</td></tr>\n</table>";
    CHECK(html.find(kv) != std::string::npos);
    // The per-mask table: one column per per_mask row, in order; a metric a mask lacks is "-".
    std::string head = "<tr><th>pixels of</th>";
    for (const std::string& k : rt::metric_keys(&rt::MetricInfo::per_mask)) head += "<th>" + k + "</th>";
    CHECK(html.find(head + "</tr>") != std::string::npos);
    CHECK(html.find("<tr><td>mask texture_minified</td><td>-</td><td>0.125</td><td>-</td>") != std::string::npos);
    CHECK(rt::metric_keys(&rt::MetricInfo::per_mask).front() == "mae");
}

TEST_CASE("report.html's error budget gives each part's MSE share of the total and no RMSE for the remainder",
          "[app][report][attribution]") {
    // Parts of a total MSE 0.004: reflection alone 0.003 (75%), shadow alone 0.0008 (20%), remainder 0.0002 (5%),
    // whose "rmse" (a difference of RMSEs) is negative and must not be shown as if it were an RMSE.
    nlohmann::json attribution = {
        {"total", {{"all", {{"mse", 0.004}}}}},
        {"remainder", {{"all", {{"mse", 0.0002}, {"rmse", -0.0035}}}}},
        {"not_attributed", nlohmann::json::array()},
        {"reflection", {{"alone_decomposed", {{"all", {{"mse", 0.003}, {"rmse", 0.0547}}}}},
                        {"removed_by_exact", {{"all", {{"mse", 0.0035}}}}},
                        {"time_ms", {{"alone", 30.0}, {"with_exact", 9.0}}}}},
        {"shadow", {{"alone_decomposed", {{"all", {{"mse", 0.0008}, {"rmse", 0.0283}}}}},
                    {"removed_by_exact", {{"all", {{"mse", 0.0001}}}}},
                    {"time_ms", {{"alone", 40.0}, {"with_exact", 56.0}}}}},
    };
    nlohmann::json report = minimal_report({"reflection", "shadow"}, {{"all", {{"rmse", 0.0632}}}});
    report["attribution"] = attribution;
    rt::ReportImages images = main_pngs("PNG1", "PNG2", "PNG3", "PNG4");
    images.attribution = {{"reflection", "A1", "E1"}, {"shadow", "A2", "E2"}};
    std::string html = rt::report_html(report, images);
    CHECK(html.find("<tr><td>reflection</td><td>0.003</td><td><span class=\"bar\" style=\"width:150px\"></span> 75.0%</td>"
                    "<td>0.0547</td><td>0.0035</td>") != std::string::npos);
    CHECK(html.find("<tr><td>shadow</td><td>0.0008</td><td><span class=\"bar\" style=\"width:40px\"></span> 20.0%</td>") !=
          std::string::npos);
    CHECK(html.find("<tr><td>remainder</td><td>0.0002</td><td><span class=\"bar\" style=\"width:10px\"></span> 5.0%</td>"
                    "<td>-</td>") != std::string::npos);
    CHECK(html.find("-0.0035") == std::string::npos);
}
