// glTF 2.0 -> ModelAsset (see gltf_load.h). tinygltf parses the file and decodes its images; the checks of
// accessors, indices and references and the conversion to plain data are ours.
#include "core/gltf_load.h"

#include "core/enum_names.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/input_limits.h"
#include "core/json_lines.h"
#include "core/scene_schema.h"
#include "core/shapes.h"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <climits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace rt {

namespace {

namespace fs = std::filesystem;
using tinygltf::Model;

[[noreturn]] void fail(const std::string& key_path, const std::string& message) { throw KeyError(key_path, message); }

std::string key(const std::string& list, int index) { return list + "." + std::to_string(index); }

// Checks that `index` names an element of a list of `size` entries called `what` ("accessor", "mesh").
void check_index(int index, std::size_t size, const std::string& what, const std::string& where) {
    if (index < 0 || std::size_t(index) >= size)
        fail(where, what + " " + std::to_string(index) + " does not exist (the file has " + std::to_string(size) + ")");
}

// --- reading the file ----------------------------------------------------------------------------------

// For locating a key's line in an error message: an unreadable file gives "" (line unknown), never a new error.
std::string read_text(const std::string& path) {
    try {
        return read_file(path, "glTF file");
    } catch (const InputError&) {
        return "";
    }
}

bool is_binary_gltf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in && std::memcmp(magic, "glTF", 4) == 0;
}

// tinygltf's messages end in newlines and may hold several lines: make them one.
std::string one_line(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    for (char& c : s)
        if (c == '\n') c = ';';
    return s;
}

// Buffers and images a .gltf names by URI are regular files only: a FIFO or /dev/zero would never end.
bool read_regular_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    if (auto why = not_a_regular_file(path)) {
        if (err) *err += "cannot read " + path + ": " + *why;
        return false;
    }
    return tinygltf::ReadWholeFile(out, err, path, user);
}

tinygltf::FsCallbacks regular_files_only() {
    return {&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_regular_file, &tinygltf::WriteWholeFile, nullptr};
}

// glTF 2.0 images are PNG or JPEG (3.8.1): the extension OpenImageIO's header reader needs, "" for others.
std::string image_extension(const unsigned char* bytes, int size) {
    if (size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0) return ".png";
    if (size >= 3 && std::memcmp(bytes, "\xff\xd8\xff", 3) == 0) return ".jpg";
    return "";
}

// Why an image's bytes must not be decoded: not PNG or JPEG, an unreadable header, or a size over the memory
// budget. The decoded RGBA (up to 16 bits), tinygltf's copy of it and our float texture with its mipmaps come
// to about 48 bytes a pixel.
std::optional<std::string> image_refusal(const unsigned char* bytes, int size) {
    const std::string ext = image_extension(bytes, size);
    if (ext.empty()) return "is neither PNG nor JPEG (glTF 2.0 images are image/png or image/jpeg)";
    const std::optional<ImageHeader> h = read_image_header(bytes, std::size_t(size), ext);
    if (!h || h->width <= 0 || h->height <= 0) return "has no readable " + ext.substr(1) + " header";
    return over_memory_budget(double(h->width) * double(h->height) * 48.0,
                              "a " + std::to_string(h->width) + " x " + std::to_string(h->height) + " image");
}

// tinygltf hands an image stored in a bufferView over as &buffer.data[byteOffset] and byteLength, unchecked:
// the view must lie inside its buffer (sum checked for overflow) before a byte of it is read.
std::optional<std::string> image_view_refusal(const tinygltf::Image& image, const Model& m) {
    if (image.bufferView < 0) return std::nullopt;
    if (std::size_t(image.bufferView) >= m.bufferViews.size()) return "names a bufferView that does not exist";
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(image.bufferView)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= m.buffers.size()) return "names a buffer that does not exist";
    const std::size_t size = m.buffers[std::size_t(view.buffer)].data.size();
    std::size_t end = 0;
    if (__builtin_add_overflow(view.byteOffset, view.byteLength, &end) || end > size || view.byteLength > INT_MAX)
        return "reads past the end of buffer " + std::to_string(view.buffer) + " (bufferView " +
               std::to_string(image.bufferView) + " has byteOffset " + std::to_string(view.byteOffset) +
               " and byteLength " + std::to_string(view.byteLength) + ", the buffer has " + std::to_string(size) +
               " bytes)";
    return std::nullopt;
}

