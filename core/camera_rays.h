// Pixel footprints shared by both renderers: pixel (x, y), y = 0 the top row, has its centre at
// (x + 0.5, y + 0.5). Its normalised device coordinates (GL, [-1,1]^2, y up) are
//   ndc.x = 2 (x + 0.5) / width - 1,   ndc.y = 1 - 2 (y + 0.5) / height.
// The ray tracer unprojects these through the inverse of the very view-projection matrix the rasterizer
// uses, so both renderers sample the same points of the image plane.
#pragma once

#include "core/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt {

// NDC of a point of the image given in pixel coordinates (px, py), py measured down from the top edge.
inline glm::dvec2 pixel_to_ndc(double px, double py, int width, int height) {
    return {2.0 * px / double(width) - 1.0, 1.0 - 2.0 * py / double(height)};
}

// A primary ray: origin at the eye, unit direction through the image point with NDC `ndc`, and the
// parametric range [t_near, t_far] that keeps hits between the near and far planes (as the rasterizer clips).
struct PrimaryRay {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    double t_near = 0.0;
    double t_far = 0.0;
};

// inverse_view_projection = inverse(view_projection(camera)), computed once per image in double precision.
// Its direction is primary_direction(inverse_view_projection, ndc).
PrimaryRay primary_ray(const Camera& camera, const glm::dmat4& inverse_view_projection, glm::dvec2 ndc);

// The unit direction of the ray through the image point with NDC `ndc` of any view whose view-projection has
// the inverse `inverse_view_projection`: from its point on the near plane to its point on the far plane.
glm::dvec3 primary_direction(const glm::dmat4& inverse_view_projection, glm::dvec2 ndc);

} // namespace rt
