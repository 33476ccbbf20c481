#include "raytrace/ray_differentials.h"

#include "raytrace/double_lanes.h"
#include "raytrace/double_pair.h"

#include <glm/geometric.hpp>

namespace rt {

namespace {

// Direction scaled to unit length along the view axis: an affine function of the image point. (x, y) as one pair.
glm::dvec3 unit_depth_direction(glm::dvec3 direction, glm::dvec3 axis) {
    double depth = glm::dot(direction, axis);
    DoublePair xy = DoublePair{direction.x, direction.y} / splat(depth);
    return {xy[0], xy[1], direction.z / depth};
}

// A vector of the x step and one of the y step as three pairs (x, y) of their components.
struct PairVector {
    DoublePair c[3];
};

PairVector pair(glm::dvec3 x_step, glm::dvec3 y_step) {
    return {{DoublePair{x_step.x, y_step.x}, DoublePair{x_step.y, y_step.y}, DoublePair{x_step.z, y_step.z}}};
}

// glm::dot(a, b) of each lane's vector with b: (a.x b.x + a.y b.y) + a.z b.z.
DoublePair dot(const PairVector& a, glm::dvec3 b) {
    return a.c[0] * splat(b.x) + a.c[1] * splat(b.y) + a.c[2] * splat(b.z);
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

namespace {

// The (du, dv) of both pixel steps as the pairs (du_x, du_y) and (dv_x, dv_y), for a ray with direction D and
// differential (dO, dD) on the plane (plane_offset, n) of a triangle with Gram matrix g.
struct StepPairs {
    DoublePair du{0.0, 0.0}, dv{0.0, 0.0};
};

inline StepPairs step_pairs(glm::dvec3 D, const PairVector& dO, const PairVector& dD, double plane_offset,
                            glm::dvec3 n, const EdgeGram& g) {
    double d_dot_n = glm::dot(D, n);
    double t = plane_offset / d_dot_n;
    PairVector q, dP;  // transfer(): q = dO + t dD, dP = q - ((q . n) / (D . n)) D
    for (int i = 0; i < 3; ++i) q.c[i] = dO.c[i] + splat(t) * dD.c[i];
    DoublePair s = dot(q, n) / splat(d_dot_n);
    for (int i = 0; i < 3; ++i) dP.c[i] = q.c[i] - s * splat(D[i]);
    if (!(g.det > 0.0)) return {};  // as barycentric_derivative()
    DoublePair b1 = dot(dP, g.e1), b2 = dot(dP, g.e2);
    return {(splat(g.a22) * b1 - splat(g.a12) * b2) / splat(g.det), (splat(g.a11) * b2 - splat(g.a12) * b1) / splat(g.det)};
}

} // namespace

BarycentricSteps barycentric_steps(const RayDifferential& ray, double plane_offset, glm::dvec3 n, const EdgeGram& g) {
    StepPairs s = step_pairs(ray.direction, pair(ray.dO_dx, ray.dO_dy), pair(ray.dD_dx, ray.dD_dy), plane_offset, n, g);
    return {{s.du[0], s.dv[0]}, {s.du[1], s.dv[1]}};
}

void primary_uv_footprint(const PrimaryDifferentials& d, glm::vec3 direction, double plane_offset, glm::dvec3 n,
                          const EdgeGram& g, glm::dvec2 duv1, glm::dvec2 duv2, glm::vec2& duv_dx, glm::vec2& duv_dy) {
    glm::dvec3 D = unit_depth_direction(glm::dvec3(direction), d.view_axis);  // primary_ray_differential(): dO = 0
    StepPairs s = step_pairs(D, pair(glm::dvec3(0.0), glm::dvec3(0.0)), pair(d.dD_dx, d.dD_dy), plane_offset, n, g);
    // du duv1 + dv duv2 per step (hit.cpp's uv_delta), the steps as lanes: component u, then v.
    DoublePair u = s.du * splat(duv1.x) + s.dv * splat(duv2.x), v = s.du * splat(duv1.y) + s.dv * splat(duv2.y);
    duv_dx = glm::vec2(float(u[0]), float(v[0]));
    duv_dy = glm::vec2(float(u[1]), float(v[1]));
}

namespace {

RT_WIDE_LANES Double8 lanes(const double (&a)[8]) {
    Double8 v;
    __builtin_memcpy(&v, a, sizeof(v));
    return v;
}

// glm::dot(a, b) lane by lane: (a.x b.x + a.y b.y) + a.z b.z.
RT_WIDE_LANES Double8 dot8(const Double8 (&a)[3], const Double8 (&b)[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// step_pairs()'s (du, dv) of one pixel step, its dD = dD_step, for eight hits; D their unit-depth directions.
RT_WIDE_LANES void step_lanes(const FootprintLanes& in, const Double8 (&D)[3], Double8 d_dot_n, Double8 t,
                              glm::dvec3 dD_step, Double8& du, Double8& dv) {
    Double8 n[3] = {lanes(in.normal[0]), lanes(in.normal[1]), lanes(in.normal[2])};
    Double8 q[3], dP[3];
    for (int i = 0; i < 3; ++i) q[i] = splat8(0.0) + t * splat8(dD_step[i]);  // dO = 0, as primary_uv_footprint()
    Double8 s = dot8(q, n) / d_dot_n;
    for (int i = 0; i < 3; ++i) dP[i] = q[i] - s * D[i];
    Double8 e1[3] = {lanes(in.e1[0]), lanes(in.e1[1]), lanes(in.e1[2])};
    Double8 e2[3] = {lanes(in.e2[0]), lanes(in.e2[1]), lanes(in.e2[2])};
    Double8 b1 = dot8(dP, e1), b2 = dot8(dP, e2);
    Double8 a11 = lanes(in.a11), a12 = lanes(in.a12), a22 = lanes(in.a22), det = lanes(in.det);
    auto solvable = det > splat8(0.0);  // else (0, 0), as barycentric_derivative()
    du = solvable ? (a22 * b1 - a12 * b2) / det : splat8(0.0);
    dv = solvable ? (a11 * b2 - a12 * b1) / det : splat8(0.0);
}

} // namespace

RT_WIDE_LANES void primary_uv_footprints(const PrimaryDifferentials& d, const FootprintLanes& in,
                                         glm::vec2 duv_dx[8], glm::vec2 duv_dy[8]) {
    Double8 dir[3] = {lanes(in.direction[0]), lanes(in.direction[1]), lanes(in.direction[2])};
    Double8 depth = dir[0] * splat8(d.view_axis.x) + dir[1] * splat8(d.view_axis.y) + dir[2] * splat8(d.view_axis.z);
    Double8 D[3] = {dir[0] / depth, dir[1] / depth, dir[2] / depth};  // unit_depth_direction()
    Double8 n[3] = {lanes(in.normal[0]), lanes(in.normal[1]), lanes(in.normal[2])};
    Double8 d_dot_n = dot8(D, n);
    Double8 t = lanes(in.plane_offset) / d_dot_n;
    Double8 du_x, dv_x, du_y, dv_y;
    step_lanes(in, D, d_dot_n, t, d.dD_dx, du_x, dv_x);
    step_lanes(in, D, d_dot_n, t, d.dD_dy, du_y, dv_y);
    Double8 duv1[2] = {lanes(in.duv1[0]), lanes(in.duv1[1])}, duv2[2] = {lanes(in.duv2[0]), lanes(in.duv2[1])};
    Float8 ux = __builtin_convertvector(du_x * duv1[0] + dv_x * duv2[0], Float8);
    Float8 vx = __builtin_convertvector(du_x * duv1[1] + dv_x * duv2[1], Float8);
    Float8 uy = __builtin_convertvector(du_y * duv1[0] + dv_y * duv2[0], Float8);
    Float8 vy = __builtin_convertvector(du_y * duv1[1] + dv_y * duv2[1], Float8);
    for (int j = 0; j < 8; ++j) duv_dx[j] = glm::vec2(ux[j], vx[j]), duv_dy[j] = glm::vec2(uy[j], vy[j]);
}

glm::dvec2 barycentric_derivative(glm::dvec3 e1, glm::dvec3 e2, glm::dvec3 dP) {
    return barycentric_derivative(edge_gram(e1, e2), dP);
}

} // namespace rt
