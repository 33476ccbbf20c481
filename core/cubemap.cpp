// Cube maps (section 15.3): face selection by GL's table 8.19, seamless filtering, and the builders from
// OpenEXR's cube strip, six faces and latitude-longitude images.
#include "core/cubemap.h"

#include "core/error.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace rt {

namespace {

// Table 8.19: for face f the direction is  axis * ma + s_axis * sc + t_axis * tc, with
// (sc, tc) in [-1, 1]^2. These are the columns of that table, solved for the direction.
struct FaceFrame {
    glm::vec3 axis, s_axis, t_axis;
};

constexpr FaceFrame face_frames[6] = {
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},   // +x: sc = -rz, tc = -ry
    {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},   // -x: sc = +rz, tc = -ry
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},     // +y: sc = +rx, tc = +rz
    {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},   // -y: sc = +rx, tc = -rz
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},    // +z: sc = +rx, tc = -ry
    {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},  // -z: sc = -rx, tc = -ry
};

// The (unnormalised) direction through face coordinates (sc, tc), which may lie beyond [-1, 1] to reach
// into a neighbouring face.
glm::vec3 face_point(int face, float sc, float tc) {
    const FaceFrame& f = face_frames[face];
    return f.axis + sc * f.s_axis + tc * f.t_axis;
}

// Level `level` texel (i, j) of `face`, i and j possibly one texel outside the face: such a tap is read from
// the face that continues the plane there (GL's seamless cube filtering). A tap outside in both i and j
// (beyond a corner, where no texel exists) is the mean of the three texels meeting at that corner.
glm::vec4 texel(const CubeMap& cube, int face, int level, int i, int j);

glm::vec4 texel_in_face(const CubeMap& cube, int face, int level, int i, int j) {
    const MipLevel& m = cube.faces[std::size_t(face)].levels[std::size_t(level)];
    i = std::clamp(i, 0, m.width - 1);
    j = std::clamp(j, 0, m.height - 1);
    return m.texels[std::size_t(j) * std::size_t(m.width) + std::size_t(i)];
}

glm::vec4 texel_across_edge(const CubeMap& cube, int face, int level, int i, int j) {
    int n = cube.faces[std::size_t(face)].levels[std::size_t(level)].width;
    // The texel centre, extended onto the plane of `face`, then projected onto the cube again.
    float sc = 2.0f * (float(i) + 0.5f) / float(n) - 1.0f;
    float tc = 2.0f * (float(j) + 0.5f) / float(n) - 1.0f;
    CubeCoord c = cube_coord(face_point(face, sc, tc));
    int ci = int(std::floor(c.uv.x * float(n)));
    int cj = int(std::floor(c.uv.y * float(n)));
    return texel_in_face(cube, c.face, level, ci, cj);
}

glm::vec4 texel(const CubeMap& cube, int face, int level, int i, int j) {
    int n = cube.faces[std::size_t(face)].levels[std::size_t(level)].width;
    bool out_i = i < 0 || i >= n, out_j = j < 0 || j >= n;
    if (!out_i && !out_j) return texel_in_face(cube, face, level, i, j);
    if (out_i != out_j) return texel_across_edge(cube, face, level, i, j);
    int ii = std::clamp(i, 0, n - 1), jj = std::clamp(j, 0, n - 1);
    return (texel_in_face(cube, face, level, ii, jj) + texel_across_edge(cube, face, level, i, jj) +
            texel_across_edge(cube, face, level, ii, j)) / 3.0f;
}

glm::vec4 bilinear(const CubeMap& cube, const CubeCoord& c, int level) {
    const MipLevel& m = cube.faces[std::size_t(c.face)].levels[std::size_t(level)];
    int n = m.width;
    float x = c.uv.x * float(n) - 0.5f, y = c.uv.y * float(n) - 0.5f;
    float x0 = std::floor(x), y0 = std::floor(y);
    float fx = x - x0, fy = y - y0;
    int i = int(x0), j = int(y0);
    if (i >= 0 && i + 1 < n && j >= 0 && j + 1 < n) {
        // All four taps inside the face, where texel() reads the face's own texels: the same blend of the same
        // texels, read in place (texel() is out of line, and a mirror fragment's lookup is almost always here).
        const glm::vec4* row0 = m.texels.data() + std::size_t(j) * std::size_t(n);
        const glm::vec4* row1 = row0 + n;
        glm::vec4 top = glm::mix(row0[i], row0[i + 1], fx);
        glm::vec4 bottom = glm::mix(row1[i], row1[i + 1], fx);
        return glm::mix(top, bottom, fy);
    }
    glm::vec4 top = glm::mix(texel(cube, c.face, level, i, j), texel(cube, c.face, level, i + 1, j), fx);
    glm::vec4 bottom =
        glm::mix(texel(cube, c.face, level, i, j + 1), texel(cube, c.face, level, i + 1, j + 1), fx);
    return glm::mix(top, bottom, fy);
}

