// Height fields (section 15.2, Figure 15.2): the ground truth of normal mapping (the parameters, with h(u, v)'s
// patterns, are core/scene.h's HeightField). From a height field each renderer builds its own geometry:
//   (a) the truth:  the fine displaced mesh, its normals from the exact gradient of h;
//   (b) the raster: the coarse flat rectangle with a tangent-space normal map baked from the exact gradient at
//       `map_resolution`^2 texels, quantised to `bit_depth` bits per channel as an 8- or 16-bit texture stores it.
// So the difference between the two renderers is what normal mapping leaves out (silhouettes, parallax,
// self-shadowing) plus the bake's resolution and quantisation.
//
// Object space (before the object's transform): the rectangle lies in the xz plane, centred on the origin,
// size.x along x and size.y along z, displaced along +y; its uvs are those of make_plane (core/shapes.h):
// u = x / size.x + 1/2, v = z / size.y + 1/2 (v = 0 at the far edge z = -size.y/2). Its tangent frame is
// T = +x (dP/du), B = -z (-dP/dv), N = +y, so a surface normal n = (-h_x, 1, -h_z) / |.| has tangent-space
// components (-h_x, h_z, 1) / |.|, with h_x = dh/dx, h_z = dh/dz.
#pragma once

#include "core/scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>


#include <vector>

namespace rt {

// Height at (u, v), scene units (object space).
double height(const HeightFieldParams& p, glm::dvec2 uv);

// Its exact gradient (dh/dx, dh/dz) in object space: scene units of height per scene unit along x and z.
glm::dvec2 height_gradient(const HeightFieldParams& p, glm::dvec2 uv);

// Exact unit object-space normal (-h_x, 1, -h_z) / |.| at (u, v).
glm::dvec3 height_normal(const HeightFieldParams& p, glm::dvec2 uv);

// (a) The fine displaced mesh in object space: (fine_subdivisions + 1)^2 vertices with exact normals and
// make_plane's uvs.
Mesh make_fine_mesh(const HeightFieldParams& p);

// (b) The baked tangent-space normal map: texel (i, j) (j from the top row, v = 0) holds the encoded exact
// normal (n + 1) / 2 at its centre uv ((i + 0.5) / res, (j + 0.5) / res), each channel rounded to a multiple of
// 1 / (2^bit_depth - 1); alpha 1. Values are stored as is (a data texture: no sRGB).
Texture bake_normal_map(const HeightFieldParams& p, const std::string& name);

// Which renderer's geometry with_height_field_geometry builds. raster_exact_normals: the raster's coarse
// rectangle without a baked map (its material copy has no normal texture), for 15.2's exact evaluator in the
// raster, which takes each fragment's normal from height_normal at its uv (raster/exact_normals.h).
enum class GeometryFor { raster, truth, raster_exact_normals };

// `scene` with every height field built into renderer r's meshes, appended to scene.meshes: (b) for the raster
// (each map appended to scene.textures, with a copy of the object's material that names it), (a) for the truth.
// Both raster variants list their coarse meshes, with their height fields, in Scene::built.coarse_meshes.
// The build's time (the meshes and maps only, not the copy of the rest of the scene) and size go into
// Scene::built, height_fields is left empty, so building again is a no-op. A scene without height fields comes
// back as it was.
Scene with_height_field_geometry(const Scene& scene, GeometryFor r);

// `scene` itself when it has no height field to build (no copy), else `storage` set to
// with_height_field_geometry(scene, r). The result lives as long as both.
const Scene& height_field_geometry(const Scene& scene, GeometryFor r, Scene& storage);

// Whether the scene has height fields, built or not: the plan's normal_map (15.2) and the truth's mask.
bool has_height_fields(const Scene& scene);

// Rounds a value in [0, 1] to the nearest of the 2^bits levels an integer texture channel can hold.
float quantise(float c, int bits);

} // namespace rt