// tinygltf's image decoder (stb_image), called only once the bytes are known to be inside their buffer and the
// header to fit the memory budget. `model`: the Model being loaded, whose buffers hold bufferView images.
bool load_image_within_budget(tinygltf::Image* image, const int index, std::string* err, std::string* warn,
                              int width, int height, const unsigned char* bytes, int size, void* model) {
    std::optional<std::string> why = image_view_refusal(*image, *static_cast<const Model*>(model));
    if (!why) why = image_refusal(bytes, size);
    if (why) {
        if (err) *err += "images." + std::to_string(index) + ": the image " + *why;
        return false;
    }
    return tinygltf::LoadImageData(image, index, err, warn, width, height, bytes, size, nullptr);
}

// The JSON text of a .gltf, or of a .glb's first chunk (12-byte header, then chunk length, type, data).
std::string json_part(const std::string& bytes, bool binary) {
    if (!binary) return bytes;
    if (bytes.size() < 20) return "";
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    return bytes.substr(20, std::min<std::size_t>(length, bytes.size() - 20));
}

void check_nesting(const std::string& path, bool binary) {
    int depth = json_nesting_depth(json_part(read_file(path, "glTF file"), binary));
    if (depth > max_nesting_depth)
        throw InputError(path, "", "the JSON nests deeper than " + std::to_string(max_nesting_depth) + " levels");
}

Model read_model(const std::string& path) {
    if (auto why = not_a_regular_file(path)) throw InputError(path, "", "cannot read glTF file: " + *why);
    bool binary = is_binary_gltf(path);
    check_nesting(path, binary);
    Model model;
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(regular_files_only());
    loader.SetImageLoader(&load_image_within_budget, &model);
    std::string err, warn;
    bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path) : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) throw InputError(path, "", "cannot load glTF: " + one_line(err.empty() ? warn : err));
    return model;
}

// --- accessors -----------------------------------------------------------------------------------------

// Where an accessor's elements are: element i starts at data + i * stride (data null: all zeros).
struct AccessorData {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int components = 0;
    int component_type = 0;
    bool normalized = false;
};

// a + b and a * b, false when the result does not fit in std::size_t (hostile offsets near 2^64).
bool add(std::size_t a, std::size_t b, std::size_t& out) { return !__builtin_add_overflow(a, b, &out); }
bool mul(std::size_t a, std::size_t b, std::size_t& out) { return !__builtin_mul_overflow(a, b, &out); }

// The bytes [offset, offset + length) of a buffer view, checked against its buffer.
const unsigned char* view_bytes(const Model& m, int view_index, const std::string& accessor, const std::string& where) {
    check_index(view_index, m.bufferViews.size(), "bufferView", where);
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(view_index)];
    check_index(view.buffer, m.buffers.size(), "buffer", where);
    const tinygltf::Buffer& buffer = m.buffers[std::size_t(view.buffer)];
    std::size_t end = 0;
    if (!add(view.byteOffset, view.byteLength, end) || end > buffer.data.size())
        fail(where, accessor + " reads past the end of buffer " + std::to_string(view.buffer) + " (bufferView " +
                        std::to_string(view_index) + " has byteOffset " + std::to_string(view.byteOffset) +
                        " and byteLength " + std::to_string(view.byteLength) + ", the buffer has " +
                        std::to_string(buffer.data.size()) + " bytes)");
    return buffer.data.data() + view.byteOffset;
}

// Bytes an accessor spans in its view: byteOffset + stride * (count - 1) + element; false on overflow.
bool accessor_span(std::size_t offset, std::size_t stride, std::size_t count, std::size_t element, std::size_t& out) {
    if (count == 0) return out = 0, true;
    std::size_t steps = 0, start = 0;
    return mul(stride, count - 1, steps) && add(offset, steps, start) && add(start, element, out);
}

// The decoded elements must fit in the memory budget (an accessor without a bufferView is zeros of any count).
void check_count_budget(std::size_t count, const std::string& name, const std::string& where) {
    if (auto why = over_memory_budget(double(count) * 16.0, std::to_string(count) + " elements"))
        fail(where, name + " " + *why);
}

