// sweep.csv columns and cells from a hand-made table; sweep.json round trip; merging parts.
#include "app/sweep/sweep_merge.h"
#include "app/sweep/sweep_plots.h"
#include "app/sweep/sweep_table.h"
#include "core/error.h"

#include <catch2/catch.hpp>

using namespace rt;
using json = nlohmann::json;

namespace {

SweepRow row(int point, std::vector<std::string> values, double ms, double rmse, bool with_mask) {
    json masks = json::object();
    if (with_mask) masks["shadow"] = {{"rmse", rmse * 2}};
    return {point, values, point % 2, {ms, {{"main", ms - 1}}}, {100.0, {{"bvh_build", 10.0}, {"primary_rays", 90.0}}},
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

TEST_CASE("sweep.csv: identity, times, then every metric overall and per mask", "[sweep][table]") {
    std::vector<std::string> expected = {"point", "raster.interpolation", "materials.0.filter", "truth_config",
                                         "raster.main_ms", "raster.total_ms", "truth.bvh_build_ms",
                                         "truth.primary_rays_ms", "truth.total_ms", "all.max_at.x", "all.max_at.y",
                                         "all.psnr", "all.rmse", "masks.shadow.rmse"};
    CHECK(csv_columns(table()) == expected);
    std::string csv = sweep_csv(table());
    CHECK(csv.substr(0, csv.find('\n')) ==
          "point,raster.interpolation,materials.0.filter,truth_config,raster.main_ms,raster.total_ms,"
          "truth.bvh_build_ms,truth.primary_rays_ms,truth.total_ms,all.max_at.x,all.max_at.y,all.psnr,all.rmse,"
          "masks.shadow.rmse");
    // Numbers as JSON writes them (5.0); row 1: a quoted value, a null psnr and an absent mask are empty cells.
    CHECK(csv.find("\n1,perspective,\"a,b\",1,5.0,6.0,10.0,90.0,100.0,3,4,,0.2,\n") != std::string::npos);
    CHECK(csv.find("\n0,perspective,nearest,0,4.0,5.0,10.0,90.0,100.0,3,4,,0.1,0.2\n") != std::string::npos);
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
    // (ms, rmse): 0 (5, .1), 1 (6, .2), 2 (4, .3), 3 (7, .05): 1 is dominated by 0.
    CHECK(fronts["all.rmse"] == json::array({2, 0, 3}));
    // masks.shadow.rmse is absent in row 1, which is therefore not on its front: 2 (4, .6), 0 (5, .2), 3 (7, .1).
    CHECK(fronts["masks.shadow.rmse"] == json::array({2, 0, 3}));
    CHECK(sweep_plots(table()).size() == 2 * (1 + 2));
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
