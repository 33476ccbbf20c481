// The truth's "silhouette" mask AOV: pixels where the visible object changes, i.e. where a rasterizer's and a
// ray tracer's coverage of an edge may disagree by a pixel. Computed once from the object_id AOV after the render.
#pragma once

#include "core/image.h"

namespace rt {

// Adds (or replaces) the 1-channel AOV "silhouette" ("mask": 1 inside, 0 outside): a pixel is inside when any
// pixel of its 3 x 3 neighbourhood (clipped to the image) has a different object_id (background is -1, so
// outlines against the background count). Requires the "object_id" AOV (raytrace.h).
void add_silhouette_mask(Image& image);

} // namespace rt
