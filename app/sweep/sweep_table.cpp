#include "app/sweep/sweep_table.h"

#include "app/timing_json.h"
#include "core/error.h"

#include <set>

namespace rt {

namespace {

using json = nlohmann::json;
using Cells = std::vector<std::pair<std::string, json>>;

void flatten_into(const json& j, const std::string& prefix, Cells& out) {
    if (!j.is_object()) {
        out.emplace_back(prefix, j);
        return;
    }
    for (auto it = j.begin(); it != j.end(); ++it) flatten_into(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
}

// "<renderer>.<name>_ms" (the median), "<renderer>.<name>_q1_ms" and "<renderer>.<name>_q3_ms".
void add_time(const std::string& column, const TimeStats& s, Cells& out) {
    out.emplace_back(column + "_ms", s.median);
    out.emplace_back(column + "_q1_ms", s.q1);
    out.emplace_back(column + "_q3_ms", s.q3);
}

void add_timing(const std::string& renderer, const RenderTiming& t, Cells& out) {
    add_time(renderer + ".total", t.total, out);
    for (const auto& [pass, stats] : t.passes) add_time(renderer + "." + pass, stats, out);
}

json metric_leaves(const json& metrics) {
    json m = metrics;
    if (m.is_object()) m.erase("reference");
    return m;
}

// Column groups, in the order they appear: identity, the approximation's times (`renderer`), truth times, metrics.
int group_of(const std::string& column, const std::string& renderer) {
    if (column.rfind(renderer + ".", 0) == 0) return 1;
    if (column.rfind("truth.", 0) == 0) return 2;
    return 3;
}

std::string csv_field(const json& v) {
    if (v.is_null()) return "";
    std::string s = v.is_string() ? v.get<std::string>() : v.dump();
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q.push_back('"');
        q.push_back(c);
    }
    q.push_back('"');
    return q;
}

// {"total_ms": median, "passes_ms": {pass: median}, "time_stats": render_timing_json}.
json sweep_timing_json(const RenderTiming& t) {
    json medians = median_times_json(t);
    return {{"total_ms", medians["total"]}, {"passes_ms", medians["passes"]}, {"time_stats", render_timing_json(t)}};
}

RenderTiming timing_from(const json& j) { return render_timing_from(j.at("time_stats")); }

json row_json(const SweepSpec& spec, const SweepRow& r) {
    json values = json::object();
    for (std::size_t k = 0; k < spec.vary.size(); ++k) values[spec.vary[k].key] = r.values[k];
    return {{"point", r.point}, {"values", values}, {"truth_config", r.truth_config},
            {spec.renderer, sweep_timing_json(r.raster)}, {"truth", sweep_timing_json(r.truth)}, {"metrics", r.metrics}};
}

SweepRow row_from(const SweepSpec& spec, const json& j) {
    SweepRow r;
    r.point = j.at("point").get<int>();
    for (const VaryKey& v : spec.vary) r.values.push_back(j.at("values").at(v.key).get<std::string>());
    r.truth_config = j.at("truth_config").get<int>();
    r.raster = timing_from(j.at(spec.renderer));
    r.truth = timing_from(j.at("truth"));
    r.metrics = j.at("metrics");
    return r;
}

json spec_json(const SweepSpec& s) {
    json vary = json::array();
    for (const VaryKey& v : s.vary) vary.push_back({{"key", v.key}, {"values", v.values}});
    return {{"scene", s.scene}, {"sets", s.sets}, {"vary", vary}, {"repeat", s.repeat}, {"renderer", s.renderer},
            {"shard", {{"index", s.shard.index}, {"count", s.shard.count}}}, {"attribute", s.attribute}};
}

SweepSpec spec_from(const json& j) {
    SweepSpec s;
    s.scene = j.at("scene").get<std::string>();
    s.sets = j.at("sets").get<std::vector<std::string>>();
    for (const json& v : j.at("vary")) s.vary.push_back({v.at("key").get<std::string>(), v.at("values").get<std::vector<std::string>>()});
    s.repeat = j.at("repeat").get<int>();
    s.renderer = j.value("renderer", "raster");
    s.shard = {j.at("shard").at("index").get<int>(), j.at("shard").at("count").get<int>()};
    s.attribute = j.value("attribute", false);
    return s;
}

} // namespace

Cells flatten_json(const json& j, const std::string& prefix) {
    Cells out;
    flatten_into(j, prefix, out);
    return out;
}

Cells row_cells(const SweepSpec& spec, const SweepRow& row) {
    Cells out{{"point", row.point}};
    for (std::size_t k = 0; k < spec.vary.size(); ++k) out.emplace_back(spec.vary[k].key, row.values[k]);
    out.emplace_back("truth_config", row.truth_config);
    add_timing(spec.renderer, row.raster, out);
    add_timing("truth", row.truth, out);
    for (auto& cell : flatten_json(metric_leaves(row.metrics))) out.push_back(std::move(cell));
    return out;
}

std::vector<std::string> csv_columns(const SweepTable& table) {
    std::vector<std::string> fixed{"point"};
    for (const VaryKey& v : table.spec.vary) fixed.push_back(v.key);
    fixed.push_back("truth_config");
    std::set<std::string> seen(fixed.begin(), fixed.end());
    std::vector<std::set<std::string>> groups(4);
    for (const SweepRow& r : table.rows)
        for (const auto& [name, value] : row_cells(table.spec, r))
            if (!seen.count(name)) groups[std::size_t(group_of(name, table.spec.renderer))].insert(name);
    for (const auto& g : groups) fixed.insert(fixed.end(), g.begin(), g.end());
    return fixed;
}

std::string sweep_csv(const SweepTable& table) {
    std::vector<std::string> columns = csv_columns(table);
    std::string text;
    for (std::size_t c = 0; c < columns.size(); ++c) {
        if (c) text.push_back(',');
        text += csv_field(columns[c]);
    }
    text.push_back('\n');
    for (const SweepRow& r : table.rows) {
        Cells cells = row_cells(table.spec, r);
        std::map<std::string, json> by_name(cells.begin(), cells.end());
        for (std::size_t c = 0; c < columns.size(); ++c) {
            auto it = by_name.find(columns[c]);
            if (c) text.push_back(',');
            if (it != by_name.end()) text += csv_field(it->second);
        }
        text.push_back('\n');
    }
    return text;
}

json sweep_json(const SweepTable& table, const json& extra) {
    json rows = json::array();
    for (const SweepRow& r : table.rows) rows.push_back(row_json(table.spec, r));
    json j = {{"sweep", spec_json(table.spec)}, {"points_total", table.points_total},
              {"truth_configs", table.truth_configs}, {"rows", rows}};
    for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
    return j;
}

SweepTable table_from_json(const json& j, const std::string& file) {
    try {
        SweepTable t;
        t.spec = spec_from(j.at("sweep"));
        t.points_total = j.at("points_total").get<int>();
        t.truth_configs = j.at("truth_configs").get<int>();
        for (const json& r : j.at("rows")) t.rows.push_back(row_from(t.spec, r));
        return t;
    } catch (const json::exception& e) {
        throw InputError(file, "", std::string("not a sweep.json: ") + e.what());
    }
}

} // namespace rt
