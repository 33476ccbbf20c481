// The benchmark's scenes: the default scene file at a given resolution, and a generated sphere of about
// `triangles` triangles filling most of the view.
#pragma once

#include "core/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace rt::bench {

// The scene at `path` with camera.width = camera.height = size and then `sets` ("key=value", as --set); nullopt
// (and a reason) when it is absent or does not load.
std::optional<Scene> load_bench_scene(const std::string& path, int size, std::string& reason,
                                      const std::vector<std::string>& sets = {});

// A textured UV sphere of radius 1 (core/shapes.h, 2 * segments * (rings - 1) triangles with segments =
// 2 (rings - 1)) seen from distance 2.7 with a 45 degree field of view, lit by one point light.
Scene sphere_scene(std::size_t triangles, int size);

} // namespace rt::bench
