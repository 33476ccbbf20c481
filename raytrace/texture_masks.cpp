#include "raytrace/texture_masks.h"

#include "core/error.h"
#include "core/texture.h"

#include <cmath>

namespace rt {

float texel_footprint(const Scene& scene, const SurfacePoint& p) {
    const Material& m = scene.materials[std::size_t(p.material)];
    if (m.diffuse_texture < 0) return 0.0f;
    if (p.duv_dx == glm::vec2(0.0f) && p.duv_dy == glm::vec2(0.0f)) return 0.0f;  // no footprint computed
    return std::exp2(diffuse_lod(scene.textures[std::size_t(m.diffuse_texture)], p));
}

void add_texture_masks(Image& image) {
    RT_CHECK(image.aovs.count("texel_footprint") == 1);
    // Written in place into the new AOVs (a std::map: adding one moves no other), without an image-sized copy.
    float* minified = image.add_aov("texture_minified", {"mask"}, 0.0f).data.data();
    float* magnified = image.add_aov("texture_magnified", {"mask"}, 0.0f).data.data();
    const std::vector<float>& rho = image.aovs.at("texel_footprint").data;
    for (std::size_t i = 0; i < rho.size(); ++i) {
        minified[i] = rho[i] > 1.0f ? 1.0f : 0.0f;
        magnified[i] = rho[i] > 0.0f && rho[i] <= 1.0f ? 1.0f : 0.0f;
    }
}

} // namespace rt
