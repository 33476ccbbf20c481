// Shared helpers of the gl tests: whether a GL context can be made (else a visible skip), and shipped scenes
// loaded at a small size with overrides.
#pragma once

#include "gl/gl.h"
#include "shared_data.h"

#include "core/error.h"
#include "core/scene_load.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace rt::test {

// True when the gl renderer has a context; otherwise WARNs why, so the skip shows in the log.
inline bool have_gl() {
    try {
        gl_info();
        return true;
    } catch (const InputError& e) {
        WARN("skipped: no EGL display for the gl renderer: " << e.what());
        return false;
    }
}

// scenes/<name>.json at 100 x 75 pixels (at 96 x 72 the ground's far edge of fig15_1 runs through a row of pixel
// centres, where llvmpipe's fill rule and ours break the tie differently: a whole row differs) with `sets` ("key=value") applied.
inline Scene small_scene(const std::string& name, std::vector<std::string> sets = {}) {
    sets.insert(sets.begin(), {"camera.width=100", "camera.height=75"});
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(parse_override(s));
    return load_scene(source_dir("scenes/" + name + ".json"), overrides);
}

} // namespace rt::test
