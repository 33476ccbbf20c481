// Height fields (section 15.2, Figure 15.2): the ground truth of normal mapping. A height field names a
// displacement h(u, v) of a flat rectangle; from it the scene loader builds
//   (a) for the truth only:  the fine displaced mesh, its normals from the exact gradient of h;
//   (b) for the raster only: the coarse flat rectangle with a tangent-space normal map baked from the exact
//       gradient at `map_resolution`^2 texels, quantised to `bit_depth` bits per channel as an 8- or 16-bit
//       texture stores it.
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

// h(u, v), scene units, with f = frequency and A = amplitude:
//   sinusoid: A sin(2 pi f u) sin(2 pi f v)          (f periods per side, h in [-A, A])
//   bumps:    A sin^2(pi f u) sin^2(pi f v)          (f x f smooth round bumps, h in [0, A])
//   image:    A g(u, v), g the grey image (values as stored, usually [0, 1]) interpolated by Catmull-Rom
//             splines through its texel centres (texture.h's uv convention, clamped at the borders): C1, so
//             the fine mesh's normals and the baked map both come from an exact, continuous gradient
//             (bilinear interpolation's gradient jumps at every texel edge)
enum class HeightPattern { sinusoid, bumps, image };

// A grey image as heights: width x height values, top row (v = 0) first.
struct HeightImage {
    int width = 0;
    int height = 0;
    std::vector<float> values;
};

struct HeightFieldParams {
    glm::vec2 size{4.0f, 4.0f};     // object space, scene units
    HeightPattern pattern = HeightPattern::bumps;
    float amplitude = 0.1f;         // scene units, >= 0
    float frequency = 4.0f;         // per side of the rectangle, > 0 (sinusoid, bumps)
    HeightImage image;              // pattern image: the grey heights g
    int subdivisions = 1;           // of the coarse (raster) mesh, per side
    int fine_subdivisions = 256;    // of the fine (truth) mesh, per side: 2 n^2 triangles
    int map_resolution = 256;       // texels per side of the baked normal map
    int bit_depth = 8;              // 8 or 16 bits per channel
};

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

// Rounds a value in [0, 1] to the nearest of the 2^bits levels an integer texture channel can hold.
float quantise(float c, int bits);

} // namespace rt