AccessorData access(const Model& m, int index, const std::string& where) {
    check_index(index, m.accessors.size(), "accessor", where);
    const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
    std::string name = "accessor " + std::to_string(index);
    if (a.sparse.isSparse) fail(where, name + " is sparse; sparse accessors are not supported");
    AccessorData d;
    d.count = a.count, d.component_type = a.componentType, d.normalized = a.normalized;
    d.components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
    int component_size = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
    if (d.components <= 0 || component_size <= 0) fail(where, name + " has an invalid type or componentType");
    std::size_t element = std::size_t(d.components * component_size);
    if (a.bufferView < 0) {  // no buffer view: zeros (glTF 2.0, 3.6.2.1), of a count only the budget bounds
        check_count_budget(d.count, name, where);
        return d;
    }
    const unsigned char* bytes = view_bytes(m, a.bufferView, name, where);
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(a.bufferView)];
    d.stride = view.byteStride ? view.byteStride : element;
    std::size_t needed = 0;
    if (d.stride < element || !accessor_span(a.byteOffset, d.stride, d.count, element, needed) || needed > view.byteLength)
        fail(where, name + " reads past the end of its bufferView " + std::to_string(a.bufferView) + " (byteOffset " +
                        std::to_string(a.byteOffset) + ", count " + std::to_string(d.count) + ", stride " +
                        std::to_string(d.stride) + ", the view has " + std::to_string(view.byteLength) + " bytes)");
    d.data = bytes + a.byteOffset;
    return d;
}

template <class T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

// Component c of element i as a float; normalized integers map to [0, 1] or [-1, 1].
float component(const AccessorData& d, std::size_t i, int c) {
    if (!d.data) return 0.0f;
    int size = tinygltf::GetComponentSizeInBytes(std::uint32_t(d.component_type));
    const unsigned char* p = d.data + i * d.stride + std::size_t(c * size);
    switch (d.component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return float(*p) / (d.normalized ? 255.0f : 1.0f);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return float(load<std::uint16_t>(p)) / (d.normalized ? 65535.0f : 1.0f);
    case TINYGLTF_COMPONENT_TYPE_BYTE: return d.normalized ? std::max(float(load<std::int8_t>(p)) / 127.0f, -1.0f) : float(load<std::int8_t>(p));
    case TINYGLTF_COMPONENT_TYPE_SHORT: return d.normalized ? std::max(float(load<std::int16_t>(p)) / 32767.0f, -1.0f) : float(load<std::int16_t>(p));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return float(load<std::uint32_t>(p));
    default: return 0.0f;
    }
}

