// `rastertruth schema scene|suite|report`: prints the JSON Schema (draft 2020-12) of a scene file, a CI suite or
// report.json. The scene's is generated from the schema tables (core/scene_schema.h); the other two are
// docs/schema/suite.json and docs/schema/report.json, embedded at build time. docs/schema/ holds all three
// and a test validates every shipped scene, suite and a fresh report with them.
#include "app/commands.h"
#include "app/schemas.h"
#include "core/scene_schema.h"

#include <fmt/format.h>

namespace rt {

namespace {

std::string schema_text(const std::string& which) {
    if (which == "scene") return scene_json_schema().dump(2);
    return nlohmann::json::parse(which == "suite" ? schemas::suite : schemas::report).dump(2);
}

} // namespace

void add_schema_command(CLI::App& app, int& exit_code) {
    auto which = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("schema", "Print the JSON Schema of a scene, a CI suite or report.json");
    cmd->add_option("which", *which, "scene, suite or report")->required()->check(CLI::IsMember({"scene", "suite", "report"}));
    cmd->callback([which, &exit_code] {
        fmt::print("{}\n", schema_text(*which));
        exit_code = 0;
    });
}

} // namespace rt
