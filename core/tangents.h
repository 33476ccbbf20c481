// Tangent generation for tangent-space normal maps (15.2), the way MikkTSpace does it, for meshes whose glTF
// file (or built-in shape) has no TANGENT attribute. glTF 2.0 asks for MikkTSpace tangents then.
//
// Why hand-written: MikkTSpace has no Debian package (the project takes every dependency from Debian 12) and
// vendoring its C file is ruled out. This is a compact version of its essential steps:
//   1. per triangle, T = dP/du and B = -dP/dv from the edges and their uv differences (glTF's v runs down the
//      image; MikkTSpace's runs up, hence the sign: B points to the image's "up", the green channel);
//   2. per corner, T and B made orthogonal to the vertex normal (Gram-Schmidt), normalised, weighted by the
//      triangle's angle at that corner, and summed over the triangles sharing the vertex;
//   3. per vertex, the sum made orthogonal to the normal again and normalised; w = sign(dot(cross(n, T), B)).
// Triangles with degenerate uvs (zero uv area) or zero area contribute nothing; a vertex left with no usable
// tangent gets an arbitrary unit tangent perpendicular to its normal (w = +1).
// Differences from the reference: vertices are the mesh's own (indexed) vertices; MikkTSpace welds by position,
// normal and uv and splits a vertex whose triangles disagree in handedness (a mirrored-uv seam). Here such a
// vertex keeps one tangent and the handedness of the summed bitangent. Its magnitudes (fMagS/fMagT) are not
// produced. On meshes whose uv seams are split (every glTF sample here) the directions agree with it.
#pragma once

#include "core/scene.h"

namespace rt {

// Fills mesh.tangents (one per vertex) from positions, normals and uvs, in the space the positions are in.
// Needs uvs; without normals it uses face normals. Every tangent is finite, unit length and perpendicular to
// the vertex normal, w = +1 or -1.
void generate_tangents(Mesh& mesh);

// A unit vector perpendicular to the unit vector n (deterministic, continuous away from n = -z).
glm::vec3 any_perpendicular(glm::vec3 n);

// Generates tangents for every mesh of the scene that needs them: a tangent-space normal-mapped material,
// uvs, and no tangents. Called once after loading (in world space).
void generate_missing_tangents(Scene& scene);

} // namespace rt
