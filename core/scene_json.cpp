#include "core/scene_json.h"

#include "core/enum_names.h"
#include "core/environment_load.h"
#include "core/error.h"
#include "core/gltf_load.h"
#include "core/input_limits.h"
#include "core/image_io.h"
#include "core/obj_load.h"
#include "core/scene_schema.h"
#include "core/shapes.h"
#include "core/tangents.h"

namespace rt {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string at_index(const char* list, std::size_t i) { return std::string(list) + "." + std::to_string(i); }

std::string file_path(const SceneSource& source, const json& file) {
    return (source.folder / fs::path(file.get<std::string>())).lexically_normal().string();
}

Texture image_texture(const json& t, const std::string& where, const SceneSource& source) {
    try {
        Decode decode = t["color_space"] == "data" ? Decode::as_stored : Decode::linear;  // data: normal maps
        return make_texture(t["name"].get<std::string>(), read_image(file_path(source, t["file"]), decode));
    } catch (const InputError& e) {
        throw KeyError(where + ".file", e.what());
    }
}

Texture texture_of(const json& t, const std::string& where, const SceneSource& source) {
    if (t["type"] == "image") return image_texture(t, where, source);
    CheckerboardParams checkerboard;
    read_bound(t, checkerboard);
    return make_checkerboard(t["name"].get<std::string>(), checkerboard);
}

// The enum value a validated scene names: core/enum_names.h's `table`.
template <class Table>
auto named(const Table& table, const json& j) {
    return enum_of(table, j.get<std::string>());
}

int index_of_name(const json& list, const json& name) {
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i]["name"] == name) return int(i);
    return -1;
}

Material material_of(const json& m, const json& textures) {
    Material mat;
    read_bound(m, mat);
    mat.diffuse_texture = m["diffuse_texture"].is_null() ? -1 : index_of_name(textures, m["diffuse_texture"]);
    mat.normal_texture = m["normal_texture"].is_null() ? -1 : index_of_name(textures, m["normal_texture"]);
    mat.normal_sampler = mat.sampler;
    return mat;
}

// Index of the material for objects without one, appended the first time it is needed.
int default_material(Scene& scene) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        if (scene.materials[i].name == default_material_name) return int(i);
    Material m;
    m.name = default_material_name;
    scene.materials.push_back(m);
    return int(scene.materials.size() - 1);
}

Mesh builtin_mesh(const json& o) {
    ShapeParams shape;
    read_bound(o, shape);
    return make_shape(shape);
}

glm::mat4 matrix_of(const json& o) {
    Placement placement;
    read_bound(o, placement);
    return object_matrix(placement);
}

// The object's model file (type gltf or obj), loaded once per path.
const ModelAsset& model_asset(const json& o, const std::string& where, SceneSource& source) {
    std::string path = fs::absolute(file_path(source, o["file"])).lexically_normal().string();
    auto it = source.model_cache.find(path);
    if (it != source.model_cache.end()) return it->second;
    const bool obj = o["type"] == "obj";
    if (auto why = not_a_regular_file(path))
        throw KeyError(where + ".file", std::string("cannot read ") + (obj ? "OBJ" : "glTF") + " file " + path + ": " + *why);
    return source.model_cache.emplace(path, obj ? load_obj(path) : load_gltf(path)).first->second;
}

// Appends the asset's textures and materials (named "<object>/<material>"); returns the first material's index.
int add_model_materials(Scene& scene, const ModelAsset& asset, const std::string& object_name) {
    int texture_base = int(scene.textures.size()), material_base = int(scene.materials.size());
    scene.textures.insert(scene.textures.end(), asset.textures.begin(), asset.textures.end());
    for (Material m : asset.materials) {
        m.name = object_name + "/" + m.name;
        if (m.diffuse_texture >= 0) m.diffuse_texture += texture_base;
        if (m.normal_texture >= 0) m.normal_texture += texture_base;
        scene.materials.push_back(m);
    }
    return material_base;
}

