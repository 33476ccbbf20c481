#include "app/sweep/sweep_plots.h"

#include "app/sweep/pareto.h"
#include "app/sweep/sweep_table.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace rt {

namespace {

using json = nlohmann::json;

bool is_error_metric(const std::string& column) {
    if (column.rfind("all.", 0) != 0 && column.rfind("masks.", 0) != 0) return false;
    std::string leaf = column.substr(column.rfind('.') + 1);
    return leaf == "rmse" || (column.find("flip") != std::string::npos && column.find("mean") != std::string::npos);
}

// A cell of a row as a number (NaN when absent or not a number).
double number_cell(const SweepTable& t, const SweepRow& r, const std::string& column) {
    for (const auto& [name, v] : row_cells(t.spec, r))
        if (name == column) return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
    return std::numeric_limits<double>::quiet_NaN();
}

std::string point_label(const SweepRow& r) { return fmt::format("{}", fmt::join(r.values, " / ")); }

// Each row's raster time (median, with its q1 .. q3 interval) and its error in `column`.
std::vector<CostError> cost_errors(const SweepTable& t, const std::string& column) {
    std::vector<CostError> out;
    for (const SweepRow& r : t.rows) {
        const TimeStats& time = r.raster.total;
        out.push_back({time.median, number_cell(t, r, column), time.q1, time.q3});
    }
    return out;
}

// A row's point: its median raster time, its error, its label and its q1 .. q3 whisker.
PlotPoint time_point(const SweepTable& t, const SweepRow& r, const std::string& column, std::string label) {
    const TimeStats& time = r.raster.total;
    return {time.median, number_cell(t, r, column), std::move(label), time.q1, time.q3};
}

// One series per value of the first varied key, each point labelled with all its values.
std::vector<PlotSeries> series_by_first_key(const SweepTable& t, const std::string& column) {
    const VaryKey& first = t.spec.vary[0];
    std::vector<PlotSeries> out;
    for (std::size_t v = 0; v < first.values.size(); ++v) {
        PlotSeries s{first.key + " = " + first.values[v], plot_color(v), {}, false, true, false};
        for (const SweepRow& r : t.rows)
            if (r.values[0] == first.values[v]) s.points.push_back(time_point(t, r, column, point_label(r)));
        out.push_back(s);
    }
    return out;
}

PlotSeries front_series(const SweepTable& t, const std::string& column) {
    std::vector<CostError> ce = cost_errors(t, column);
    PlotSeries s{"Pareto front", "#000000", {}, true, false, true};
    for (int i : pareto_front(ce)) s.points.push_back({ce[std::size_t(i)].cost, ce[std::size_t(i)].error, ""});
    return s;
}

// The truth's time of each distinct configuration among the rows (the same configuration keeps its first time).
std::vector<PlotMarkLine> truth_lines(const SweepTable& t) {
    std::map<int, double> ms;
    for (const SweepRow& r : t.rows) ms.emplace(r.truth_config, r.truth.total.median);
    std::vector<PlotMarkLine> out;
    for (const auto& [config, time] : ms)
        out.push_back({time, ms.size() == 1 ? fmt::format("truth {:.3g} ms", time) : fmt::format("truth #{} {:.3g} ms", config, time),
                       "#777777"});
    return out;
}

Plot time_plot(const SweepTable& t, const std::string& column) {
    Plot p;
    p.title = column + " against " + t.spec.renderer + " time";
    p.x_label = t.spec.renderer + " time, ms (median, whiskers q1 .. q3; log scale); dashed: truth render time (median)";
    p.y_label = column;
    p.log_x = true;
    p.series = series_by_first_key(t, column);
    p.series.push_back(front_series(t, column));
    p.mark_lines = truth_lines(t);
    p.log_y = wants_log_y(p);
    if (p.log_y) p.y_label += " (log scale)";
    return p;
}

bool numeric_values(const VaryKey& v) {
    for (const std::string& s : v.values) {
        json j = json::parse(s, nullptr, false);
        if (j.is_discarded() || !j.is_number()) return false;
    }
    return true;
}

double x_of(const VaryKey& v, std::size_t i, bool numeric) { return numeric ? json::parse(v.values[i]).get<double>() : double(i); }

// The other keys' values of a row, as a series name.
std::string others_name(const SweepTable& t, const SweepRow& r, std::size_t key) {
    std::string s;
    for (std::size_t k = 0; k < t.spec.vary.size(); ++k)
        if (k != key) s += (s.empty() ? "" : ", ") + t.spec.vary[k].key + " = " + r.values[k];
    return s.empty() ? "all points" : s;
}

std::size_t value_index(const VaryKey& v, const std::string& value) {
    for (std::size_t i = 0; i < v.values.size(); ++i)
        if (v.values[i] == value) return i;
    return 0;
}

Plot parameter_plot(const SweepTable& t, const std::string& column, std::size_t key) {
    const VaryKey& v = t.spec.vary[key];
    bool numeric = numeric_values(v);
    Plot p;
    p.title = column + " against " + v.key;
    p.x_label = v.key;
    p.y_label = column;
    if (!numeric) p.categories = v.values;
    std::map<std::string, std::size_t> series_of;
    for (const SweepRow& r : t.rows) {
        std::string name = others_name(t, r, key);
        if (!series_of.count(name)) {
            series_of[name] = p.series.size();
            p.series.push_back({name, plot_color(p.series.size()), {}, true, true, false});
        }
        p.series[series_of[name]].points.push_back({x_of(v, value_index(v, r.values[key]), numeric), number_cell(t, r, column), ""});
    }
    for (PlotSeries& s : p.series)
        std::stable_sort(s.points.begin(), s.points.end(), [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
    p.log_y = wants_log_y(p);
    if (p.log_y) p.y_label += " (log scale)";
    return p;
}

} // namespace

std::vector<std::string> error_columns(const SweepTable& table) {
    std::vector<std::string> out;
    for (const std::string& c : csv_columns(table))
        if (is_error_metric(c)) out.push_back(c);
    return out;
}

std::vector<NamedPlot> sweep_plots(const SweepTable& table) {
    std::vector<NamedPlot> out;
    for (const std::string& column : error_columns(table)) {
        out.push_back({"time_vs_" + column, time_plot(table, column)});
        for (std::size_t k = 0; k < table.spec.vary.size(); ++k)
            out.push_back({column + "_vs_" + table.spec.vary[k].key, parameter_plot(table, column, k)});
    }
    return out;
}

json pareto_json(const SweepTable& table) {
    json out = json::object();
    for (const std::string& column : error_columns(table)) {
        json points = json::array();
        for (int i : pareto_front(cost_errors(table, column))) points.push_back(table.rows[std::size_t(i)].point);
        out[column] = points;
    }
    return out;
}

} // namespace rt
