// The view a pass renders from: the main camera, and later a light (15.5.2) or a cube-map face (15.5.1).
#pragma once

#include "core/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace rt::raster {

struct View {
    glm::mat4 view_projection{1.0f};  // world -> clip space, GL conventions (clip z in [-w, w])
    int width = 0;                    // image size in pixels
    int height = 0;
    glm::vec3 eye{0.0f};              // world-space viewpoint, for shading and facing normals to the viewer
    int hidden_object = -1;           // meshes of this object_id are not drawn (a mirror's own cube map, 15.5.1)
};

inline View camera_view(const Camera& c) {
    return {view_projection(c), c.width, c.height, c.eye, -1};
}

} // namespace rt::raster
