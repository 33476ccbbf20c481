// Cube maps (section 15.3): six square faces around a centre, looked up by direction.
//
// Faces follow GL's order and orientation (OpenGL 4.6 core, table 8.19 "Selection of cube map images"):
// face 0..5 = +x, -x, +y, -y, +z, -z. For a direction d, the major axis (largest |d_i|) picks the face; with
// ma = |d_major| and (sc, tc) from table 8.19, the face coordinate is s = (sc/ma + 1)/2, t = (tc/ma + 1)/2.
// Within a face, s runs left to right and t from the TOP row (t = 0) down, which is texture.h's uv
// convention (u = s, v = t), so a face is an ordinary Texture and GL's face images load top row first.
// Ties between axes (directions exactly on an edge or corner) go to x over y over z, every time.
// Directions are world-space and need not be unit length; a zero or non-finite direction reads face +x centre.
#pragma once

#include "core/image.h"
#include "core/texture.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <string>

namespace rt {

// A cube map: six square faces of `size` x `size` texels at level 0, each with its own mip chain (texture.h).
struct CubeMap {
    std::string name;
    int size = 0;                  // texels per face side, level 0
    std::array<Texture, 6> faces;  // GL order +x, -x, +y, -y, +z, -z
};

// Where a direction lands: face index (0..5) and uv on that face (texture.h convention), in [0,1]^2.
struct CubeCoord {
    int face = 0;
    glm::vec2 uv{0.5f};
};

CubeCoord cube_coord(glm::vec3 direction);       // table 8.19, ties x > y > z
glm::vec3 cube_direction(int face, glm::vec2 uv);  // the inverse: a unit direction through uv on `face`

// Samples the cube map along `direction` with `filter`, seamlessly: bilinear taps that fall off a face read
// the neighbouring face's texels (GL's TEXTURE_CUBE_MAP_SEAMLESS). `lod` as texture.h: log2 of the footprint
// in level-0 texels; trilinear blends two levels, nearest and bilinear read level 0.
glm::vec4 sample_cube(const CubeMap& cube, glm::vec3 direction, Filter filter, float lod);

// Level of detail of a lookup whose direction spreads by `angle` radians across one pixel: the footprint in
// level-0 texels near the face centre, where a texel subtends 2 / size radians.
float cube_lod(const CubeMap& cube, float angle);

// Builders: from six face images in GL order; from OpenEXR's one-strip cube layout (OpenImageIO reports
// "oiio:updirection"/"textureformat" = "CubeFace Environment"); from a latitude-longitude image resampled to
// `size` texels per face.
CubeMap cube_from_faces(const std::string& name, std::array<Image, 6> faces);
CubeMap cube_from_strip(const std::string& name, const Image& strip);
// The same resampled to `size` texels per face (the overload above keeps the strip's face size).
CubeMap cube_from_strip(const std::string& name, const Image& strip, int size);
CubeMap cube_from_latlong(const std::string& name, const Image& latlong, int size);
// The same with the lat-long image's pixel convention made explicit: OpenEXR's (OpenImageIO reports
// "oiio:sampleborder" = 1: the first row lies on the +y pole and the first and last columns both on
// longitude +-pi) when `sample_border`, else pixel centres at ((i + 0.5) / width, (j + 0.5) / height), which
// the overload above assumes. Directions follow OpenEXR's ImfEnvmap.h either way: +y at the top row, +z in the
// middle column, +x a quarter of the way in from the left.
CubeMap cube_from_latlong(const std::string& name, const Image& latlong, int size, bool sample_border);

// A latitude-longitude panorama as cube_from_latlong reads it: the environment as the scene gave it, before any
// resampling to a cube.
struct LatLongMap {
    Image image;                 // linear RGB(A), top row at +y
    bool sample_border = false;  // cube_from_latlong's pixel convention
    bool empty() const { return image.width == 0; }
};

// The panorama's bilinear value along world-space `direction` (any length; a zero or non-finite one reads +x),
// longitude wrapped, latitude clamped at the poles: what cube_from_latlong stores at a texel centre, taken at
// the direction itself.
glm::vec4 sample_latlong(const LatLongMap& map, glm::vec3 direction);

// An environment at infinity (15.3): seen as the background of both renderers and in mirrors.
// Two forms of it, for the two evaluators of 15.3:
//   - `cube`: what a real-time renderer looks up (textureCube), environment.size texels a face;
//   - the source the scene names, at its own resolution: `latlong` for a panorama, `source_cube` for a cube
//     strip that environment.size resampled; neither when `cube` is the source itself (six faces, or a strip
//     at its own size).
struct Environment {
    CubeMap cube;                 // empty (size 0) = no environment: the background colour is used
    float intensity = 1.0f;       // radiance scale, linear
    Filter filter = Filter::bilinear;
    LatLongMap latlong;           // the panorama `cube` was resampled from, or empty
    CubeMap source_cube;          // the strip's faces at their own size when `cube` resampled them, or empty

    bool present() const { return cube.size > 0; }
};

} // namespace rt
