// The supersampled truth's pixel filter and sample pattern (scene keys truth.samples_per_pixel,
// truth.pixel_filter, truth.pixel_filter_radius, truth.seed), after pbrt-v4's film and filters (Pharr, Jakob and
// Humphreys, "Physically Based Rendering", 4th ed., 5.4 "Film and Imaging" and 8.8 "Image Reconstruction").
//
// A pixel's value is the filter-weighted mean of radiance samples taken around its centre:
//     L(pixel) = sum_i f(o_i) L(centre + o_i) / sum_i f(o_i),
// o_i the sample offsets, spread evenly over the filter's support [-r, r]^2 (pixels; x to the right, y down the
// image). f is separable, f(o) = f1(o.x) f1(o.y), and non-negative. With the box filter of radius 1/2 this is the
// mean over the pixel's square: the area-weighted coverage of an edge, exact in the limit.
//
// Samples: the R2 sequence (Roberts 2018, the 2-D Kronecker sequence of the plastic number), low-discrepancy for
// every sample count, shifted per pixel by a hash of (seed, x, y) (a Cranley-Patterson rotation), so that
// neighbouring pixels do not alias alike. Everything is a pure function of its arguments: the same seed gives the
// same samples on every machine and thread count.
#pragma once

#include "core/scene.h"

#include <glm/vec2.hpp>

#include <cstdint>

namespace rt {

// The filter's radius when truth.pixel_filter_radius is not given, in pixels: box 1/2 (the pixel's square),
// gaussian 3/2 and blackman_harris 2 (pbrt-v4's Gaussian default; the Blackman-Harris window's usual width of
// four pixels).
double default_filter_radius(PixelFilter filter);

// The radius a scene asks for: truth.pixel_filter_radius, or the filter's default when that is 0.
double filter_radius(const TruthParams& truth);

// The 1-D filter f1 at x pixels from the pixel centre, for a support of radius r > 0; 0 outside (-r, r).
//   box:             1.
//   gaussian:        exp(-x^2 / (2 s^2)) - exp(-r^2 / (2 s^2)), s = r / 3 (pbrt-v4's Gaussian, its default
//                    sigma 1/2 at radius 3/2), so that f1 falls to 0 at the support's edge.
//   blackman_harris: the 4-term Blackman-Harris window 0.35875 - 0.48829 cos(2 pi t) + 0.14128 cos(4 pi t)
//                    - 0.01168 cos(6 pi t), t = (x + r) / (2 r) in [0, 1] (Harris 1978, table 1).
double filter_weight_1d(PixelFilter filter, double radius, double x);

// f(offset) = f1(offset.x) f1(offset.y).
double filter_weight(PixelFilter filter, double radius, glm::dvec2 offset);

// The offset from pixel (x, y)'s centre of its sample `index` (0 <= index), in pixels, in [-r, r)^2:
// (2 frac(c + index a + h(seed, x, y)) - 1) r per axis, a = (1/g, 1/g^2), g the plastic number, c = 1/2.
glm::dvec2 sample_offset(std::uint32_t seed, int x, int y, int index, double radius);

// How far the texture footprint of one sample shrinks against a pixel's (pbrt-v4's camera: ray differentials
// scaled by max(1/8, 1/sqrt(spp))), so that supersampling does not blur textures twice.
double sample_footprint_scale(int samples_per_pixel);

} // namespace rt
