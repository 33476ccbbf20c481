// Projector texture mapping (section 15.4), the part both renderers share: the projector's matrix B P_s M_s
// and the projected texel (see Projector in core/scene.h). The raster side (raster/projector.h) interpolates
// B P_s M_s x per fragment; the truth (raytrace/projector_rays.h) evaluates it at the exact hit point. Both
// look the result up here, so the only difference left is where (x_t, y_t) came from and, in the truth,
// occlusion.
#pragma once

#include "core/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <span>

namespace rt {

// B P_s M_s in double: world space -> (x_t w_t, y_t w_t, z_t w_t, w_t). M_s is the projector's view matrix
// (glm::lookAt), P_s a GL perspective with fov_y_deg and aspect (near 0.05, far 1e4: z_t is not used),
// B = translate(0.5, 0.5, 0.5) scale(0.5, 0.5, 1), the chapter's makeTranslation(Cvec3(0.5,0.5,0.5)) *
// makeScale(Cvec3(0.5,0.5,1)). w_t is the distance in front of the projector along its axis, scene units.
glm::dmat4 projector_matrix(const Projector& p);

// The projector image's linear RGB at image coordinates (x_t, y_t) ([0,1]^2, y_t = 1 the top row): bilinear at
// level 0 with clamp-to-edge inside [0,1]^2, black outside (clamp to a black border) or where not finite.
glm::vec3 projector_texel(const Scene& scene, const Projector& p, glm::dvec2 st);

// texture2DProj with the guard: black where w_t <= 0 (behind the projector, or on its plane), unless
// `back_projection` (the unguarded shader: any w_t != 0 is divided, so points behind get the mirrored image).
glm::vec3 projected_texel(const Scene& scene, const Projector& p, glm::dvec4 q, bool back_projection = false);

// projected_texel(scene, p, q[k]) into out[k] for every k (out.size() == q.size()): the lookups of four points at a
// time in 4-lane vectors (texture_quad.h sample_quad at level 0) where all four fall inside the image, else one by
// one; the same bits either way.
void projected_texels(const Scene& scene, const Projector& p, std::span<const glm::dvec4> q,
                      std::span<glm::vec3> out);

// Whether `position` lies in the projector's frustum: w_t > 0 and (x_t, y_t) in [0,1]^2 (x_t w_t, ... = q).
bool in_projector_frustum(glm::dvec4 q);

} // namespace rt
