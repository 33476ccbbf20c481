// What each technique computed, as images a reader of report.html can look at: the shadow maps as the light
// saw them (15.5.2, Figure 15.11's left half), the mirrors' cube maps (15.5.1, Figure 15.7), the truth's masks
// as overlays, and the error's histogram per mask. Plain functions of the run's images.
#pragma once

#include "app/comparison.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// A strip of `faces` square faces side by side (raster/reflection_map.h, raster/shadow_map.h: +x, -x, +y, -y,
// +z, -z) laid out as a cross on a 4 x 3 grid of faces: +y above, then -x, +z, +x, -z, then -y; white
// elsewhere. A strip of one face (a spot or directional light's map) is returned as it is.
Image cube_cross(const Image& strip);

// Linear depth (R, alpha 1 where the light saw a surface; raster/shadow_map.h) as grey: the nearest depth
// `near` light grey (0.85), the farthest `far` black; where the light saw nothing, dark blue. Apply before
// cube_cross, whose empty cells are white. `near` and `far` are the
// map's smallest and largest seen depths (scene units), returned for the legend.
Image depth_grey(const Image& depth, float& near, float& far);

// The grey ramp of depth_grey(), near (light grey) on the left, `width` x `height`.
Image depth_legend(int width, int height);

// A mask AOV of `truth` as a colour on black (meant to be shown with CSS mix-blend-mode: screen over an image).
Image mask_overlay(const Image& truth, const std::string& mask);

// The viewpoint of mirror object `object`'s cube map (15.5.1), as raster/reflection_map.h chooses it:
// reflection.probe when set, else the centre of the object's world bounds in the raster's geometry (a height
// field's coarse rectangle; world space).
glm::vec3 reflection_probe(const Scene& scene, int object);

// Projector `p`'s slide (its texture's level 0, linear RGB, top row first) as an image.
Image projector_slide(const Scene& scene, const Projector& p);

// The projectors' frusta (15.4) as an SVG drawn in the camera's pixel coordinates (viewBox 0 0 width height):
// lines from each projector's position through its image's four corners, out to 1.5 times its distance to its
// target, and the rectangle joining their ends; segments with an end behind the camera are left out. "" when
// the scene has no projector. `style` is the svg element's style attribute.
std::string projector_frusta_svg(const Scene& scene, const std::string& style);

// Bin edges of the error histogram: 0, 1e-4, 1e-3, 1e-2, 1e-1, 1, infinity (max over R, G, B of |error|).
// {"edges": [...], "all": counts, "masks": {name: counts}}: pixel counts per bin, all pixels and each mask.
nlohmann::json error_histogram_json(const Comparison& c);

} // namespace rt
