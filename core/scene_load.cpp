// load_scene: read (JSON or glTF) -> document -> --set overrides -> validation with defaults -> Scene.
// Every problem becomes an InputError naming the file (or the override), the key path and the line.
#include "core/scene_load.h"

#include "core/error.h"
#include "core/gltf_load.h"
#include "core/gltf_scene.h"
#include "core/obj_load.h"
#include "core/image_io.h"
#include "core/input_limits.h"
#include "core/json_lines.h"
#include "core/scene_json.h"
#include "core/scene_schema.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

namespace rt {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// --- reading ---------------------------------------------------------------------------------------------

std::string read_text(const std::string& path) {
    return read_file(path, "scene file");
}

// "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..." -> "syntax error ...".
std::string parse_error_reason(const std::string& what) {
    std::size_t colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

void check_nesting(const std::string& text, const std::string& path) {
    if (json_nesting_depth(text) > max_nesting_depth)
        throw InputError(path, "", "the JSON nests arrays and objects deeper than " + std::to_string(max_nesting_depth) +
                                       " levels");
}

json parse_json(const std::string& text, const std::string& path) {
    check_nesting(text, path);
    try {
        return json::parse(text, nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        TextPosition at = position_of(text, e.byte > 0 ? e.byte - 1 : 0);
        throw InputError(path, "", "malformed JSON (column " + std::to_string(at.column) + "): " + parse_error_reason(e.what()),
                         at.line);
    } catch (const json::exception& e) {  // e.g. 1e400: a number out of range
        throw InputError(path, "", "malformed JSON: " + parse_error_reason(e.what()));
    }
}

enum class SceneFormat { json, gltf, obj };

// By the file's extension (any case): .gltf / .glb, .obj, and .json or none for a scene file. Anything else is
// an input error that says which formats are read (a PLY or FBX file would otherwise be "malformed JSON").
SceneFormat scene_format(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".gltf" || ext == ".glb") return SceneFormat::gltf;
    if (ext == ".obj") return SceneFormat::obj;
    if (ext == ".json" || ext.empty()) return SceneFormat::json;
    throw InputError(path, "", "unknown scene format '" + ext + "': rastertruth reads JSON scenes (.json), glTF 2.0 "
                               "(.gltf, .glb) and Wavefront OBJ (.obj)");
}

// A model file as the whole scene: its document, its asset kept for build_scene.
json model_document(const std::string& path, SceneFormat format, SceneSource& source) {
    ModelAsset asset = format == SceneFormat::obj ? load_obj(path) : load_gltf(path);
    const std::string name = fs::path(path).filename().string();
    json doc = format == SceneFormat::obj ? model_scene_document(asset, name, "obj", "OBJ")
                                          : model_scene_document(asset, name, "gltf", "glTF");
    source.model_cache.emplace(fs::absolute(path).lexically_normal().string(), std::move(asset));
    return doc;
}

// --- overrides ------------------------------------------------------------------------------------------

std::vector<std::string> split_path(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream s(path);
    for (std::string part; std::getline(s, part, '.');) parts.push_back(part);
    if (!path.empty() && path.back() == '.') parts.push_back("");
    return parts;
}

bool is_index(const std::string& s) {
    return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

json override_value(const std::string& text) {
    if (json_nesting_depth(text) > max_nesting_depth)
        throw KeyError("", "the value nests arrays and objects deeper than " + std::to_string(max_nesting_depth) + " levels");
    json v = json::parse(text, nullptr, /*allow_exceptions=*/false);
    return v.is_discarded() ? json(text) : v;
}

// One step of an override's path into `node` ("objects" -> "0" -> "translate"); missing objects are created.
json& step(json& node, const std::string& seg, const std::string& path, bool last) {
    std::string here = join_key(path, seg);
    if (node.is_array()) {
        if (!is_index(seg)) throw KeyError(here, "expected an index into the array " + path);
        std::size_t i = std::stoul(seg);
        if (i >= node.size())
            throw KeyError(here, "index out of range: " + path + " has " + std::to_string(node.size()) + " elements");
        return node[i];
    }
    if (node.is_null() && is_index(seg)) throw KeyError(here, "index out of range: " + path + " is empty");
    if (node.is_null()) node = json::object();
    if (!node.is_object()) throw KeyError(path, "is " + brief(node) + ", not an object: cannot set " + seg + " in it");
    if (!last && !node.contains(seg)) node[seg] = nullptr;
    return node[seg];
}

void apply_override(json& doc, const Override& ov) {
    std::vector<std::string> segs = split_path(ov.key_path);
    if (segs.empty() || std::find(segs.begin(), segs.end(), "") != segs.end())
        throw KeyError(ov.key_path, "malformed key path (expected names and indices separated by dots)");
    json* node = &doc;
    std::string path;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        node = &step(*node, segs[i], path, i + 1 == segs.size());
        path = join_key(path, segs[i]);
    }
    *node = override_value(ov.value);
}

// True when one key path lies within the other ("camera" and "camera.width").
bool related(const std::string& a, const std::string& b) {
    const std::string& shorter = a.size() <= b.size() ? a : b;
    const std::string& longer = a.size() <= b.size() ? b : a;
    return longer.compare(0, shorter.size(), shorter) == 0 && (longer.size() == shorter.size() || longer[shorter.size()] == '.');
}

// --- blaming --------------------------------------------------------------------------------------------

// Where a document came from, to turn a KeyError into an InputError.
struct Origin {
    std::string path;                  // the scene file
    const std::string* text = nullptr; // its JSON text, for lines; null for a glTF scene
    const std::vector<Override>* overrides = nullptr;
};

std::string override_text(const Override& ov) { return ov.key_path + "=" + ov.value; }

InputError blame(const KeyError& e, const Origin& origin) {
    for (auto it = origin.overrides->rbegin(); it != origin.overrides->rend(); ++it)
        if (related(it->key_path, e.key_path))
            return InputError("", e.key_path, e.message + " (from --set " + override_text(*it) + ")");
    int line = origin.text ? line_of(json_key_lines(*origin.text), e.key_path) : 0;
    return InputError(origin.path, e.key_path, e.message, line);
}

void apply_overrides(json& doc, const std::vector<Override>& overrides) {
    for (const Override& ov : overrides) {
        try {
            apply_override(doc, ov);
        } catch (const KeyError& e) {
            std::string at = e.key_path.empty() ? ov.key_path : e.key_path;
            throw InputError("", at, e.message + " (from --set " + override_text(ov) + ")");
        }
    }
}

Scene resolve_and_build(json& doc, const Origin& origin, SceneSource& source) {
    try {
        resolve_scene_document(doc, fs::path(origin.path).stem().string());
        Scene scene = build_scene(doc, source);
        scene.source_path = origin.path;
        scene.resolved = doc;
        return scene;
    } catch (const KeyError& e) {
        throw blame(e, origin);
    }
}

} // namespace

Override parse_override(const std::string& text) {
    std::size_t eq = text.find('=');
    if (eq == std::string::npos)
        throw InputError("", "", "override \"" + text + "\" is not of the form key=value (e.g. camera.width=256)");
    Override ov{text.substr(0, eq), text.substr(eq + 1)};
    auto not_space = [](unsigned char c) { return !std::isspace(c); };
    ov.key_path.erase(ov.key_path.begin(), std::find_if(ov.key_path.begin(), ov.key_path.end(), not_space));
    ov.key_path.erase(std::find_if(ov.key_path.rbegin(), ov.key_path.rend(), not_space).base(), ov.key_path.end());
    if (ov.key_path.empty()) throw InputError("", "", "override \"" + text + "\" has no key before '='");
    return ov;
}

Scene load_scene(const std::string& path, const std::vector<Override>& overrides) {
    SceneSource source;
    source.folder = fs::path(path).parent_path();
    std::string text;
    json doc;
    const SceneFormat format = scene_format(path);
    if (format != SceneFormat::json) {
        doc = model_document(path, format, source);
    } else {
        text = read_text(path);
        doc = parse_json(text, path);
    }
    apply_overrides(doc, overrides);
    Origin origin{path, text.empty() ? nullptr : &text, &overrides};
    return resolve_and_build(doc, origin, source);
}

} // namespace rt
