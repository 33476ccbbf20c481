#include "core/obj_load.h"

#include "core/error.h"
#include "core/image_io.h"
#include "core/input_limits.h"
#include "core/shapes.h"
#include "core/texture.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

namespace fs = std::filesystem;

namespace rt {
namespace {

// The MTL files an OBJ text names (mtllib takes one or more names), read here so that each is checked to be
// a regular file before anything opens it.
std::string material_libraries(const std::string& obj_text, const fs::path& folder, const std::string& obj_path) {
    std::string mtl;
    std::istringstream lines(obj_text);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string word;
        if (!(words >> word) || word != "mtllib") continue;
        for (std::string name; words >> name;) {
            const std::string path = (folder / name).lexically_normal().string();
            if (auto why = not_a_regular_file(path))
                throw InputError(obj_path, "mtllib", "cannot read material library " + path + ": " + *why);
            mtl += read_file(path, "material library") + "\n";
        }
    }
    return mtl;
}

struct ObjText {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
};

ObjText parse(const std::string& path) {
    const std::string text = read_file(path, "OBJ file");
    if (auto over = over_memory_budget(16.0 * double(text.size()), "the OBJ file's vertices"))
        throw InputError(path, "", *over);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, material_libraries(text, fs::path(path).parent_path(), path), config))
        throw InputError(path, "", "not a readable OBJ file: " + reader.Error());
    return {reader.GetAttrib(), reader.GetShapes(), reader.GetMaterials()};
}

// Refuses a non-finite coordinate, naming its element: `stride` coordinates per element (3 for v and vn, 2 for vt).
void require_finite(const std::vector<tinyobj::real_t>& values, std::size_t stride, const std::string& path,
                    const char* what) {
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throw InputError(path, what, "element " + std::to_string(i / stride) + " is not finite");
}

Texture texture_file(const fs::path& folder, const std::string& name, Decode decode, const std::string& path,
                     const std::string& key) {
    try {
        return make_texture(name, read_image((folder / name).lexically_normal().string(), decode));
    } catch (const InputError& e) {
        throw InputError(path, key, e.what());
    }
}

// The MTL materials and the textures they name (each file decoded once).
void add_materials(const ObjText& obj, const std::string& path, ModelAsset& asset) {
    const fs::path folder = fs::path(path).parent_path();
    std::map<std::pair<std::string, bool>, int> loaded;
    auto texture = [&](const std::string& name, Decode decode, const std::string& key) {
        auto [it, fresh] = loaded.try_emplace({name, decode == Decode::linear}, int(asset.textures.size()));
        if (fresh) asset.textures.push_back(texture_file(folder, name, decode, path, key));
        return it->second;
    };
    for (std::size_t i = 0; i < obj.materials.size(); ++i) {
        const tinyobj::material_t& m = obj.materials[i];
        const std::string key = "materials." + std::to_string(i);
        Material out;
        out.name = m.name;
        out.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
        out.specular = {m.specular[0], m.specular[1], m.specular[2]};
        out.shininess = std::isfinite(m.shininess) && m.shininess >= 0.0f ? m.shininess : 0.0f;
        if (!m.diffuse_texname.empty()) out.diffuse_texture = texture(m.diffuse_texname, Decode::linear, key + ".map_Kd");
        if (!m.normal_texname.empty()) out.normal_texture = texture(m.normal_texname, Decode::as_stored, key + ".norm");
        asset.materials.push_back(out);
    }
}

using Corner = std::tuple<int, int, int>;  // position, normal, texcoord index (-1: none)

