// The rasterizer's cost against triangles and pixels (issue 11.1): a table of render_raster times on the
// generated sphere of bench_scenes.h, from 1k to 1M triangles and 256^2 to 1024^2 pixels.
#pragma once

#include <string>
#include <vector>

namespace rt::bench {

// Prints the raster passes of the scene at `scene_path` (size^2, skipped when it does not load), then the
// scaling table: per (triangles, pixels) the median main-pass time in ms over `runs` runs after a warm-up, and
// the time per triangle submitted (ns) and per pixel shaded (ns), so that linear growth shows as flat columns.
// With `table` false, only the scene's passes (a quick figure to compare two builds by). `sets` ("key=value", as
// rastertruth's --set) are applied to the scene.
void bench_raster_scaling(const std::string& scene_path, int size, int runs, bool table = true,
                          const std::vector<std::string>& sets = {});

} // namespace rt::bench
