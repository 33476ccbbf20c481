// sweep.csv columns and cells from a hand-made table; sweep.json round trip; merging parts.
#include "app/sweep/sweep_merge.h"
#include "app/sweep/sweep_plots.h"
#include "app/sweep/sweep_table.h"
#include "core/error.h"

#include <catch2/catch.hpp>

using namespace rt;
using json = nlohmann::json;

namespace {

// Three samples m - h, m, m + h: median m, q1 m - h / 2, q3 m + h / 2 (type 7); cold 2 m.
TimeStats stats(double m, double h) {
    std::vector<double> samples = {m - h, m, m + h};
    return summarize(samples, 2 * m);
}

// Raster times around `ms` (+- 0.5: q1 .. q3 = ms -+ 0.25), truth times without spread.
SweepRow row(int point, std::vector<std::string> values, double ms, double rmse, bool with_mask) {
    json masks = json::object();
    if (with_mask) masks["shadow"] = {{"rmse", rmse * 2}};
    RenderTiming raster{3, stats(ms, 0.5), {{"main", stats(ms - 1, 0.5)}}};
    RenderTiming truth{3, stats(100.0, 0.0), {{"bvh_build", stats(10.0, 0.0)}, {"primary_rays", stats(90.0, 0.0)}}};
    return {point, values, point % 2, raster, truth,
            {{"reference", "truth"}, {"all", {{"rmse", rmse}, {"psnr", nullptr}, {"max_at", {{"x", 3}, {"y", 4}}}}}, {"masks", masks}}};
}

SweepTable table() {
    SweepTable t;
    t.spec.scene = "s.json";
    t.spec.vary = {{"raster.interpolation", {"perspective", "affine"}}, {"materials.0.filter", {"nearest", "a,b"}}};
    t.points_total = 4;
    t.truth_configs = 2;
    t.rows = {row(0, {"perspective", "nearest"}, 5, 0.1, true), row(1, {"perspective", "a,b"}, 6, 0.2, false),
              row(2, {"affine", "nearest"}, 4, 0.3, true), row(3, {"affine", "a,b"}, 7, 0.05, true)};
    return t;
}

} // namespace

TEST_CASE("sweep.csv: identity, times with their quartiles, then every metric overall and per mask", "[sweep][table]") {
    std::vector<std::string> expected = {
        "point", "raster.interpolation", "materials.0.filter", "truth_config",
        "raster.main_ms", "raster.main_q1_ms", "raster.main_q3_ms", "raster.total_ms", "raster.total_q1_ms", "raster.total_q3_ms",
        "truth.bvh_build_ms", "truth.bvh_build_q1_ms", "truth.bvh_build_q3_ms", "truth.primary_rays_ms",
        "truth.primary_rays_q1_ms", "truth.primary_rays_q3_ms", "truth.total_ms", "truth.total_q1_ms", "truth.total_q3_ms",
        "all.max_at.x", "all.max_at.y", "all.psnr", "all.rmse", "masks.shadow.rmse"};
    CHECK(csv_columns(table()) == expected);
    std::string csv = sweep_csv(table());
    CHECK(csv.substr(0, csv.find('\n')) ==
          "point,raster.interpolation,materials.0.filter,truth_config,raster.main_ms,raster.main_q1_ms,raster.main_q3_ms,"
          "raster.total_ms,raster.total_q1_ms,raster.total_q3_ms,truth.bvh_build_ms,truth.bvh_build_q1_ms,"
          "truth.bvh_build_q3_ms,truth.primary_rays_ms,truth.primary_rays_q1_ms,truth.primary_rays_q3_ms,truth.total_ms,"
          "truth.total_q1_ms,truth.total_q3_ms,all.max_at.x,all.max_at.y,all.psnr,all.rmse,masks.shadow.rmse");
    // Numbers as JSON writes them (5.0); row 1: a quoted value, a null psnr and an absent mask are empty cells.
    CHECK(csv.find("\n1,perspective,\"a,b\",1,5.0,4.75,5.25,6.0,5.75,6.25,10.0,10.0,10.0,90.0,90.0,90.0,100.0,100.0,"
                   "100.0,3,4,,0.2,\n") != std::string::npos);
    CHECK(csv.find("\n0,perspective,nearest,0,4.0,3.75,4.25,5.0,4.75,5.25,10.0,10.0,10.0,90.0,90.0,90.0,100.0,100.0,"
                   "100.0,3,4,,0.1,0.2\n") != std::string::npos);
}

TEST_CASE("sweep.json keeps every sample, the cold run and the quartiles of each time", "[sweep][table]") {
    json j = sweep_json(table());
    const json& raster = j["rows"][1]["raster"];
    CHECK(raster["total_ms"] == 6.0);
    CHECK(raster["passes_ms"]["main"] == 5.0);
    const json& total = raster["time_stats"]["total"];
    CHECK(total["samples"] == json::array({5.5, 6.0, 6.5}));
    CHECK(total["cold"] == 12.0);
    CHECK(total["q1"] == 5.75);
    CHECK(total["q3"] == 6.25);
    CHECK(total["min"] == 5.5);
    CHECK(total["max"] == 6.5);
    CHECK(raster["time_stats"]["repeat"] == 3);
    CHECK(raster["time_stats"]["passes"]["main"]["samples"] == json::array({4.5, 5.0, 5.5}));
    CHECK(j["rows"][1]["truth"]["time_stats"]["passes"]["primary_rays"]["median"] == 90.0);
}