std::vector<glm::vec3> read_vec3(const Model& m, int index, const std::string& where) {
    AccessorData d = access(m, index, where);
    if (d.components != 3 || d.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(where, "accessor " + std::to_string(index) + " must be a VEC3 of FLOAT (5126)");
    std::vector<glm::vec3> out(d.count);
    for (std::size_t i = 0; i < d.count; ++i) out[i] = {component(d, i, 0), component(d, i, 1), component(d, i, 2)};
    return out;
}

// TANGENT: a VEC4 of FLOAT, xyz the tangent, w = +1 or -1 the handedness (glTF 2.0, 3.7.2.1).
std::vector<glm::vec4> read_tangents(const Model& m, int index, const std::string& where) {
    AccessorData d = access(m, index, where);
    if (d.components != 4 || d.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(where, "accessor " + std::to_string(index) + " must be a VEC4 of FLOAT (5126)");
    std::vector<glm::vec4> out(d.count);
    for (std::size_t i = 0; i < d.count; ++i)
        out[i] = {component(d, i, 0), component(d, i, 1), component(d, i, 2), component(d, i, 3)};
    return out;
}

bool is_uv_component(const AccessorData& d) {
    if (d.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT) return true;
    return d.normalized && (d.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                            d.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
}

std::vector<glm::vec2> read_uv(const Model& m, int index, const std::string& where) {
    AccessorData d = access(m, index, where);
    if (d.components != 2 || !is_uv_component(d))
        fail(where, "accessor " + std::to_string(index) + " must be a VEC2 of FLOAT or normalized UNSIGNED_BYTE/SHORT");
    std::vector<glm::vec2> out(d.count);
    for (std::size_t i = 0; i < d.count; ++i) out[i] = {component(d, i, 0), component(d, i, 1)};
    return out;
}

bool is_index_type(int t) {
    return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

std::vector<std::uint32_t> read_indices(const Model& m, int index, const std::string& where) {
    AccessorData d = access(m, index, where);
    if (d.components != 1 || !is_index_type(d.component_type))
        fail(where, "accessor " + std::to_string(index) + " must be a SCALAR of UNSIGNED_BYTE, _SHORT or _INT");
    std::vector<std::uint32_t> out(d.count);
    for (std::size_t i = 0; i < d.count; ++i) out[i] = std::uint32_t(component(d, i, 0));
    if (d.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT && d.data)  // exact, beyond float's 2^24
        for (std::size_t i = 0; i < d.count; ++i) out[i] = load<std::uint32_t>(d.data + i * d.stride);
    return out;
}

// --- primitives ----------------------------------------------------------------------------------------

// Triangle list from the primitive's vertex order (`order`), by mode: 4 list, 5 strip, 6 fan.
std::vector<std::uint32_t> triangles(const std::vector<std::uint32_t>& order, int mode) {
    std::vector<std::uint32_t> tri;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        tri.assign(order.begin(), order.begin() + std::ptrdiff_t(order.size() / 3 * 3));
        return tri;
    }
    for (std::size_t i = 2; i < order.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) tri.insert(tri.end(), {order[0], order[i - 1], order[i]});
        else if (i % 2 == 0) tri.insert(tri.end(), {order[i - 2], order[i - 1], order[i]});
        else tri.insert(tri.end(), {order[i - 1], order[i - 2], order[i]});  // keeps the strip's winding
    }
    return tri;
}

void check_mode(int mode, const std::string& where) {
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
        fail(where + ".mode", "only triangles (modes 4, 5, 6) are supported, got " + std::to_string(mode));
}

std::vector<std::uint32_t> vertex_order(const Model& m, const tinygltf::Primitive& p, std::size_t vertex_count,
                                        const std::string& where) {
    if (p.indices < 0) {
        std::vector<std::uint32_t> order(vertex_count);
        for (std::size_t i = 0; i < vertex_count; ++i) order[i] = std::uint32_t(i);
        return order;
    }
    std::vector<std::uint32_t> order = read_indices(m, p.indices, where + ".indices");
    for (std::size_t i = 0; i < order.size(); ++i)
        if (order[i] >= vertex_count)
            fail(where + ".indices", "index " + std::to_string(order[i]) + " (element " + std::to_string(i) +
                                         " of accessor " + std::to_string(p.indices) + ") is out of range: the primitive has " +
                                         std::to_string(vertex_count) + " vertices");
    return order;
}

int attribute(const tinygltf::Primitive& p, const std::string& name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

template <class T>
void check_count(const std::vector<T>& v, std::size_t n, const std::string& where) {
    if (!v.empty() && v.size() != n)
        fail(where, "has " + std::to_string(v.size()) + " elements, POSITION has " + std::to_string(n));
}

// One primitive in the glTF scene's world space (`world`: its node's transform).
Mesh convert_primitive(const Model& m, int mesh_index, int prim_index, const glm::mat4& world) {
    const tinygltf::Primitive& p = m.meshes[std::size_t(mesh_index)].primitives[std::size_t(prim_index)];
    std::string where = key("meshes", mesh_index) + ".primitives." + std::to_string(prim_index);
    int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    check_mode(mode, where);
    int pos = attribute(p, "POSITION");
    if (pos < 0) fail(where + ".attributes", "required attribute POSITION is missing");
    Mesh mesh;
    mesh.positions = read_vec3(m, pos, where + ".attributes.POSITION");
    if (int n = attribute(p, "NORMAL"); n >= 0) mesh.normals = read_vec3(m, n, where + ".attributes.NORMAL");
    if (int t = attribute(p, "TEXCOORD_0"); t >= 0) mesh.uvs = read_uv(m, t, where + ".attributes.TEXCOORD_0");
    if (int t = attribute(p, "TANGENT"); t >= 0 && !mesh.normals.empty())  // ignored without normals (glTF)
        mesh.tangents = read_tangents(m, t, where + ".attributes.TANGENT");
    check_count(mesh.normals, mesh.positions.size(), where + ".attributes.NORMAL");
    check_count(mesh.uvs, mesh.positions.size(), where + ".attributes.TEXCOORD_0");
    check_count(mesh.tangents, mesh.positions.size(), where + ".attributes.TANGENT");
    mesh.indices = triangles(vertex_order(m, p, mesh.positions.size(), where), mode);
    if (p.material >= 0) check_index(p.material, m.materials.size(), "material", where + ".material");
    mesh.material = p.material;
    // Alpha-blended surfaces cast no shadow here (as in most engines' shadow passes): ShadowsSpot wraps its
    // light in such a gizmo, which would otherwise block all of it.
    if (p.material >= 0) mesh.casts_shadows = m.materials[std::size_t(p.material)].alphaMode != "BLEND";
    if (mesh.normals.empty()) make_flat_normals(mesh);
    transform_mesh(mesh, world);
    return mesh;
}

// --- materials and textures ----------------------------------------------------------------------------

Wrap wrap_mode(int gl) {
    if (gl == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return Wrap::clamp;
    if (gl == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return Wrap::mirror;
    return Wrap::repeat;
}

// minFilter: NEAREST -> nearest, LINEAR -> bilinear, any *_MIPMAP_* or absent -> trilinear.
Filter filter_mode(int gl) {
    if (gl == TINYGLTF_TEXTURE_FILTER_NEAREST) return Filter::nearest;
    if (gl == TINYGLTF_TEXTURE_FILTER_LINEAR) return Filter::bilinear;
    return Filter::trilinear;
}

Sampler sampler_of(const Model& m, int index, const std::string& where) {
    Sampler s;
    if (index < 0) return s;
    check_index(index, m.samplers.size(), "sampler", where);
    const tinygltf::Sampler& g = m.samplers[std::size_t(index)];
    s.filter = filter_mode(g.minFilter);
    s.wrap_u = wrap_mode(g.wrapS);
    s.wrap_v = wrap_mode(g.wrapT);
    return s;
}

float image_channel(const tinygltf::Image& img, std::size_t i) {
    if (img.bits == 16) return float(load<std::uint16_t>(&img.image[2 * i])) / 65535.0f;
    return float(img.image[i]) / 255.0f;
}

// A decoded glTF image (8 or 16 bits per channel) as a linear texture: colour from sRGB (srgb) or as stored
// (data: normal maps), alpha as is.
Texture texture_of(const tinygltf::Image& img, const std::string& name, bool srgb, const std::string& where) {
    std::size_t n = std::size_t(img.width) * std::size_t(img.height), comps = std::size_t(img.component);
    if (img.width <= 0 || img.height <= 0 || (img.bits != 8 && img.bits != 16) || comps < 1 || comps > 4 ||
        img.image.size() < n * comps * std::size_t(img.bits / 8))
        fail(where, "image data could not be decoded");
    Image out(img.width, img.height);
    for (std::size_t i = 0; i < n; ++i) {
        auto c = [&](std::size_t k) { return image_channel(img, i * comps + std::min(k, comps - 1)); };
        bool grey = comps <= 2;
        float a = (comps == 2 || comps == 4) ? c(comps - 1) : 1.0f;
        auto decode = [&](float x) { return srgb ? srgb_to_linear(x) : x; };
        out.rgba[i] = glm::vec4(decode(c(0)), decode(c(grey ? 0 : 1)), decode(c(grey ? 0 : 2)), a);
    }
    return make_texture(name, out);
}

std::string image_name(const tinygltf::Image& img, int index) {
    if (!img.name.empty()) return img.name;
    if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0) return img.uri;
    return "image_" + std::to_string(index);
}

// (glTF image index, decoded from sRGB) -> index into ModelAsset::textures, filled as textures are met.
using ImageTable = std::map<std::pair<int, bool>, int>;

int texture_for(const Model& m, int texture_index, ModelAsset& asset, ImageTable& images, Sampler& sampler,
                const std::string& where, bool srgb = true) {
    check_index(texture_index, m.textures.size(), "texture", where);
    const tinygltf::Texture& t = m.textures[std::size_t(texture_index)];
    std::string tex_where = key("textures", texture_index);
    sampler = sampler_of(m, t.sampler, tex_where + ".sampler");
    if (t.source < 0) fail(tex_where + ".source", "the texture has no image");
    check_index(t.source, m.images.size(), "image", tex_where + ".source");
    auto [it, added] = images.emplace(std::make_pair(t.source, srgb), int(asset.textures.size()));
    if (added) {
        const tinygltf::Image& img = m.images[std::size_t(t.source)];
        asset.textures.push_back(texture_of(img, image_name(img, t.source), srgb, key("images", t.source)));
    }
    return it->second;
}

Material convert_material(const Model& m, int index, ModelAsset& asset, ImageTable& images) {
    const tinygltf::Material& g = m.materials[std::size_t(index)];
    std::string where = key("materials", index);
    Material mat;
    mat.name = g.name.empty() ? "material_" + std::to_string(index) : g.name;
    const std::vector<double>& f = g.pbrMetallicRoughness.baseColorFactor;
    if (f.size() >= 3) mat.diffuse = glm::vec3(float(f[0]), float(f[1]), float(f[2]));
    mat.specular = glm::vec3(0.0f);
    mat.double_sided = g.doubleSided;
    int tex = g.pbrMetallicRoughness.baseColorTexture.index;
    if (tex >= 0)
        mat.diffuse_texture = texture_for(m, tex, asset, images, mat.sampler, where + ".pbrMetallicRoughness.baseColorTexture");
    if (int n = g.normalTexture.index; n >= 0) {  // 15.2: a tangent-space normal map, read as stored
        mat.normal_texture = texture_for(m, n, asset, images, mat.normal_sampler, where + ".normalTexture", false);
        mat.normal_scale = float(g.normalTexture.scale);
    }
    return mat;
}

// --- nodes ---------------------------------------------------------------------------------------------

glm::mat4 local_matrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        float v[16];
        for (int i = 0; i < 16; ++i) v[i] = float(n.matrix[std::size_t(i)]);
        return glm::make_mat4(v);  // both column-major
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (n.translation.size() == 3)
        t = glm::translate(t, glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2])));
    if (n.rotation.size() == 4)  // glTF: x, y, z, w; glm::quat: w, x, y, z
        r = glm::mat4_cast(glm::normalize(glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                                                    float(n.rotation[2]))));
    if (n.scale.size() == 3) s = glm::scale(s, glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2])));
    return t * r * s;
}