// The triangles of one shape that use `material`, as one indexed mesh (corners shared when all three indices are).
Mesh shape_mesh(const ObjText& obj, const tinyobj::shape_t& shape, int material, const std::string& where,
                const std::string& path) {
    Mesh mesh;
    mesh.name = shape.name;
    mesh.material = material;
    std::map<Corner, std::uint32_t> seen;
    bool all_normals = true;
    const auto& a = obj.attrib;
    const std::size_t faces = shape.mesh.num_face_vertices.size();
    for (std::size_t f = 0; f < faces; ++f) {
        if (shape.mesh.material_ids[f] != material) continue;
        if (shape.mesh.num_face_vertices[f] != 3) throw InputError(path, where + ".faces." + std::to_string(f), "not a triangle after triangulation");
        for (int k = 0; k < 3; ++k) {
            const tinyobj::index_t& i = shape.mesh.indices[3 * f + std::size_t(k)];
            const std::string key = where + ".faces." + std::to_string(f);
            if (i.vertex_index < 0 || std::size_t(i.vertex_index) >= a.vertices.size() / 3)
                throw InputError(path, key, "vertex index " + std::to_string(i.vertex_index + 1) + " is outside the file's " +
                                                std::to_string(a.vertices.size() / 3) + " vertices");
            if (i.normal_index >= 0 && std::size_t(i.normal_index) >= a.normals.size() / 3)
                throw InputError(path, key, "normal index " + std::to_string(i.normal_index + 1) + " is outside the file's " +
                                                std::to_string(a.normals.size() / 3) + " normals");
            if (i.texcoord_index >= 0 && std::size_t(i.texcoord_index) >= a.texcoords.size() / 2)
                throw InputError(path, key, "texture coordinate index " + std::to_string(i.texcoord_index + 1) +
                                                " is outside the file's " + std::to_string(a.texcoords.size() / 2));
            all_normals = all_normals && i.normal_index >= 0;
            const Corner c{i.vertex_index, i.normal_index, i.texcoord_index};
            auto [it, fresh] = seen.try_emplace(c, std::uint32_t(mesh.positions.size()));
            if (fresh) {
                const std::size_t v = std::size_t(i.vertex_index);
                mesh.positions.emplace_back(a.vertices[3 * v], a.vertices[3 * v + 1], a.vertices[3 * v + 2]);
                if (i.normal_index >= 0) {
                    const std::size_t n = std::size_t(i.normal_index);
                    mesh.normals.emplace_back(a.normals[3 * n], a.normals[3 * n + 1], a.normals[3 * n + 2]);
                }
                const std::size_t t = std::size_t(std::max(i.texcoord_index, 0));
                mesh.uvs.emplace_back(i.texcoord_index >= 0 ? glm::vec2(a.texcoords[2 * t], 1.0f - a.texcoords[2 * t + 1])
                                                            : glm::vec2(0.0f));
            }
            mesh.indices.push_back(it->second);
        }
    }
    if (!all_normals) {
        mesh.normals.clear();
        make_flat_normals(mesh);
    } else {
        for (glm::vec3& n : mesh.normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return mesh;
}

// The distinct material ids a shape's faces use, in first-use order.
std::vector<int> materials_used(const tinyobj::shape_t& shape) {
    std::vector<int> out;
    for (int id : shape.mesh.material_ids)
        if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
    return out;
}

} // namespace

ModelAsset load_obj(const std::string& path) {
    if (auto why = not_a_regular_file(path)) throw InputError(path, "", "cannot read OBJ file: " + *why);
    const ObjText obj = parse(path);
    require_finite(obj.attrib.vertices, 3, path, "v");
    require_finite(obj.attrib.normals, 3, path, "vn");
    require_finite(obj.attrib.texcoords, 2, path, "vt");
    ModelAsset asset;
    asset.path = path;
    add_materials(obj, path, asset);
    for (std::size_t s = 0; s < obj.shapes.size(); ++s)
        for (int material : materials_used(obj.shapes[s])) {
            const int id = material >= 0 && std::size_t(material) < obj.materials.size() ? material : -1;
            Mesh mesh = shape_mesh(obj, obj.shapes[s], material, "shapes." + std::to_string(s), path);
            mesh.material = id;
            if (!mesh.indices.empty()) asset.meshes.push_back(std::move(mesh));
        }
    if (asset.meshes.empty()) throw InputError(path, "", "the OBJ file has no triangles (faces 'f')");
    return asset;
}

} // namespace rt
