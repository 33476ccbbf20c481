// Built-in shapes of the scene format (docs/scene-format.md) and the mesh operations scene loading needs.
//
// Shapes are tessellated in object space, centred on the origin, with unit normals and uvs in the texture
// space of texture.h (v = 0 at the image's top row). Every face's texture appears unmirrored seen from the
// front: u runs to the viewer's right, v downwards.
//   plane:  in the xz plane, normal +y, size.x along x and size.y along z; u = 0 at x = -size.x/2,
//           v = 0 at the far edge z = -size.y/2 (seen from above with -z up, the image is upright).
//   box:    each face carries the whole texture (uv 0..1); side faces upright (v = 0 at +y), the top face
//           has v = 0 at -z, the bottom face v = 0 at +z.
//   sphere: u = longitude, 0 (and 1) at -z, 0.25 at -x, 0.5 at +z, 0.75 at +x; v = latitude, 0 at the
//           north pole (+y), 1 at the south pole.
// uv_scale multiplies the uvs (a texture then repeats uv_scale times with the repeat wrap mode).
#pragma once

#include "core/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt {

// A built-in shape object's keys (docs/scene-format.md, "objects"), with the format's defaults. Object space,
// world units.
enum class ShapeType { plane, box, sphere };
struct ShapeParams {
    ShapeType type = ShapeType::plane;
    glm::vec2 plane_size{10.0f, 10.0f};  // a plane's "size": along x and z
    glm::vec3 box_size{1.0f};            // a box's "size"
    float radius = 1.0f;                 // a sphere's
    int segments = 64;                   // a sphere's slices around y
    int rings = 32;                      // a sphere's stacks from pole to pole
    int subdivisions = 1;                // a plane's or box face's quads per side
    glm::vec2 uv_scale{1.0f};
};

// Where an object sits (every object type's "translate", "rotate_deg", "scale"): see object_matrix.
struct Placement {
    glm::vec3 translate{0.0f};
    glm::vec3 rotate_deg{0.0f};
    glm::vec3 scale{1.0f};
};

// The shape's mesh: make_plane, make_box or make_sphere with its parameters.
Mesh make_shape(const ShapeParams& shape);

// (subdivisions + 1)^2 vertices, 2 * subdivisions^2 triangles.
Mesh make_plane(glm::vec2 size, glm::vec2 uv_scale, int subdivisions);

// 6 faces of (subdivisions + 1)^2 vertices each, 12 * subdivisions^2 triangles.
Mesh make_box(glm::vec3 size, glm::vec2 uv_scale, int subdivisions);

// (segments + 1) * (rings + 1) vertices (the seam and the poles repeated), 2 * segments * (rings - 1)
// triangles (one per segment in each polar cap). segments >= 3, rings >= 2.
Mesh make_sphere(float radius, int segments, int rings, glm::vec2 uv_scale);

// Object to world: scale, then rotate about x, then y, then z (degrees, right-handed), then translate.
glm::mat4 object_matrix(glm::vec3 translate, glm::vec3 rotate_deg, glm::vec3 scale);
glm::mat4 object_matrix(const Placement& placement);

// Transforms positions by m, normals by the inverse transpose of its upper 3x3 (renormalised), tangents by
// the upper 3x3 (renormalised; w flipped when m mirrors, keeping the bitangent's meaning) and accumulates the
// normal matrix into object_normal_matrix; when m mirrors (negative determinant) the triangles' winding is
// reversed so that they stay counter-clockwise seen from the front.
void transform_mesh(Mesh& mesh, const glm::mat4& m);

// Gives a mesh without normals flat ones: each triangle gets its own three vertices with its face normal
// (what glTF 2.0 asks for when NORMAL is absent). Degenerate triangles get +z.
void make_flat_normals(Mesh& mesh);

// Axis-aligned bounds of positions in world space; empty when lo > hi.
struct Bounds {
    glm::vec3 lo{1e30f};
    glm::vec3 hi{-1e30f};
    bool empty() const { return lo.x > hi.x; }
    glm::vec3 centre() const { return 0.5f * (lo + hi); }
};
void extend(Bounds& b, const Mesh& mesh);

// Bounds of every position of the scene's meshes (with triangles or not); empty for a scene without meshes.
Bounds scene_bounds(const Scene& scene);

// Bounds of the positions of object `object`'s meshes (Mesh::object_id); empty when it has none.
Bounds object_bounds(const Scene& scene, int object);

} // namespace rt
