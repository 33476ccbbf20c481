// Wavefront OBJ files (with their MTL material libraries) through tinyobjloader, turned into a ModelAsset.
//
// What is read: v (positions), vn (normals; flat normals when a face lacks them), vt (texture coordinates: OBJ's
// v runs up from the image's bottom row, ours down from the top, so v becomes 1 - v), f (polygons, fan-
// triangulated by tinyobjloader), usemtl; from the MTL files named by mtllib: Kd -> diffuse, map_Kd ->
// diffuse_texture (decoded from sRGB, trilinear, repeating), Ks -> specular, Ns -> shininess, norm -> a
// tangent-space normal_texture (read as stored; tangents generated). One mesh per OBJ object/group and material.
// Ignored: map_Bump / bump (a height map, not a normal map, in most files), map_Ks, d / Tr, illum, lines and
// points, vertex colours, smoothing groups (the file's vn are used as they are).
// Every file (the OBJ, each MTL, each texture) must be a regular file; an index outside its list, a
// non-finite number, or a face with no triangle throws InputError naming the OBJ file and the line's key
// ("shapes.0.faces.12" for the 13th face of the first object).
#pragma once

#include "core/model_asset.h"

#include <string>

namespace rt {

ModelAsset load_obj(const std::string& path);

} // namespace rt
