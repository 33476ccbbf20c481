// `rastertruth sweep-merge DIR... -o OUT`: joins the parts of a sharded sweep into the outputs of one run.
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/sweep/sweep_merge.h"
#include "app/sweep/sweep_outputs.h"
#include "app/sweep/sweep_table.h"
#include "core/error.h"
#include "core/image_io.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace rt {

namespace {

struct MergeOptions {
    std::vector<std::string> dirs;
    std::string out_dir;
};

nlohmann::json read_json(const std::string& path) {
    std::string text = read_file(path, "the sweep's sweep.json (is this the folder of a sweep?)");
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) throw InputError(path, "", "malformed JSON");
    return j;
}

// The first part's machine and reproducibility, every part's too, and the merged table's Pareto fronts.
nlohmann::json merged_extra(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& dirs,
                            const SweepTable& merged) {
    nlohmann::json parts = nlohmann::json::array();
    for (std::size_t i = 0; i < docs.size(); ++i)
        parts.push_back({{"dir", dirs[i]}, {"shard", docs[i].at("sweep").at("shard")},
                         {"machine", docs[i].value("machine", nlohmann::json())},
                         {"reproducibility", docs[i].value("reproducibility", nlohmann::json())}});
    nlohmann::json extra = sweep_extra_json(merged, 0);
    extra["machine"] = docs[0].value("machine", nlohmann::json());
    extra["reproducibility"] = docs[0].value("reproducibility", nlohmann::json());
    extra["parts"] = parts;
    return extra;
}

int run(const MergeOptions& o) {
    std::vector<nlohmann::json> docs;
    std::vector<SweepTable> parts;
    for (const std::string& dir : o.dirs) {
        std::string file = (std::filesystem::path(dir) / "sweep.json").string();
        docs.push_back(read_json(file));
        parts.push_back(table_from_json(docs.back(), file));
    }
    SweepTable merged = merge_tables(parts, o.dirs);
    std::string html = write_sweep_outputs(o.out_dir, merged, merged_extra(docs, o.dirs, merged));
    fmt::print("merged {} part(s): {} points\nreport: {}\n", parts.size(), merged.rows.size(), html);
    return exit_code::pass;
}

} // namespace

void add_sweep_merge_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<MergeOptions>();
    CLI::App* cmd = app.add_subcommand("sweep-merge", "Join the folders of a sharded sweep into one sweep's outputs");
    cmd->add_option("dirs", o->dirs, "Folders written by `rastertruth sweep --shard I/N`")->required();
    cmd->add_option("-o,--out", o->out_dir, "Output folder")->check(non_empty_path())->required();
    cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

} // namespace rt
