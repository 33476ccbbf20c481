// The scene document's schema: every key, its type, default and range (docs/scene-format.md is its prose
// form; keep the two in step). resolve_scene_document() checks a parsed document against it and fills in
// every default, so that the result is the complete, reproducible description of the scene.
//
// To add a parameter (e.g. a technique's `shadow.map_size`): add its member to the struct (core/scene.h) with
// its default, bind it in the section's list in scene_schema.cpp (`member("map_size", &ShadowMapParams::map_size,
// integer(closed(16, 8192)))`), which validates it, fills in the struct's default and reads it, and document it
// in docs/scene-format.md (the schema test fails until the docs agree).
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

struct Scene;
struct Material;
struct Light;
struct Projector;
struct HeightFieldParams;
struct CheckerboardParams;
struct Environment;
struct ShapeParams;
struct Placement;

// Readers of a resolved document (after resolve_scene_document) through the same bindings that make the
// schema: each assigns every member a key is bound to and leaves the rest as they are.
//   Scene:             name, camera, ambient, background, raster, effects, reflection, truth, compare;
//   Material:          everything but the two texture references (names, linked by index by the caller);
//   Light, Projector:  everything of the entry's type (Light::type too) but Projector::image;
//   HeightFieldParams: a height_field object's own keys but its image file;
//   CheckerboardParams: a checkerboard texture's keys but its name;
//   ShapeParams:       a plane, box or sphere object's type and shape keys;
//   Placement:         any object's translate, rotate_deg and scale;
//   Environment:       intensity and filter (its files, layout and size are core/environment_load.cpp's).
void read_bound(const nlohmann::json& doc, Scene& out);
void read_bound(const nlohmann::json& material, Material& out);
void read_bound(const nlohmann::json& light, Light& out);
void read_bound(const nlohmann::json& projector, Projector& out);
void read_bound(const nlohmann::json& height_field, HeightFieldParams& out);
void read_bound(const nlohmann::json& texture, CheckerboardParams& out);
void read_bound(const nlohmann::json& object, ShapeParams& out);
void read_bound(const nlohmann::json& object, Placement& out);
void read_bound(const nlohmann::json& environment, Environment& out);

// A JSON value as it appears in a message: strings quoted, long values shortened.
std::string brief(const nlohmann::json& value);

} // namespace rt
