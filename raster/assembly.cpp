#include "raster/assembly.h"

#include "core/error.h"
#include "raster/clip.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace rt::raster {

namespace {

constexpr std::size_t chunk_triangles = 16384;
static_assert(chunk_triangles * (max_clip_vertices - 2) <= chunk_index_mask);

struct ChunkRange {
    int mesh = 0;
    std::size_t first = 0, last = 0;  // triangle range of the mesh
};

// Chunks of the meshes the view draws (all but those of view.hidden_object).
std::vector<ChunkRange> make_chunks(const Scene& scene, const View& view) {
    std::vector<ChunkRange> chunks;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        if (scene.meshes[m].object_id == view.hidden_object) continue;
        std::size_t n = scene.meshes[m].indices.size() / 3;
        RT_CHECK(n < piece_flag && scene.meshes[m].positions.size() < clipped_flag);
        for (std::size_t first = 0; first < n; first += chunk_triangles)
            chunks.push_back({int(m), first, std::min(n, first + chunk_triangles)});
    }
    RT_CHECK(chunks.size() < (std::size_t(1) << (32 - chunk_index_bits)));
    return chunks;
}

// Setup of whole triangle `tri` of mesh `mesh` from the vertex stage's window positions.
RasterTri setup_whole(const Geometry& g, int mesh, std::uint32_t tri) {
    const Mesh& m = g.scene->meshes[std::size_t(mesh)];
    const std::uint32_t v[3] = {m.indices[3 * tri], m.indices[3 * tri + 1], m.indices[3 * tri + 2]};
    std::size_t base = g.vertices.mesh_base[std::size_t(mesh)];
    const WindowVertex p[3] = {g.vertices.window[base + v[0]], g.vertices.window[base + v[1]], g.vertices.window[base + v[2]]};
    return setup_triangle(p, v, mesh, g.width, g.height);
}

// Keeps a set-up piece when it can cover a pixel.
void keep_piece(const RasterTri& t, GeometryChunk& out, AssemblyCounts& counts) {
    if (t.area == 0) ++counts.degenerate;
    else if (t.rasterizable()) {
        out.primitives.push_back(piece_flag | std::uint32_t(out.pieces.size()));
        out.pieces.push_back(t);
    }
}

// Window positions of a clipped polygon's vertices; false when one cannot be projected.
bool project(const ClipPolygon& poly, int width, int height, WindowVertex (&w)[max_clip_vertices]) {
    for (int k = 0; k < poly.count; ++k) {
        auto pw = to_window(poly.v[std::size_t(k)].clip, width, height);
        if (!pw) return false;
        w[k] = *pw;
    }
    return true;
}

// A triangle that crosses planes: clip it, keep its new vertices, fan the polygon into set-up pieces.
void assemble_clipped(const Geometry& g, const ClipVertex (&cv)[3], int mesh, GeometryChunk& out,
                      AssemblyCounts& counts) {
    ClipPolygon poly = clip_triangle(cv[0], cv[1], cv[2]);
    if (poly.count < 3) { ++counts.culled; return; }
    ++counts.clipped;
    WindowVertex w[max_clip_vertices];
    if (!project(poly, g.width, g.height, w)) { ++counts.degenerate; return; }
    std::uint32_t first = std::uint32_t(out.clipped.size()) | clipped_flag;
    out.clipped.insert(out.clipped.end(), poly.v.begin(), poly.v.begin() + poly.count);
    for (std::uint32_t k = 1; k + 1 < std::uint32_t(poly.count); ++k) {
        const WindowVertex p[3] = {w[0], w[k], w[k + 1]};
        const std::uint32_t v[3] = {first, first + k, first + k + 1};
        keep_piece(setup_triangle(p, v, mesh, g.width, g.height), out, counts);
    }
}