glm::vec4 nearest(const CubeMap& cube, const CubeCoord& c) {
    int n = cube.size;
    return texel_in_face(cube, c.face, 0, int(std::floor(c.uv.x * float(n))), int(std::floor(c.uv.y * float(n))));
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Bilinear lookup in an image, pixel centres at integer positions (x, y) (top row y = 0); x wraps with
// `period` columns (period <= width), y clamps.
glm::vec4 image_bilinear(const Image& img, float x, float y, int period) {
    float x0 = std::floor(x), y0 = std::floor(y);
    float fx = x - x0, fy = y - y0;
    auto px = [&](int i, int j) {
        i = ((i % period) + period) % period;
        j = std::clamp(j, 0, img.height - 1);
        return img.at(i, j);
    };
    int i = int(x0), j = int(y0);
    glm::vec4 top = glm::mix(px(i, j), px(i + 1, j), fx);
    glm::vec4 bottom = glm::mix(px(i, j + 1), px(i + 1, j + 1), fx);
    return glm::mix(top, bottom, fy);
}

// A face image of `size` x `size` whose texel (i, j) is `value(direction through its centre)`.
template <class F>
Image resample_face(int face, int size, F value) {
    Image img(size, size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            img.at(i, j) = value(cube_direction(face, {(float(i) + 0.5f) / float(size), (float(j) + 0.5f) / float(size)}));
    return img;
}

// OpenEXR's cube strip (ImfEnvmap.h, "ENVMAP_CUBE"): faces +x, -x, +y, -y, +z, -z stacked top to bottom,
// each `sof` x `sof` pixels whose centres lie on the face's edges (OpenImageIO reports oiio:sampleborder = 1).
// OpenEXR's position in face p in [0, sof-1]^2 maps to pos = p / (sof-1) * 2 - 1 and the direction is
//   +x: (1, pos.x, pos.y)  -x: (-1, pos.x, pos.y)  +y: (pos.x, 1, pos.y)  -y: (pos.x, -1, pos.y)
//   +z: (pos.x, pos.y, 1)  -z: (pos.x, pos.y, -1)
// and p lands at strip pixel (CubeMap::pixelPosition):
//   +x: (p.y, max - p.x)  -x: (sof-1 - p.y, max - p.x)  +y: (p.x, max - p.y)  -y: (p.x, min + p.y)
//   +z: (sof-1 - p.x, max - p.y)  -z: (p.x, max - p.y)
// with min/max the face's first and last row in the strip. This returns that strip pixel (continuous,
// pixel centres at integers) for a direction on `face`.
glm::vec2 exr_strip_position(int face, glm::vec3 d, int sof) {
    glm::vec3 a = glm::abs(d);
    float ma = face < 2 ? a.x : face < 4 ? a.y : a.z;
    glm::vec2 pos = face < 2 ? glm::vec2(d.y, d.z) : face < 4 ? glm::vec2(d.x, d.z) : glm::vec2(d.x, d.y);
    glm::vec2 p = (pos / ma + 1.0f) * 0.5f * float(sof - 1);
    float last = float(sof - 1);
    float min = float(face * sof), max = min + last;
    switch (face) {
    case 0: return {p.y, max - p.x};
    case 1: return {last - p.y, max - p.x};
    case 2: return {p.x, max - p.y};
    case 3: return {p.x, min + p.y};
    case 4: return {last - p.x, max - p.y};
    default: return {p.x, max - p.y};
    }
}

// Bilinear lookup within one face of the strip (clamped to the face's rows, so faces never bleed).
glm::vec4 strip_face_bilinear(const Image& strip, int face, int sof, glm::vec2 p) {
    float min = float(face * sof), max = min + float(sof - 1);
    p.x = std::clamp(p.x, 0.0f, float(sof - 1));
    p.y = std::clamp(p.y, min, max);
    int i0 = int(std::floor(p.x)), j0 = int(std::floor(p.y));
    int i1 = std::min(i0 + 1, sof - 1), j1 = std::min(j0 + 1, int(max));
    float fx = p.x - float(i0), fy = p.y - float(j0);
    glm::vec4 top = glm::mix(strip.at(i0, j0), strip.at(i1, j0), fx);
    glm::vec4 bottom = glm::mix(strip.at(i0, j1), strip.at(i1, j1), fx);
    return glm::mix(top, bottom, fy);
}

} // namespace

CubeCoord cube_coord(glm::vec3 d) {
    if (!finite(d)) return {};
    glm::vec3 a = glm::abs(d);
    int face;
    float ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0f ? 0 : 1, ma = a.x;
    } else if (a.y >= a.z) {
        face = d.y >= 0.0f ? 2 : 3, ma = a.y;
    } else {
        face = d.z >= 0.0f ? 4 : 5, ma = a.z;
    }
    if (!(ma > 0.0f)) return {};  // the zero direction
    const FaceFrame& f = face_frames[face];
    float sc = glm::dot(d, f.s_axis), tc = glm::dot(d, f.t_axis);
    glm::vec2 uv = glm::clamp((glm::vec2(sc, tc) / ma + 1.0f) * 0.5f, 0.0f, 1.0f);
    return {face, uv};
}