int node_light(const tinygltf::Node& n) {
    auto it = n.extensions.find("KHR_lights_punctual");
    if (it == n.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return -2;
    const tinygltf::Value& v = it->second.Get("light");
    return v.IsNumber() ? v.GetNumberAsInt() : -1;
}

glm::vec3 world_point(const glm::mat4& w) { return glm::vec3(w[3]); }

glm::vec3 world_direction(const glm::mat4& w, glm::vec3 local) {
    glm::vec3 d = glm::mat3(w) * local;
    return glm::length(d) > 0.0f ? glm::normalize(d) : local;
}

LightType light_type(const std::string& type, const std::string& where) {
    if (std::optional<LightType> t = find_enum(light_type_names, type)) return *t;
    fail(where + ".type", "unknown light type \"" + type + "\"; allowed: point, spot, directional");
}

Light convert_light(const Model& m, int index, const glm::mat4& world, const std::string& where) {
    check_index(index, m.lights.size(), "light", where);
    const tinygltf::Light& g = m.lights[std::size_t(index)];
    Light l;
    l.name = g.name.empty() ? "light_" + std::to_string(index) : g.name;
    l.type = light_type(g.type, "extensions.KHR_lights_punctual.lights." + std::to_string(index));
    if (g.color.size() >= 3) l.color = glm::vec3(float(g.color[0]), float(g.color[1]), float(g.color[2]));
    l.intensity = float(g.intensity);
    l.position = world_point(world);
    l.direction = world_direction(world, {0.0f, 0.0f, -1.0f});
    l.inner_cone_deg = float(glm::degrees(g.spot.innerConeAngle));
    l.outer_cone_deg = float(glm::degrees(g.spot.outerConeAngle));
    return l;
}

std::optional<ModelCamera> convert_camera(const Model& m, int index, const glm::mat4& world, const std::string& where) {
    check_index(index, m.cameras.size(), "camera", where);
    const tinygltf::Camera& g = m.cameras[std::size_t(index)];
    if (g.type != "perspective") return std::nullopt;
    ModelCamera c;
    c.eye = world_point(world);
    c.forward = world_direction(world, {0.0f, 0.0f, -1.0f});
    c.up = world_direction(world, {0.0f, 1.0f, 0.0f});
    c.yfov_deg = float(glm::degrees(g.perspective.yfov));
    c.znear = float(g.perspective.znear);
    c.zfar = float(g.perspective.zfar);
    c.aspect = float(g.perspective.aspectRatio);
    return c;
}

std::string mesh_name(const Model& m, const tinygltf::Node& n, int mesh_index, int prim_index) {
    const tinygltf::Mesh& mesh = m.meshes[std::size_t(mesh_index)];
    std::string name = !n.name.empty() ? n.name : !mesh.name.empty() ? mesh.name : "mesh_" + std::to_string(mesh_index);
    return mesh.primitives.size() > 1 ? name + "." + std::to_string(prim_index) : name;
}

void add_node_mesh(const Model& m, const tinygltf::Node& n, const glm::mat4& world, ModelAsset& asset,
                   const std::string& where) {
    check_index(n.mesh, m.meshes.size(), "mesh", where + ".mesh");
    const tinygltf::Mesh& mesh = m.meshes[std::size_t(n.mesh)];
    for (int p = 0; p < int(mesh.primitives.size()); ++p) {
        asset.meshes.push_back(convert_primitive(m, n.mesh, p, world));
        asset.meshes.back().name = mesh_name(m, n, n.mesh, p);
    }
}

// Depth-first walk from node `index`; `path` holds the nodes above it, to catch cycles.
void visit(const Model& m, int index, const glm::mat4& parent, ModelAsset& asset, std::vector<int>& path) {
    std::string where = key("nodes", index);
    if (std::find(path.begin(), path.end(), index) != path.end())
        fail(where + ".children", "the node hierarchy has a cycle through node " + std::to_string(index));
    if (path.size() >= std::size_t(max_nesting_depth))
        fail(where, "the node hierarchy is deeper than " + std::to_string(max_nesting_depth) + " levels");
    const tinygltf::Node& n = m.nodes[std::size_t(index)];
    glm::mat4 world = parent * local_matrix(n);
    if (n.mesh >= 0) add_node_mesh(m, n, world, asset, where);
    if (n.camera >= 0 && !asset.camera) asset.camera = convert_camera(m, n.camera, world, where + ".camera");
    if (int l = node_light(n); l != -2)
        asset.lights.push_back(convert_light(m, l, world, where + ".extensions.KHR_lights_punctual.light"));
    path.push_back(index);
    for (int child : n.children) {
        check_index(child, m.nodes.size(), "node", where + ".children");
        visit(m, child, world, asset, path);
    }
    path.pop_back();
}

// The default scene's root nodes; without any scene, every node that is nobody's child.
std::vector<int> root_nodes(const Model& m) {
    if (!m.scenes.empty()) {
        int s = m.defaultScene >= 0 ? m.defaultScene : 0;
        check_index(s, m.scenes.size(), "scene", "scene");
        for (int n : m.scenes[std::size_t(s)].nodes) check_index(n, m.nodes.size(), "node", key("scenes", s) + ".nodes");
        return m.scenes[std::size_t(s)].nodes;
    }
    std::vector<bool> child(m.nodes.size(), false);
    for (const tinygltf::Node& n : m.nodes)
        for (int c : n.children)
            if (c >= 0 && std::size_t(c) < child.size()) child[std::size_t(c)] = true;
    std::vector<int> roots;
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
        if (!child[i]) roots.push_back(int(i));
    return roots;
}

ModelAsset convert(const Model& m, const std::string& path) {
    ModelAsset asset;
    asset.path = path;
    ImageTable images;
    for (int i = 0; i < int(m.materials.size()); ++i) asset.materials.push_back(convert_material(m, i, asset, images));
    std::vector<int> stack;
    for (int root : root_nodes(m)) visit(m, root, glm::mat4(1.0f), asset, stack);
    return asset;
}

int line_in_file(const std::string& path, const std::string& key_path) {
    if (is_binary_gltf(path)) return 0;
    return line_of(json_key_lines(read_text(path)), key_path);
}

} // namespace

ModelAsset load_gltf(const std::string& path) {
    Model model = read_model(path);
    try {
        return convert(model, path);
    } catch (const KeyError& e) {
        throw InputError(path, e.key_path, e.message, line_in_file(path, e.key_path));
    }
}

} // namespace rt