void assemble_triangle(const Geometry& g, int mesh, std::uint32_t tri, GeometryChunk& out, AssemblyCounts& counts) {
    const Mesh& m = g.scene->meshes[std::size_t(mesh)];
    const std::uint32_t v[3] = {m.indices[3 * tri], m.indices[3 * tri + 1], m.indices[3 * tri + 2]};
    std::size_t base = g.vertices.mesh_base[std::size_t(mesh)];
    const std::uint8_t* oc = g.vertices.outcode.data() + base;
    ++counts.submitted;
    if ((oc[v[0]] | oc[v[1]] | oc[v[2]]) & unprojectable) { ++counts.degenerate; return; }
    if (oc[v[0]] & oc[v[1]] & oc[v[2]]) { ++counts.culled; return; }
    if (oc[v[0]] | oc[v[1]] | oc[v[2]]) {
        const glm::vec4* clip = g.vertices.clip.data() + base;
        const ClipVertex cv[3] = {mesh_vertex(m, v[0], clip[v[0]]), mesh_vertex(m, v[1], clip[v[1]]),
                                  mesh_vertex(m, v[2], clip[v[2]])};
        assemble_clipped(g, cv, mesh, out, counts);
        return;
    }
    RasterTri t = setup_whole(g, mesh, tri);
    if (t.area == 0) ++counts.degenerate;
    else if (t.rasterizable()) out.primitives.push_back(tri);
}

void add(AssemblyCounts& a, const AssemblyCounts& b) {
    a.submitted += b.submitted;
    a.clipped += b.clipped;
    a.culled += b.culled;
    a.degenerate += b.degenerate;
}

} // namespace

RasterTri Geometry::triangle(TriangleId id) const {
    const GeometryChunk& chunk = chunks[id >> chunk_index_bits];
    std::uint32_t p = chunk.primitives[id & chunk_index_mask];
    return (p & piece_flag) ? chunk.pieces[p & ~piece_flag] : setup_whole(*this, chunk.mesh, p);
}

TriangleRef Geometry::ref(TriangleId id) const {
    TriangleRef r;
    r.tri = triangle(id);
    const GeometryChunk& chunk = chunks[id >> chunk_index_bits];
    const Mesh& mesh = scene->meshes[std::size_t(chunk.mesh)];
    const glm::vec4* clip = vertices.clip.data() + vertices.mesh_base[std::size_t(chunk.mesh)];
    for (int k = 0; k < 3; ++k) {
        std::uint32_t v = r.tri.v[k];
        r.corner[k] = (v & clipped_flag) ? chunk.clipped[v & ~clipped_flag] : mesh_vertex(mesh, v, clip[v]);
    }
    return r;
}

std::size_t Geometry::triangle_count() const {
    std::size_t n = 0;
    for (const GeometryChunk& c : chunks) n += c.primitives.size();
    return n;
}

Geometry assemble(const Scene& scene, const View& view) {
    RT_CHECK(view.width > 0 && view.height > 0 && view.width <= max_image_side && view.height <= max_image_side);
    Geometry g;
    g.scene = &scene;
    g.width = view.width;
    g.height = view.height;
    g.vertices = transform_vertices(scene, view.view_projection, view.width, view.height, view.hidden_object);
    std::vector<ChunkRange> ranges = make_chunks(scene, view);
    std::vector<AssemblyCounts> counts(ranges.size());
    g.chunks.resize(ranges.size());
    tbb::parallel_for(std::size_t(0), ranges.size(), [&](std::size_t c) {
        g.chunks[c].mesh = ranges[c].mesh;
        g.chunks[c].primitives.reserve(ranges[c].last - ranges[c].first);
        for (std::size_t t = ranges[c].first; t < ranges[c].last; ++t)
            assemble_triangle(g, ranges[c].mesh, std::uint32_t(t), g.chunks[c], counts[c]);
    });
    for (const AssemblyCounts& c : counts) add(g.counts, c);
    return g;
}

} // namespace rt::raster
