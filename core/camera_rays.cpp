#include "core/camera_rays.h"

#include <glm/geometric.hpp>

namespace rt {

namespace {

glm::dvec3 unproject(const glm::dmat4& inverse_vp, glm::dvec2 ndc, double ndc_z) {
    glm::dvec4 p = inverse_vp * glm::dvec4(ndc, ndc_z, 1.0);
    return glm::dvec3(p) / p.w;
}

} // namespace

glm::dvec3 primary_direction(const glm::dmat4& inverse_vp, glm::dvec2 ndc) {
    glm::dvec3 on_near = unproject(inverse_vp, ndc, -1.0);
    glm::dvec3 on_far = unproject(inverse_vp, ndc, 1.0);
    return glm::normalize(on_far - on_near);
}

PrimaryRay primary_ray(const Camera& camera, const glm::dmat4& inverse_vp, glm::dvec2 ndc) {
    PrimaryRay ray;
    ray.origin = glm::dvec3(camera.eye);
    ray.direction = primary_direction(inverse_vp, ndc);
    // Distance along the ray to each plane: the planes are perpendicular to the view direction.
    glm::dvec3 forward = glm::normalize(glm::dvec3(camera.target) - glm::dvec3(camera.eye));
    double cos_angle = glm::dot(ray.direction, forward);
    ray.t_near = double(camera.near) / cos_angle;
    ray.t_far = double(camera.far) / cos_angle;
    return ray;
}

} // namespace rt
