#include "raster/fragment.h"

#include "core/normal_map.h"
#include "raster/interpolate.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace rt::raster {

namespace {

// Unit vector along v, or `fallback` when v has no usable length.
glm::vec3 normalize_or(glm::vec3 v, glm::vec3 fallback) {
    float len2 = glm::dot(v, v);
    return (len2 > 1e-30f && std::isfinite(len2)) ? v / std::sqrt(len2) : fallback;
}

// The mesh's own face normal (counter-clockwise front). The setup order is clockwise on screen, so its cross
// product points away from the viewer; a front-facing triangle's face normal is its opposite.
glm::vec3 face_normal(const ShadeContext& ctx, const TriangleRef& t, glm::vec3 position) {
    glm::vec3 n = glm::cross(t.corner[1].world - t.corner[0].world, t.corner[2].world - t.corner[0].world);
    glm::vec3 towards_eye = normalize_or(ctx.view.eye - position, glm::vec3(0.0f, 0.0f, 1.0f));
    bool front = t.tri.front_facing;
    return normalize_or(front ? -n : n, front ? towards_eye : -towards_eye);
}

// Interpolated normal, normalised (the face normal for meshes without normals), normal-mapped (15.2) when
// the material has a normal map, and facing the viewer when the material is double-sided: a back face flips
// its whole frame, i.e. the mapped normal, as glTF viewers do.
glm::vec3 shading_normal(const ShadeContext& ctx, const TriangleRef& t, const Varyings& v, const UvDerivatives& duv) {
    const Mesh& mesh = ctx.scene.meshes[std::size_t(t.tri.mesh)];
    glm::vec3 n = normalize_or(v.normal, face_normal(ctx, t, v.world));
    glm::vec3 mapped = mapped_normal(ctx.scene, mesh, {n, v.tangent, v.uv, duv.dx, duv.dy});
    bool double_sided = ctx.scene.materials[std::size_t(mesh.material)].double_sided;
    return double_sided && glm::dot(n, ctx.view.eye - v.world) < 0.0f ? -mapped : mapped;
}

void write(const OutputChannels& out, std::size_t i, const Fragment& f, glm::vec3 colour) {
    out.rgba[i] = glm::vec4(colour, 1.0f);
    out.depth[i] = f.eye_depth;
    for (int c = 0; c < 3; ++c) out.normal[3 * i + std::size_t(c)] = f.point.normal[c];
    out.object_id[i] = float(f.point.object_id);
    out.uv[2 * i] = f.point.uv.x;
    out.uv[2 * i + 1] = f.point.uv.y;
}

} // namespace

const QuadCache::Entry& QuadCache::get(const ShadeContext& ctx, TriangleId id, int qx, int qy) {
    for (int i = 0; i < count; ++i)
        if (entries[i].id == id) return entries[i];
    Entry& e = entries[count++];
    e.id = id;
    e.ref = ctx.geometry.ref(id);
    e.duv = quad_uv_derivatives(e.ref, qx, qy, {ctx.view.width, ctx.view.height}, ctx.interpolation);
    return e;
}

// Shades the covered pixels of the quad at (qx, qy) that lie in `rect`; returns how many.
std::uint64_t shade_quad(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis,
                         const OutputChannels& out, int qx, int qy, QuadCache& quad, std::span<float> visibility) {
    quad.count = 0;
    std::uint64_t shaded = 0;
    for (int k = 0; k < 4; ++k) {
        int x = qx + (k & 1), y = qy + (k >> 1);
        if (x < rect.x0 || x > rect.x1 || y < rect.y0 || y > rect.y1) continue;
        TriangleId id = vis.triangle[vis.index(x, y)];
        if (id == VisibilityBuffer::none) continue;
        const QuadCache::Entry& e = quad.get(ctx, id, qx, qy);
        Fragment f = make_fragment(ctx, id, e.ref, x, y, e.duv);
        write(out, std::size_t(y) * std::size_t(out.width) + std::size_t(x), f, shade_fragment(ctx, f, visibility));
        ++shaded;
    }
    return shaded;
}

Image make_output_image(int width, int height, glm::vec3 background) {
    Image image(width, height, glm::vec4(background, 0.0f));
    image.add_aov("depth", {"Z"}, 0.0f);
    image.add_aov("normal", {"X", "Y", "Z"}, 0.0f);
    image.add_aov("object_id", {"id"}, -1.0f);
    image.add_aov("uv", {"U", "V"}, 0.0f);
    return image;
}

OutputChannels output_channels(Image& image) {
    return {image.width, image.rgba.data(), image.aovs.at("depth").data.data(), image.aovs.at("normal").data.data(),
            image.aovs.at("object_id").data.data(), image.aovs.at("uv").data.data()};
}

Fragment make_fragment(const ShadeContext& ctx, TriangleId id, const TriangleRef& t, int x, int y,
                       const UvDerivatives& duv) {
    const Mesh& mesh = ctx.scene.meshes[std::size_t(t.tri.mesh)];
    glm::dvec3 b = screen_barycentrics(t, x, y, {ctx.view.width, ctx.view.height});
    glm::dvec3 inv_w = inverse_w(t);
    glm::dvec3 weights = varying_weights(b, inv_w, ctx.interpolation);
    Varyings v = interpolate(t, weights);
    Fragment f;
    f.x = x, f.y = y;
    f.point.position = v.world;
    f.point.normal = shading_normal(ctx, t, v, duv);
    f.point.uv = v.uv;
    f.point.duv_dx = duv.dx;
    f.point.duv_dy = duv.dy;
    f.point.material = mesh.material;
    f.point.object_id = mesh.object_id;
    f.eye_depth = float(eye_depth(b, inv_w));
    f.front_facing = t.tri.front_facing;
    f.triangle = id;
    f.corners = &t;
    f.weights = weights;
    return f;
}

glm::vec3 shade_fragment(const ShadeContext& ctx, const Fragment& f, std::span<float> visibility) {
    std::span<const float> lights;
    if (ctx.hooks.light_visibility) {
        std::fill(visibility.begin(), visibility.end(), 1.0f);
        ctx.hooks.light_visibility(f, visibility);
        lights = visibility;
    }
    std::array<glm::vec3, max_projectors> projected;
    std::span<const glm::vec3> projectors;
    if (ctx.hooks.projector_light) {
        std::span<glm::vec3> out(projected.data(), std::min(ctx.scene.projectors.size(), max_projectors));
        std::fill(out.begin(), out.end(), glm::vec3(0.0f));
        ctx.hooks.projector_light(f, out);
        projectors = out;
    }
    glm::vec3 c = shade(ctx.scene, f.point, ctx.view.eye, lights, projectors);
    return ctx.hooks.radiance ? ctx.hooks.radiance(f, c) : c;
}

std::uint64_t shade_tile(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis,
                         const OutputChannels& out) {
    std::vector<float> visibility(ctx.scene.lights.size(), 1.0f);
    QuadCache quad;
    std::uint64_t shaded = 0;
    for (int qy = rect.y0 & ~1; qy <= rect.y1; qy += 2)
        for (int qx = rect.x0 & ~1; qx <= rect.x1; qx += 2)
            shaded += shade_quad(ctx, rect, vis, out, qx, qy, quad, visibility);
    return shaded;
}

} // namespace rt::raster
