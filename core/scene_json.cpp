#include "core/scene_json.h"

#include "core/effects.h"
#include "core/enum_names.h"
#include "core/environment_load.h"
#include "core/error.h"
#include "core/gltf_load.h"
#include "core/height_field.h"
#include "core/input_limits.h"
#include "core/image_io.h"
#include "core/obj_load.h"
#include "core/scene_schema.h"
#include "core/shapes.h"
#include "core/tangents.h"
#include "core/timing.h"

namespace rt {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

glm::vec2 vec2_of(const json& j) { return {j[0].get<float>(), j[1].get<float>()}; }
glm::vec3 vec3_of(const json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }
std::string at_index(const char* list, std::size_t i) { return std::string(list) + "." + std::to_string(i); }

Camera camera_of(const json& c) {
    Camera cam;
    cam.eye = vec3_of(c["eye"]);
    cam.target = vec3_of(c["target"]);
    cam.up = glm::normalize(vec3_of(c["up"]));
    cam.fov_y_deg = c["fov_y_deg"].get<float>();
    cam.near = c["near"].get<float>();
    cam.far = c["far"].get<float>();
    cam.width = c["width"].get<int>();
    cam.height = c["height"].get<int>();
    return cam;
}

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
    glm::vec4 a(vec3_of(t["color_a"]), 1.0f), b(vec3_of(t["color_b"]), 1.0f);
    return make_checkerboard(t["name"].get<std::string>(), t["resolution"].get<int>(), t["checks"].get<int>(), a, b);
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
    mat.name = m["name"].get<std::string>();
    mat.diffuse = vec3_of(m["diffuse"]);
    mat.diffuse_texture = m["diffuse_texture"].is_null() ? -1 : index_of_name(textures, m["diffuse_texture"]);
    mat.sampler = Sampler{named(filter_names, m["filter"]), named(wrap_names, m["wrap_u"]), named(wrap_names, m["wrap_v"])};
    mat.specular = vec3_of(m["specular"]);
    mat.shininess = m["shininess"].get<float>();
    mat.double_sided = m["double_sided"].get<bool>();
    mat.mirror = m["mirror"].get<bool>();
    mat.reflectance = vec3_of(m["reflectance"]);
    mat.normal_texture = m["normal_texture"].is_null() ? -1 : index_of_name(textures, m["normal_texture"]);
    mat.normal_sampler = mat.sampler;
    mat.normal_scale = m["normal_scale"].get<float>();
    mat.normal_space = named(normal_space_names, m["normal_space"]);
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
    glm::vec2 uv_scale = vec2_of(o["uv_scale"]);
    if (o["type"] == "plane") return make_plane(vec2_of(o["size"]), uv_scale, o["subdivisions"].get<int>());
    if (o["type"] == "box") return make_box(vec3_of(o["size"]), uv_scale, o["subdivisions"].get<int>());
    return make_sphere(o["radius"].get<float>(), o["segments"].get<int>(), o["rings"].get<int>(), uv_scale);
}

glm::mat4 matrix_of(const json& o) {
    return object_matrix(vec3_of(o["translate"]), vec3_of(o["rotate_deg"]), vec3_of(o["scale"]));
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
    p.size = vec2_of(o["size"]);
    p.subdivisions = o["subdivisions"].get<int>();
    p.pattern = named(height_pattern_names, o["pattern"]);
    if (p.pattern == HeightPattern::image) p.image = height_image_of(o, where, source);
    p.amplitude = o["amplitude"].get<float>();
    p.frequency = o["frequency"].get<float>();
    p.fine_subdivisions = o["fine_subdivisions"].get<int>();
    p.map_resolution = o["normal_map"]["resolution"].get<int>();
    p.bit_depth = o["normal_map"]["bit_depth"].get<int>();
    return p;
}

// The coarse flat mesh's material: the object's, with the baked map as its tangent-space normal texture.
int baked_material(Scene& scene, int material, int texture, const json& o) {
    Material m = scene.materials[std::size_t(material)];
    m.name = o["name"].get<std::string>() + "/normal_mapped";
    m.normal_texture = texture;
    m.normal_sampler = Sampler{named(filter_names, o["normal_map"]["filter"]), Wrap::clamp, Wrap::clamp};
    m.normal_scale = 1.0f;
    m.normal_space = NormalSpace::tangent;
    scene.materials.push_back(m);
    return int(scene.materials.size() - 1);
}

// A height field (15.2): the fine displaced mesh for the truth, the coarse mesh with the baked normal map for
// the raster (core/height_field.h); both timed into scene.built.
void add_height_field(Scene& scene, const json& o, int id, int material, const std::string& where,
                      const SceneSource& source) {
    HeightFieldParams p = height_field_of(o, where, source);
    glm::mat4 matrix = matrix_of(o);
    auto start = Clock::now();
    Mesh fine = make_fine_mesh(p);
    transform_mesh(fine, matrix);
    fine.name = o["name"].get<std::string>() + "/fine";
    fine.material = material, fine.object_id = id, fine.use = MeshUse::truth_only;
    scene.built.fine_mesh_triangles += fine.indices.size() / 3;
    scene.meshes.push_back(std::move(fine));
    scene.built.fine_mesh_ms += ms_since(start);
    start = Clock::now();
    scene.textures.push_back(bake_normal_map(p, o["name"].get<std::string>() + "/normal_map"));
    Mesh coarse = make_plane(p.size, glm::vec2(1.0f), p.subdivisions);
    coarse.tangents.assign(coarse.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));  // T = +x, B = -z (see height_field.h)
    transform_mesh(coarse, matrix);
    coarse.name = o["name"].get<std::string>() + "/coarse";
    coarse.material = baked_material(scene, material, int(scene.textures.size() - 1), o);
    coarse.object_id = id, coarse.use = MeshUse::raster_only;
    scene.meshes.push_back(std::move(coarse));
    scene.built.baked_texels += std::uint64_t(p.map_resolution) * std::uint64_t(p.map_resolution);
    scene.built.normal_map_bake_ms += ms_since(start);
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

