#include "app/sweep/sweep_outputs.h"

#include "app/report_html.h"
#include "app/report_json.h"
#include "core/machine.h"
#include "app/sweep/sweep_plots.h"
#include "app/sweep/sweep_table.h"
#include "core/error.h"
#include "core/image_io.h"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>

namespace fs = std::filesystem;

namespace rt {

namespace {

std::string command_line(const SweepSpec& s) {
    std::string cmd = "rastertruth sweep " + s.scene;
    for (const std::string& set : s.sets) cmd += " --set " + set;
    for (const VaryKey& v : s.vary) cmd += fmt::format(" --vary {}={}", v.key, fmt::join(v.values, ","));
    return cmd + fmt::format(" --repeat {}", s.repeat);
}

std::string html_table(const SweepTable& t) {
    std::vector<std::string> columns = csv_columns(t);
    std::string h = "<table>\n<tr>";
    for (const std::string& c : columns) h += "<th>" + html_escape(c) + "</th>";
    h += "</tr>\n";
    for (const SweepRow& r : t.rows) {
        auto cells = row_cells(t.spec, r);
        std::map<std::string, nlohmann::json> by(cells.begin(), cells.end());
        h += "<tr>";
        for (const std::string& c : columns) {
            auto it = by.find(c);
            std::string v = it == by.end() || it->second.is_null() ? "" : it->second.is_string() ? it->second.get<std::string>()
                          : it->second.is_number_float() ? fmt::format("{:.4g}", it->second.get<double>()) : it->second.dump();
            h += "<td>" + html_escape(v) + "</td>";
        }
        h += "</tr>\n";
    }
    return h + "</table>\n";
}

std::string index_html(const SweepTable& t, const nlohmann::json& extra, const std::vector<std::string>& stems) {
    std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>rastertruth sweep</title>\n"
                    "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;font-size:12px}"
                    "td,th{border:1px solid #ccc;padding:2px 6px}img{max-width:100%}</style></head><body>\n";
    h += "<h1>Sweep: " + html_escape(t.spec.scene) + "</h1>\n<p><code>" + html_escape(command_line(t.spec)) + "</code></p>\n";
    h += fmt::format("<p>{} points, {} truth configuration(s). Machine: <code>{}</code>. Tool: <code>{}</code>.</p>\n",
                     t.points_total, t.truth_configs, html_escape(extra.value("machine", nlohmann::json()).dump()),
                     html_escape(extra.value("reproducibility", nlohmann::json()).dump()));
    h += "<p>Data: <a href=\"sweep.csv\">sweep.csv</a>, <a href=\"sweep.json\">sweep.json</a>.</p>\n";
    for (const std::string& s : stems)
        h += fmt::format("<figure><img src=\"{0}.svg\" alt=\"{0}\"><figcaption><a href=\"{0}.png\">PNG</a></figcaption></figure>\n", s);
    return h + html_table(t) + "</body></html>\n";
}

void make_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string(), "", "cannot create the output folder: " + ec.message());
}

} // namespace

std::string file_stem(const std::string& name) {
    std::string s = name;
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
    return s;
}

nlohmann::json sweep_extra_json(const SweepTable& table, int threads) {
    return {{"machine", machine_json()}, {"reproducibility", reproducibility_json(threads)}, {"pareto", pareto_json(table)}};
}

std::string write_sweep_outputs(const std::string& dir_name, const SweepTable& table, const nlohmann::json& extra) {
    const fs::path dir(dir_name);
    make_directory(dir);
    write_file_atomic((dir / "sweep.csv").string(), sweep_csv(table));
    write_file_atomic((dir / "sweep.json").string(), sweep_json(table, extra).dump(2) + "\n");
    std::vector<std::string> stems;
    for (const NamedPlot& p : sweep_plots(table)) {
        stems.push_back(file_stem(p.stem));
        write_file_atomic((dir / (stems.back() + ".svg")).string(), plot_svg(p.plot));
        write_image((dir / (stems.back() + ".png")).string(), plot_image(p.plot));
    }
    write_file_atomic((dir / "index.html").string(), index_html(table, extra, stems));
    return (dir / "index.html").string();
}

} // namespace rt
