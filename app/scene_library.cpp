#include "app/scene_library.h"

#include "app/build_info.h"
#include "core/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace rt {

namespace {

std::string read_description(const fs::path& path) {
    std::ifstream in(path);
    nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (!doc.is_object() || !doc.contains("description") || !doc["description"].is_string()) return "";
    return doc["description"].get<std::string>();
}

} // namespace

std::string scenes_directory() {
    if (const char* env = std::getenv("RASTERTRUTH_SCENES"); env && *env) return env;
    return (fs::path(build_info::source_dir) / "scenes").string();
}

std::vector<SceneEntry> list_scenes() {
    std::vector<SceneEntry> out;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(scenes_directory(), ec)) {
        if (e.path().extension() != ".json") continue;
        out.push_back({e.path().stem().string(), fs::absolute(e.path()).string(), read_description(e.path())});
    }
    std::sort(out.begin(), out.end(), [](const SceneEntry& a, const SceneEntry& b) { return a.name < b.name; });
    return out;
}

std::string resolve_scene(const std::string& name_or_path) {
    std::error_code ec;  // a name too long for the system is no file, not an exception
    if (fs::exists(name_or_path, ec)) return name_or_path;
    fs::path builtin = fs::path(scenes_directory()) / (name_or_path + ".json");
    if (fs::exists(builtin, ec)) return builtin.string();
    throw InputError(name_or_path, "", "no such file, and no built-in scene of that name (see `rastertruth scenes`)");
}

} // namespace rt
