// EffectPlan: which of chapter 15's effects a scene calls for, derived once from the scene.
// Nothing outside the plan is simulated; counters (below) prove it in tests.
// Effect names: texture (15.1), normal_map (15.2), environment (15.3), projector (15.4),
// reflection (15.5.1), shadow (15.5.2); each is added as its technique lands.
#pragma once

#include "core/scene.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rt {

struct EffectPlan {
    bool texture = false;  // some visible material samples a texture (15.1)
    bool shadow = false;   // some light casts shadows and there is geometry (15.5.2)
    // Set as their techniques land (issues 5 and 6):
    bool normal_map = false;   // some surface has a normal map or is a height field (15.2)
    bool environment = false;  // the scene has an environment map (15.3)
    bool projector = false;    // some projector lights the scene (15.4)
    bool reflection = false;   // some visible surface is a mirror (15.3 lookup / 15.5.1 reflection map)

    std::vector<std::string> names() const;  // e.g. {"texture", "shadow"}; empty when nothing is called for
};

EffectPlan plan_effects(const Scene& scene);

// What a renderer did, by name: "passes.main", "rays.primary", "triangles.rasterized", ...
using Counters = std::map<std::string, std::uint64_t>;

// Wall-clock time of one pass, milliseconds.
struct PassTime {
    std::string name;  // "main", "primary_rays", "bvh_build", ...
    double ms = 0.0;
};

// What a renderer returns: the image with its AOVs, how long each pass took, and what it did.
struct RenderResult {
    Image image;
    std::vector<PassTime> passes;
    double total_ms = 0.0;
    Counters counters;
    // Intermediate images a reader may want to see, by name (e.g. "shadow_map_key": what light "key" saw);
    // `rastertruth run` writes each as DIR/<name>.exr.
    std::map<std::string, Image> side_images;
    // Memory of render targets that are no part of the result (the rasterizer's cube-map faces of 15.5.1, in
    // the order it rendered them), kept so that a repeated render given this result as its `previous` writes
    // into pages already mapped instead of allocating and clearing its own, as a GPU keeps its render targets
    // between frames. Their contents are unspecified; empty when the renderer keeps none.
    std::vector<std::vector<glm::vec4>> spare_targets;
};

} // namespace rt