void add_model_object(Scene& scene, const json& o, int id, int override_material, SceneSource& source) {
    const ModelAsset& asset = model_asset(o, at_index("objects", std::size_t(id)), source);
    int base = override_material >= 0 ? 0 : add_model_materials(scene, asset, o["name"].get<std::string>());
    glm::mat4 m = matrix_of(o);
    for (Mesh mesh : asset.meshes) {
        transform_mesh(mesh, m);
        if (override_material >= 0) mesh.material = override_material;
        else mesh.material = mesh.material >= 0 ? base + mesh.material : default_material(scene);
        mesh.object_id = id;
        scene.meshes.push_back(std::move(mesh));
    }
}

// A grey height image (15.2): the mean of its RGB as stored (no sRGB decoding: heights are data).
HeightImage height_image_of(const json& o, const std::string& where, const SceneSource& source) {
    Image image;
    try {
        image = read_image(file_path(source, o["image"]), Decode::as_stored);
    } catch (const InputError& e) {
        throw KeyError(where + ".image", e.what());
    }
    HeightImage h{image.width, image.height, {}};
    h.values.reserve(image.rgba.size());
    for (const glm::vec4& c : image.rgba) h.values.push_back((c.r + c.g + c.b) / 3.0f);
    return h;
}

HeightFieldParams height_field_of(const json& o, const std::string& where, const SceneSource& source) {
    HeightFieldParams p;
    read_bound(o, p);
    if (p.pattern == HeightPattern::image) p.image = height_image_of(o, where, source);
    return p;
}

// A height field (15.2): its parameters only; each renderer builds its geometry (core/height_field.h).
void add_height_field(Scene& scene, const json& o, int id, int material, const std::string& where,
                      const SceneSource& source) {
    HeightField h;
    h.name = o["name"].get<std::string>();
    h.params = height_field_of(o, where, source);
    h.object_to_world = matrix_of(o);
    h.material = material, h.object_id = id;
    h.normal_filter = named(filter_names, o["normal_map"]["filter"]);
    scene.height_fields.push_back(std::move(h));
}

void add_object(Scene& scene, const json& doc, std::size_t i, SceneSource& source) {
    const json& o = doc["objects"][i];
    int id = int(i);
    scene.object_names.push_back(o["name"].get<std::string>());
    int material = o["material"].is_null() ? -1 : index_of_name(doc["materials"], o["material"]);
    if (o["type"] == "gltf" || o["type"] == "obj") return add_model_object(scene, o, id, material, source);
    if (o["type"] == "height_field")
        return add_height_field(scene, o, id, material >= 0 ? material : default_material(scene),
                                "objects." + std::to_string(i), source);
    Mesh mesh = builtin_mesh(o);
    mesh.name = o["name"].get<std::string>();
    transform_mesh(mesh, matrix_of(o));
    mesh.material = material >= 0 ? material : default_material(scene);
    mesh.object_id = id;
    scene.meshes.push_back(std::move(mesh));
}

Light light_of(const json& l) {
    Light light;
    read_bound(l, light);
    return light;
}

Projector projector_of(const json& p, const json& textures) {
    Projector proj;
    read_bound(p, proj);
    proj.image = index_of_name(textures, p["image"]);
    return proj;
}

} // namespace

Scene build_scene(const nlohmann::json& doc, SceneSource& source) {
    Scene scene;
    read_bound(doc, scene);  // name, camera, colours and the techniques' parameters (core/scene_schema.cpp)
    if (!doc["environment"].is_null()) scene.environment = load_environment(doc["environment"], source.folder);
    for (std::size_t i = 0; i < doc["textures"].size(); ++i)
        scene.textures.push_back(texture_of(doc["textures"][i], at_index("textures", i), source));
    for (const json& m : doc["materials"]) scene.materials.push_back(material_of(m, doc["textures"]));
    for (std::size_t i = 0; i < doc["objects"].size(); ++i) add_object(scene, doc, i, source);
    for (const json& l : doc["lights"]) scene.lights.push_back(light_of(l));
    for (const json& p : doc["projectors"]) scene.projectors.push_back(projector_of(p, doc["textures"]));
    generate_missing_tangents(scene);  // 15.2: tangent-space normal maps on meshes without TANGENT
    return scene;
}

} // namespace rt
