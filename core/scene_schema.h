// The scene document's schema: every key, its type, default and range (docs/scene-format.md is its prose
// form; keep the two in step). resolve_scene_document() checks a parsed document against it and fills in
// every default, so that the result is the complete, reproducible description of the scene.
//
// To add a parameter (e.g. a technique's `shadow.map_size`): add a Field to the section's table in
// scene_schema.cpp, read it in scene_json.cpp, and document it in docs/scene-format.md.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace rt {

// A problem at a key path of the document, before the file and line are known (scene_load.cpp adds them).
struct KeyError : std::runtime_error {
    std::string key_path;  // dotted, as InputError::key_path
    std::string message;   // without the key path

    KeyError(std::string key_path_, std::string message_)
        : std::runtime_error(key_path_ + ": " + message_), key_path(std::move(key_path_)),
          message(std::move(message_)) {}
};

// Validates `doc` in place (unknown keys, types, ranges, enum strings, names referenced) and fills every
// default. `default_name` is the scene's name when the document has none (the file's stem).
// Throws KeyError at the first problem.
void resolve_scene_document(nlohmann::json& doc, const std::string& default_name);

// The same tables as JSON Schema (draft 2020-12): every key with its type, range, enum and default; a
// document it rejects, resolve_scene_document rejects too (not the other way round: the checks across keys are
// not in it). `rastertruth schema scene` prints it; docs/schema/scene.json is a copy a test keeps in step.
nlohmann::json scene_json_schema();

// A JSON value as it appears in a message: strings quoted, long values shortened.
std::string brief(const nlohmann::json& value);

} // namespace rt