glm::vec3 cube_direction(int face, glm::vec2 uv) {
    RT_CHECK(face >= 0 && face < 6);
    return glm::normalize(face_point(face, 2.0f * uv.x - 1.0f, 2.0f * uv.y - 1.0f));
}

glm::vec4 sample_cube(const CubeMap& cube, glm::vec3 direction, Filter filter, float lod) {
    RT_CHECK(cube.size > 0);
    CubeCoord c = cube_coord(direction);
    switch (filter) {
    case Filter::nearest:
        return nearest(cube, c);
    case Filter::bilinear:
        return bilinear(cube, c, 0);
    case Filter::trilinear:
    default: {
        float max_level = float(cube.faces[0].levels.size() - 1);
        float l = std::isfinite(lod) ? std::clamp(lod, 0.0f, max_level) : (lod > 0.0f ? max_level : 0.0f);
        int l0 = int(std::floor(l));
        int l1 = std::min(l0 + 1, int(max_level));
        float f = l - float(l0);
        glm::vec4 a = bilinear(cube, c, l0);
        return f > 0.0f ? glm::mix(a, bilinear(cube, c, l1), f) : a;
    }
    }
}

float cube_lod(const CubeMap& cube, float angle) {
    float footprint = angle * float(cube.size) * 0.5f;  // texels: a texel subtends 2 / size radians
    if (!(footprint > 0.0f)) return 0.0f;
    if (!std::isfinite(footprint)) return std::numeric_limits<float>::max();
    return std::log2(footprint);
}

CubeMap cube_from_faces(const std::string& name, std::array<Image, 6> faces) {
    CubeMap cube;
    cube.name = name;
    cube.size = faces[0].width;
    for (std::size_t f = 0; f < 6; ++f) {
        RT_CHECK(faces[f].width == cube.size && faces[f].height == cube.size && cube.size > 0);
        cube.faces[f] = make_texture(name + ".face" + std::to_string(f), std::move(faces[f]));
    }
    return cube;
}

CubeMap cube_from_strip(const std::string& name, const Image& strip) {
    return cube_from_strip(name, strip, std::min(strip.width, strip.height / 6));
}

CubeMap cube_from_strip(const std::string& name, const Image& strip, int size) {
    int sof = std::min(strip.width, strip.height / 6);
    RT_CHECK(sof > 0 && size > 0);
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[std::size_t(f)] = resample_face(f, size, [&](glm::vec3 d) {
            CubeCoord c = cube_coord(d);  // the same face, by the same ties, as OpenEXR's faceAndPixelPosition
            if (sof == 1) return strip.at(0, c.face);
            return strip_face_bilinear(strip, c.face, sof, exr_strip_position(c.face, d, sof));
        });
    }
    return cube_from_faces(name, std::move(faces));
}

// OpenEXR's latitude-longitude map (ImfEnvmap.h, "ENVMAP_LATLONG"): latitude +pi/2 (+y) at the top row,
// longitude 0 (+z) in the middle column, decreasing to the right: direction
//   (sin(lon) cos(lat), sin(lat), cos(lon) cos(lat)).
// Pixel centres: at the borders (first row at the pole, first and last columns both at lon = +-pi, as OpenEXR
// writes them) when `sample_border`, else at (i + 0.5) / width as most .hdr panoramas store them.
namespace {

// The panorama's bilinear value along a unit direction d (cube_from_latlong's convention).
glm::vec4 latlong_at(const Image& latlong, bool sample_border, glm::vec3 d) {
    constexpr float pi = std::numbers::pi_v<float>;
    float w = float(latlong.width), h = float(latlong.height);
    int period = sample_border ? std::max(1, latlong.width - 1) : latlong.width;
    float lat = std::asin(std::clamp(d.y, -1.0f, 1.0f));
    float lon = (d.x == 0.0f && d.z == 0.0f) ? 0.0f : std::atan2(d.x, d.z);
    float x = lon / (-2.0f * pi) + 0.5f, y = lat / -pi + 0.5f;  // in [0, 1]
    if (sample_border) return image_bilinear(latlong, x * (w - 1.0f), y * (h - 1.0f), period);
    return image_bilinear(latlong, x * w - 0.5f, y * h - 0.5f, period);
}

} // namespace

CubeMap cube_from_latlong(const std::string& name, const Image& latlong, int size, bool sample_border) {
    RT_CHECK(latlong.width > 0 && latlong.height > 0 && size > 0);
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f)
        faces[std::size_t(f)] = resample_face(f, size, [&](glm::vec3 d) { return latlong_at(latlong, sample_border, d); });
    return cube_from_faces(name, std::move(faces));
}

glm::vec4 sample_latlong(const LatLongMap& map, glm::vec3 direction) {
    RT_CHECK(!map.empty());
    float len2 = glm::dot(direction, direction);
    glm::vec3 d = len2 > 0.0f && std::isfinite(len2) ? direction / std::sqrt(len2) : glm::vec3(1.0f, 0.0f, 0.0f);
    return latlong_at(map.image, map.sample_border, d);
}

CubeMap cube_from_latlong(const std::string& name, const Image& latlong, int size) {
    return cube_from_latlong(name, latlong, size, false);
}

} // namespace rt