TEST_CASE("sweep.json round-trips the table", "[sweep][table]") {
    SweepTable t = table();
    SweepTable back = table_from_json(sweep_json(t, {{"machine", {{"cpu", "x"}}}}), "sweep.json");
    CHECK(sweep_csv(back) == sweep_csv(t));
    CHECK(back.spec.vary[1].values == t.spec.vary[1].values);
    CHECK_THROWS_AS(table_from_json(json{{"rows", 1}}, "bad.json"), InputError);
}

TEST_CASE("error columns and the Pareto fronts of a table", "[sweep][plots]") {
    CHECK(error_columns(table()) == std::vector<std::string>{"all.rmse", "masks.shadow.rmse"});
    json fronts = pareto_json(table());
    // (ms, rmse): 0 (5, .1), 1 (6, .2), 2 (4, .3), 3 (7, .05), each time +- 0.25 between the quartiles: 1 is
    // dominated by 0 (5.25 < 5.75, and .1 <= .2).
    CHECK(fronts["all.rmse"] == json::array({2, 0, 3}));
    // masks.shadow.rmse is absent in row 1, which is therefore not on its front: 2 (4, .6), 0 (5, .2), 3 (7, .1).
    CHECK(fronts["masks.shadow.rmse"] == json::array({2, 0, 3}));
    CHECK(sweep_plots(table()).size() == 2 * (1 + 2));
}

TEST_CASE("a point within another's time spread stays on the front, and the plot draws the spread", "[sweep][plots]") {
    SweepTable t = table();
    t.rows[1].raster.total = stats(6.0, 2.0);  // q1 .. q3 = 5 .. 7: overlaps point 0's 4.75 .. 5.25
    CHECK(pareto_json(t)["all.rmse"] == json::array({2, 0, 1, 3}));
    std::vector<NamedPlot> plots = sweep_plots(t);
    REQUIRE(plots[0].stem == "time_vs_all.rmse");
    const PlotPoint& p1 = plots[0].plot.series[0].points[1];  // series "raster.interpolation = perspective"
    CHECK(p1.x == 6.0);
    CHECK(p1.x_lo == 5.0);
    CHECK(p1.x_hi == 7.0);
    std::string svg = plot_svg(plots[0].plot);
    CHECK(svg.find("whiskers q1 .. q3") != std::string::npos);
    CHECK(svg.find("<path d=\"M") != std::string::npos);  // a whisker
}

TEST_CASE("merge_tables orders rows by point and refuses duplicates, gaps and other sweeps", "[sweep][merge]") {
    SweepTable a = table(), b = table();
    a.rows = {a.rows[0], a.rows[2]};
    b.rows = {b.rows[3], b.rows[1]};
    a.spec.shard = {0, 2};
    b.spec.shard = {1, 2};
    SweepTable m = merge_tables({b, a}, {"b", "a"});
    CHECK(sweep_csv(m) == sweep_csv(table()));
    CHECK(m.spec.shard.count == 1);
    CHECK_THROWS_AS(merge_tables({a, a}, {"a", "a2"}), InputError);
    CHECK_THROWS_AS(merge_tables({a}, {"a"}), InputError);
    SweepTable other = b;
    other.spec.sets = {"camera.width=8"};
    CHECK_THROWS_AS(merge_tables({a, other}, {"a", "other"}), InputError);
    // A part whose point number was changed to one of the other shard's: the merge must refuse it.
    SweepTable forged = a;
    forged.rows[1].point = 3;
    try {
        merge_tables({forged, b}, {"forged", "b"});
        FAIL("a point outside its part's shard was merged");
    } catch (const InputError& e) {
        CHECK(e.file == "forged");
        CHECK_THAT(e.what(), Catch::Contains("is not of this part's shard 0/2"));
    }
}

TEST_CASE("plots switch to a log error axis when the errors span more than two decades", "[sweep][plots]") {
    Plot p;
    p.series = {{"a", "#000000", {{1, 0.001, ""}, {2, 0.4, ""}}, false, true, false}};
    CHECK(wants_log_y(p));
    p.series[0].points[0].y = 0.01;
    CHECK_FALSE(wants_log_y(p));  // 1.6 decades
    p.series[0].points[0].y = 0.0;
    CHECK_FALSE(wants_log_y(p));  // a zero error can't be drawn on a log axis
    // The hand-made table spans 0.05 .. 0.6: linear.
    for (const NamedPlot& np : sweep_plots(table())) CHECK_FALSE(np.plot.log_y);
    CHECK(plot_svg(p).find("<svg") == 0);
    Image img = plot_image(p);
    CHECK(img.width == p.width);
    CHECK(img.height == p.height);
}
