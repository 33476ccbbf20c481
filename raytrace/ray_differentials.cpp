#include "raytrace/ray_differentials.h"

#include <glm/geometric.hpp>

namespace rt {

namespace {

// Direction scaled to unit length along the view axis: an affine function of the image point.
glm::dvec3 unit_depth_direction(glm::dvec3 direction, glm::dvec3 axis) {
    return direction / glm::dot(direction, axis);
}

// Igehy eq. 10: dP = (dO + t dD) + dt D with dt = -((dO + t dD) . n) / (D . n).
glm::dvec3 transfer(glm::dvec3 dO, glm::dvec3 dD, double t, glm::dvec3 D, glm::dvec3 n) {
    glm::dvec3 q = dO + t * dD;
    return q - (glm::dot(q, n) / glm::dot(D, n)) * D;
}

} // namespace

PrimaryDifferentials primary_differentials(const RayCamera& camera) {
    const Camera& c = camera.camera;
    PrimaryDifferentials d;
    d.view_axis = camera.view_axis;
    int x = c.width / 2, y = c.height / 2;
    glm::dvec3 centre = unit_depth_direction(pixel_center_ray(camera, x, y).direction, d.view_axis);
    d.dD_dx = unit_depth_direction(pixel_center_ray(camera, x + 1, y).direction, d.view_axis) - centre;
    d.dD_dy = unit_depth_direction(pixel_center_ray(camera, x, y + 1).direction, d.view_axis) - centre;
    return d;
}

RayDifferential primary_ray_differential(const PrimaryDifferentials& d, const TracedRay& ray) {
    RayDifferential r;
    r.origin = glm::dvec3(ray.origin);
    r.direction = unit_depth_direction(glm::dvec3(ray.direction), d.view_axis);
    r.dD_dx = d.dD_dx;
    r.dD_dy = d.dD_dy;
    return r;
}

SurfaceDifferential transfer_to_plane(const RayDifferential& ray, glm::dvec3 plane_point, glm::dvec3 plane_normal) {
    return transfer_to_plane(ray, glm::dot(plane_normal, plane_point - ray.origin), plane_normal);
}

SurfaceDifferential transfer_to_plane(const RayDifferential& ray, double plane_offset, glm::dvec3 plane_normal) {
    double t = plane_offset / glm::dot(plane_normal, ray.direction);
    return {transfer(ray.dO_dx, ray.dD_dx, t, ray.direction, plane_normal),
            transfer(ray.dO_dy, ray.dD_dy, t, ray.direction, plane_normal)};
}

EdgeGram edge_gram(glm::dvec3 e1, glm::dvec3 e2) {
    EdgeGram g{e1, e2, glm::dot(e1, e1), glm::dot(e1, e2), glm::dot(e2, e2), 0.0};
    g.det = g.a11 * g.a22 - g.a12 * g.a12;
    return g;
}

glm::dvec2 barycentric_derivative(const EdgeGram& g, glm::dvec3 dP) {
    // Solve dP = du e1 + dv e2 in the least-squares sense (exact for in-plane dP): the 2x2 Gram system.
    double b1 = glm::dot(dP, g.e1), b2 = glm::dot(dP, g.e2);
    if (!(g.det > 0.0)) return glm::dvec2(0.0);  // degenerate triangle: Embree never reports a hit on one
    return {(g.a22 * b1 - g.a12 * b2) / g.det, (g.a11 * b2 - g.a12 * b1) / g.det};
}

glm::dvec2 barycentric_derivative(glm::dvec3 e1, glm::dvec3 e2, glm::dvec3 dP) {
    return barycentric_derivative(edge_gram(e1, e2), dP);
}

} // namespace rt
