#include "app/suite_load.h"

#include "app/comparison.h"

#include "core/error.h"
#include "core/image_io.h"
#include "core/input_limits.h"
#include "core/json_lines.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;
using nlohmann::json;

namespace rt {
namespace {

// Where a key is, for the error messages.
struct SuiteText {
    std::string path;
    JsonLines lines;
    [[noreturn]] void fail(const std::string& key, const std::string& message) const {
        throw InputError(path, key, message, line_of(lines, key));
    }
};

std::string read_text(const std::string& path) {
    return read_file(path, "suite file");
}

json parse(const std::string& text, const std::string& path) {
    if (json_nesting_depth(text) > max_nesting_depth)
        throw InputError(path, "", "the JSON nests arrays and objects deeper than " + std::to_string(max_nesting_depth) +
                                       " levels");
    try {
        return json::parse(text, nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        const TextPosition at = position_of(text, e.byte > 0 ? e.byte - 1 : 0);
        throw InputError(path, "", "malformed JSON (column " + std::to_string(at.column) + ")", at.line);
    } catch (const json::exception& e) {  // e.g. 1e400: a number out of range
        throw InputError(path, "", std::string("malformed JSON: ") + e.what());
    }
}

void check_keys(const json& obj, const std::set<std::string>& allowed, const std::string& at, const SuiteText& t) {
    if (!obj.is_object()) t.fail(at, "must be an object");
    for (const auto& [key, value] : obj.items())
        if (!allowed.count(key)) t.fail(join_key(at, key), "unknown key");
}

std::string string_at(const json& obj, const std::string& key, const std::string& at, const SuiteText& t) {
    if (!obj.contains(key)) t.fail(join_key(at, key), "missing");
    if (!obj[key].is_string()) t.fail(join_key(at, key), "must be a string");
    return obj[key].get<std::string>();
}

std::vector<std::string> sets_at(const json& c, const std::string& at, const SuiteText& t) {
    std::vector<std::string> out;
    if (!c.contains("set")) return out;
    if (!c["set"].is_array()) t.fail(join_key(at, "set"), "must be an array of \"KEY=VALUE\" strings");
    for (std::size_t i = 0; i < c["set"].size(); ++i) {
        const std::string key = join_key(join_key(at, "set"), std::to_string(i));
        if (!c["set"][i].is_string()) t.fail(key, "must be a \"KEY=VALUE\" string");
        out.push_back(c["set"][i].get<std::string>());
    }
    return out;
}

// A threshold's value as text: a number, or a string such as "1.3x" (a gate's ratio).
std::string value_text(const json& value, const std::string& key, const SuiteText& t) {
    if (value.is_number()) return value.dump();
    if (value.is_string()) return value.get<std::string>();
    t.fail(key, "must be a number (or, for baseline.* and time.* keys, a ratio string such as \"1.3x\")");
}

void add_thresholds(const json& c, const std::string& kind, Severity severity, const std::string& at,
                    const SuiteText& t, SuiteCase& out) {
    if (!c.contains(kind)) return;
    const std::string where = join_key(at, kind);
    if (!c[kind].is_object()) t.fail(where, "must be an object of METRIC: VALUE");
    for (const auto& [metric, value] : c[kind].items()) {
        const std::string key = join_key(where, metric);
        const std::string text = value_text(value, key, t);
        try {
            if (is_gate_key(metric)) out.gates.push_back(parse_gate(metric, text, severity, key));
            else if (!value.is_number()) t.fail(key, "must be a number");
            else out.thresholds.push_back(parse_threshold(metric + "=" + text, severity, key, mask_names()));
        } catch (const InputError& e) {
            if (!e.file.empty()) throw;  // already located (t.fail above)
            t.fail(key, std::string(e.what()).substr(key.size() + 2));  // the message without its "key: "
        }
    }
}

bool valid_name(const std::string& name) {
    if (name.empty()) return false;
    for (char ch : name)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) return false;
    return name != "." && name != "..";
}

// A scene path relative to the suite's folder when that file exists; otherwise as written (a built-in name).
std::string resolve_relative(const std::string& scene, const std::string& suite_path) {
    const fs::path p = fs::path(suite_path).parent_path() / scene;
    std::error_code ec;  // a name too long for the system is no file, not an exception
    return fs::path(scene).is_relative() && fs::exists(p, ec) ? p.string() : scene;
}

SuiteCase load_case(const json& c, const std::string& at, const SuiteText& t) {
    check_keys(c, {"name", "scene", "set", "fail", "warn", "description"}, at, t);
    SuiteCase sc;
    sc.name = string_at(c, "name", at, t);
    if (!valid_name(sc.name)) t.fail(join_key(at, "name"), "use letters, digits, '_', '-' or '.' only");
    sc.scene = resolve_relative(string_at(c, "scene", at, t), t.path);
    sc.sets = sets_at(c, at, t);
    add_thresholds(c, "fail", Severity::fail, at, t, sc);
    add_thresholds(c, "warn", Severity::warn, at, t, sc);
    return sc;
}

} // namespace

Suite load_suite(const std::string& path) {
    if (auto why = not_a_regular_file(path)) throw InputError(path, "", "cannot read suite file: " + *why);
    const std::string text = read_text(path);
    const json doc = parse(text, path);
    const SuiteText t{path, json_key_lines(text)};
    check_keys(doc, {"suite", "description", "cases"}, "", t);
    Suite s{doc.contains("suite") ? string_at(doc, "suite", "", t) : fs::path(path).stem().string(), path, {}};
    if (!doc.contains("cases") || !doc["cases"].is_array() || doc["cases"].empty())
        t.fail("cases", "must be a non-empty array of cases");
    std::set<std::string> names;
    for (std::size_t i = 0; i < doc["cases"].size(); ++i) {
        const std::string at = join_key("cases", std::to_string(i));
        s.cases.push_back(load_case(doc["cases"][i], at, t));
        if (!names.insert(s.cases.back().name).second) t.fail(join_key(at, "name"), "duplicate case name");
    }
    return s;
}

} // namespace rt
