// Ray differentials (Igehy, "Tracing Ray Differentials", SIGGRAPH 1999): how a ray and the point it hits move
// when the image point moves by one pixel, which gives the texture footprint of the truth.
//
// A ray is P(t) = O + t D with any parametrisation of D; its differential is (dO, dD) per pixel step in x and y.
// For primary rays D is the direction scaled to unit length along the view axis; then D is an affine function of
// the image point (the unprojection of a fixed-depth plane), so the difference of the rays through the pixel
// centres one pixel right and one pixel down *is* its exact derivative dD/dx, dD/dy, the same at every pixel.
// Transfer to the hit surface (Igehy eq. 10, with the surface's tangent plane) then gives the exact derivative
// dP/dx of the hit point, not a one-pixel finite difference: the rasterizer's 2x2-quad forward differences differ
// from it under perspective, and that difference is part of the approximation error the product measures.
// Units: per pixel step; x to the right, y DOWN the image (image rows), as the rasterizer's quads count them.
#pragma once

#include "raytrace/primary_rays.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt {

struct RayDifferential {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};  // not normalised; see dD_dx
    glm::dvec3 dO_dx{0.0}, dO_dy{0.0};     // world units per pixel step
    glm::dvec3 dD_dx{0.0}, dD_dy{0.0};     // derivative of `direction` per pixel step
};

// Per image: the view axis and the derivatives of the unit-depth primary direction per pixel step. They are the
// same for every pixel (the direction is affine in the image point), and are taken from the rays through the
// centre pixel and through the pixel centres one to its right and one below it.
struct PrimaryDifferentials {
    glm::dvec3 view_axis{0.0, 0.0, -1.0};  // unit
    glm::dvec3 dD_dx{0.0}, dD_dy{0.0};
};

PrimaryDifferentials primary_differentials(const RayCamera& camera);

// The differential of a traced primary ray (all primary rays start at the eye: dO = 0).
RayDifferential primary_ray_differential(const PrimaryDifferentials& d, const TracedRay& ray);

// dP/dx and dP/dy of the point where the ray meets the plane through `plane_point` with normal `plane_normal`
// (world units per pixel step). It grows without bound as the ray grazes the plane (large footprint, coarse mip
// level); a ray exactly parallel to the plane gives non-finite values, but such a ray never hits the plane.
struct SurfaceDifferential {
    glm::dvec3 dP_dx{0.0};
    glm::dvec3 dP_dy{0.0};
};

SurfaceDifferential transfer_to_plane(const RayDifferential& ray, glm::dvec3 plane_point, glm::dvec3 plane_normal);

// The same given plane_offset = dot(plane_normal, plane_point - ray.origin), shared by the rays from one origin.
SurfaceDifferential transfer_to_plane(const RayDifferential& ray, double plane_offset, glm::dvec3 plane_normal);

// Derivatives (du, dv) of the barycentrics of a triangle with edges e1 = p1 - p0, e2 = p2 - p0 for an in-plane
// displacement dP (the weights of vertex 1 and vertex 2; vertex 0's changes by -du - dv).
glm::dvec2 barycentric_derivative(glm::dvec3 e1, glm::dvec3 e2, glm::dvec3 dP);

// The same for several dP on one triangle: its edges' Gram matrix [e1.e1 e1.e2; e1.e2 e2.e2] and determinant,
// computed once.
struct EdgeGram {
    glm::dvec3 e1{0.0}, e2{0.0};
    double a11 = 0.0, a12 = 0.0, a22 = 0.0, det = 0.0;
};

EdgeGram edge_gram(glm::dvec3 e1, glm::dvec3 e2);
glm::dvec2 barycentric_derivative(const EdgeGram& gram, glm::dvec3 dP);

// transfer_to_plane() and then barycentric_derivative() for both pixel steps, x and y computed as the two
// lanes of each operation (raytrace/double_pair.h): the same (du, dv) per step as the scalar calls, bit for bit,
// at half their divisions. plane_offset as in transfer_to_plane(); `gram` is the triangle's in that plane.
struct BarycentricSteps {
    glm::dvec2 dx{0.0};  // (du, dv) per pixel step in x
    glm::dvec2 dy{0.0};  // ... in y
};

BarycentricSteps barycentric_steps(const RayDifferential& ray, double plane_offset, glm::dvec3 plane_normal,
                                   const EdgeGram& gram);

// The texture footprint of a primary hit with traced direction `direction` on a triangle in the plane
// (plane_offset, plane_normal) with edges' Gram matrix `gram` and uv edges duv1 = uv1 - uv0, duv2 = uv2 - uv0:
// duv_dx = du_x duv1 + dv_x duv2 and likewise duv_dy, with (du, dv) = barycentric_steps(primary_ray_differential(
// d, ray), ...), bit for bit, in one function whose values stay in registers (no small struct handed through
// memory between steps, whose loads the stores before them could not forward).
void primary_uv_footprint(const PrimaryDifferentials& d, glm::vec3 direction, double plane_offset,
                          glm::dvec3 plane_normal, const EdgeGram& gram, glm::dvec2 duv1, glm::dvec2 duv2,
                          glm::vec2& duv_dx, glm::vec2& duv_dy);

// primary_uv_footprint()'s inputs for eight hits, one lane each (lane j of every array is hit j's).
struct FootprintLanes {
    double direction[3][8];  // the traced direction, float widened to double
    double plane_offset[8];
    double normal[3][8];     // plane_normal
    double e1[3][8], e2[3][8];
    double a11[8], a12[8], a22[8], det[8];  // the EdgeGram's
    double duv1[2][8], duv2[2][8];
};

// primary_uv_footprint() of the eight hits of `in` at once, bit for bit, in AVX-512 lanes: only where
// wide_lanes() (raytrace/double_lanes.h). duv_dx[j], duv_dy[j] receive hit j's.
void primary_uv_footprints(const PrimaryDifferentials& d, const FootprintLanes& in, glm::vec2 duv_dx[8],
                           glm::vec2 duv_dy[8]);

} // namespace rt
