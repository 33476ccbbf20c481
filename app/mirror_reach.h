// Reflection mapping's error (15.5.1) split by what each mirror pixel shows. The truth records, at each mirror
// pixel, the object its reflected path reaches (raytrace.h side image "mirror_reaches"); the raster's error over
// the mirror mask is split by that object, so a report can say which reflected surface the error comes from
// (Figure 15.9's single-viewpoint error grows with the surface's nearness to the mirror and with its area).
#pragma once

#include "app/comparison.h"

#include <nlohmann/json.hpp>

namespace rt {

// One entry per object reached (and "environment" for paths that escape), largest share first:
// {"object": name, "pixels": mirror pixels showing it, "rmse": over those pixels (linear RGB),
//  "share": their part of the mirror mask's summed squared error, in [0, 1]}.
// Empty when the truth has no "mirror_reaches" side image or no mirror pixel.
nlohmann::json mirror_reach_json(const Scene& scene, const Comparison& c);

} // namespace rt
