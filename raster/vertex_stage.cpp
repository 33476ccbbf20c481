#include "raster/vertex_stage.h"

#include "core/error.h"
#include "raster/clip.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace rt::raster {

namespace {

void check_mesh(const Scene& scene, const Mesh& mesh) {
    RT_CHECK(mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size());
    RT_CHECK(mesh.indices.size() % 3 == 0);
    RT_CHECK(mesh.normals.empty() || mesh.normals.size() == mesh.positions.size());
    RT_CHECK(mesh.uvs.empty() || mesh.uvs.size() == mesh.positions.size());
    RT_CHECK(mesh.tangents.empty() || mesh.tangents.size() == mesh.positions.size());
    if (!mesh.indices.empty())
        RT_CHECK(*std::max_element(mesh.indices.begin(), mesh.indices.end()) < mesh.positions.size());
}

// Vertex i of the mesh into `slot`: clip position, outcode, window position when inside.
void process_vertex(const Mesh& mesh, std::size_t i, const glm::mat4& vp, int width, int height,
                    TransformedVertices& out, std::size_t slot) {
    glm::vec4 clip = vp * glm::vec4(mesh.positions[i], 1.0f);
    std::uint8_t code = std::uint8_t(outcode(clip));
    if (code == 0) {
        auto w = to_window(clip, width, height);
        if (w) out.window[slot] = *w;
        else code = unprojectable;
    }
    out.clip[slot] = clip;
    out.outcode[slot] = code;
}

void transform_mesh(const Mesh& mesh, const glm::mat4& vp, int width, int height, TransformedVertices& out,
                    std::size_t base) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.positions.size(), 4096),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                              process_vertex(mesh, i, vp, width, height, out, base + i);
                      });
}

} // namespace

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
    return {a.clip + t * (b.clip - a.clip), a.world + t * (b.world - a.world),
            a.normal + t * (b.normal - a.normal), a.uv + t * (b.uv - a.uv), a.tangent + t * (b.tangent - a.tangent)};
}

ClipVertex mesh_vertex(const Mesh& mesh, std::uint32_t i, const glm::vec4& clip) {
    ClipVertex v;
    v.clip = clip;
    v.world = mesh.positions[i];
    if (!mesh.normals.empty()) v.normal = mesh.normals[i];
    if (!mesh.uvs.empty()) v.uv = mesh.uvs[i];
    if (!mesh.tangents.empty()) v.tangent = mesh.tangents[i];
    return v;
}

TransformedVertices transform_vertices(const Scene& scene, const glm::mat4& view_projection, int width, int height,
                                       int hidden_object) {
    TransformedVertices out;
    std::size_t total = 0;
    for (const Mesh& mesh : scene.meshes) {
        check_mesh(scene, mesh);
        out.mesh_base.push_back(std::uint32_t(total));
        if (mesh.object_id != hidden_object) total += mesh.positions.size();
    }
    RT_CHECK(total < (std::size_t(1) << 32));
    out.clip.resize(total);
    out.outcode.resize(total);
    out.window.resize(total);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        if (scene.meshes[m].object_id != hidden_object)
            transform_mesh(scene.meshes[m], view_projection, width, height, out, out.mesh_base[m]);
    return out;
}

} // namespace rt::raster