ShadowMapParams shadow_params_of(const json& s) {
    ShadowMapParams p;
    p.map_size = s["map_size"].get<int>();
    p.bias = s["bias"].get<float>();
    p.slope_bias = s["slope_bias"].get<float>();
    p.normal_offset = s["normal_offset"].get<float>();
    p.pcf_radius = s["pcf_radius"].get<int>();
    p.filter = named(shadow_filter_names, s["filter"]);
    p.near = s["near"].get<float>();
    return p;
}

Light light_of(const json& l) {
    Light light;
    light.name = l["name"].get<std::string>();
    light.type = named(light_type_names, l["type"]);
    if (l.contains("position")) light.position = vec3_of(l["position"]);
    if (l.contains("direction")) light.direction = glm::normalize(vec3_of(l["direction"]));
    light.color = vec3_of(l["color"]);
    light.intensity = l["intensity"].get<float>();
    if (l.contains("inner_cone_deg")) light.inner_cone_deg = l["inner_cone_deg"].get<float>();
    if (l.contains("outer_cone_deg")) light.outer_cone_deg = l["outer_cone_deg"].get<float>();
    light.cast_shadows = l["cast_shadows"].get<bool>();
    light.shadow = shadow_params_of(l["shadow"]);
    return light;
}

Projector projector_of(const json& p, const json& textures) {
    Projector proj;
    proj.name = p["name"].get<std::string>();
    proj.position = vec3_of(p["position"]);
    bool aimed = p["direction"].is_null();  // at a target, else along a direction
    proj.target = aimed ? vec3_of(p["target"]) : proj.position + glm::normalize(vec3_of(p["direction"]));
    proj.up = glm::normalize(vec3_of(p["up"]));
    proj.fov_y_deg = p["fov_y_deg"].get<float>();
    proj.aspect = p["aspect"].get<float>();
    proj.image = index_of_name(textures, p["image"]);
    proj.intensity = p["intensity"].get<float>();
    proj.divide = named(projector_divide_names, p["divide"]);
    proj.back_projection = p["back_projection"].get<bool>();
    return proj;
}

ReflectionParams reflection_params_of(const json& r) {
    ReflectionParams p;
    p.cube_size = r["cube_size"].get<int>();
    p.near = r["near"].get<float>();
    p.has_probe = !r["probe"].is_null();
    if (p.has_probe) p.probe = vec3_of(r["probe"]);
    p.mode = named(reflection_mode_names, r["mode"]);
    p.has_proxy = !r["proxy_min"].is_null();
    if (p.has_proxy) p.proxy_min = vec3_of(r["proxy_min"]), p.proxy_max = vec3_of(r["proxy_max"]);
    return p;
}

void read_params(Scene& scene, const json& doc) {
    scene.reflection = reflection_params_of(doc["reflection"]);
    scene.raster.interpolation = named(interpolation_names, doc["raster"]["interpolation"]);
    scene.raster.tile_size = doc["raster"]["tile_size"].get<int>();
    for (const EffectInfo& e : effect_table)
        scene.raster_evaluators[e.effect] = named(evaluator_names, doc["effects"][std::string(e.name)]["evaluator"]);
    scene.truth.max_depth = doc["truth"]["max_depth"].get<int>();
    scene.truth.texture_filter = named(truth_texture_filter_names, doc["truth"]["texture_filter"]);
    scene.truth.samples_per_pixel = doc["truth"]["samples_per_pixel"].get<int>();
    scene.truth.pixel_filter = named(pixel_filter_names, doc["truth"]["pixel_filter"]);
    scene.truth.pixel_filter_radius = doc["truth"]["pixel_filter_radius"].get<float>();
    scene.truth.seed = doc["truth"]["seed"].get<std::uint32_t>();
    scene.compare.threshold = doc["compare"]["threshold"].get<float>();
    scene.compare.heatmap_max = doc["compare"]["heatmap_max"].get<float>();
}

} // namespace

Scene build_scene(const nlohmann::json& doc, SceneSource& source) {
    Scene scene;
    scene.name = doc["name"].get<std::string>();
    scene.camera = camera_of(doc["camera"]);
    scene.ambient = vec3_of(doc["ambient"]);
    scene.background = vec3_of(doc["background"]);
    if (!doc["environment"].is_null()) scene.environment = load_environment(doc["environment"], source.folder);
    for (std::size_t i = 0; i < doc["textures"].size(); ++i)
        scene.textures.push_back(texture_of(doc["textures"][i], at_index("textures", i), source));
    for (const json& m : doc["materials"]) scene.materials.push_back(material_of(m, doc["textures"]));
    for (std::size_t i = 0; i < doc["objects"].size(); ++i) add_object(scene, doc, i, source);
    for (const json& l : doc["lights"]) scene.lights.push_back(light_of(l));
    for (const json& p : doc["projectors"]) scene.projectors.push_back(projector_of(p, doc["textures"]));
    generate_missing_tangents(scene);  // 15.2: tangent-space normal maps on meshes without TANGENT
    read_params(scene, doc);
    return scene;
}

} // namespace rt
