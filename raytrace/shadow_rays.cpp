#include "raytrace/shadow_rays.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rt {

namespace {

// Unit direction from the point to the light and the distance to it (infinity for a directional light).
struct ToLight {
    glm::vec3 l{0.0f};
    float distance = std::numeric_limits<float>::infinity();
};

ToLight to_light(const Light& light, glm::vec3 p) {
    if (light.type == LightType::directional) return {-light.direction};
    glm::vec3 d = light.position - p;
    float len = glm::length(d);
    return {len > 0.0f ? d / len : glm::vec3(0.0f, 1.0f, 0.0f), len};
}

float shadow_mask_at(const Aov& mask, std::size_t i) { return mask.data[i]; }

// Whether the covered pixels of the window around (x, y) have both shadow values.
bool mixed_window(const Image& image, const Aov& mask, int x, int y, int radius) {
    bool lit = false, dark = false;
    for (int j = std::max(0, y - radius); j <= std::min(image.height - 1, y + radius); ++j)
        for (int i = std::max(0, x - radius); i <= std::min(image.width - 1, x + radius); ++i) {
            std::size_t k = image.index(i, j);
            if (image.rgba[k].a != 1.0f) continue;
            (shadow_mask_at(mask, k) > 0.5f ? dark : lit) = true;
        }
    return lit && dark;
}

} // namespace

float shadow_ray_offset(glm::vec3 p) {
    float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return std::max(32.0f * std::numeric_limits<float>::epsilon() * m, 1e-5f);
}

bool light_reaches(const Light& light, glm::vec3 position, glm::vec3 normal) {
    ToLight t = to_light(light, position);
    if (!(glm::dot(normal, t.l) > 0.0f)) return false;
    if (light.type != LightType::spot) return true;
    return glm::dot(-t.l, light.direction) > std::cos(glm::radians(light.outer_cone_deg));
}

bool occluded1(const EmbreeScene& embree, glm::vec3 origin, glm::vec3 direction, float t_far) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
    ray.dir_x = direction.x, ray.dir_y = direction.y, ray.dir_z = direction.z;
    ray.tnear = 0.0f;
    ray.tfar = t_far;
    ray.mask = ~0u;
    rtcOccluded1(embree.handle(), &context, &ray);
    return ray.tfar == -std::numeric_limits<float>::infinity();  // Embree marks a blocked ray with tfar = -inf
}

ShadowSample trace_shadow_rays(const EmbreeScene& embree, const Scene& scene, glm::vec3 position, glm::vec3 normal,
                               glm::vec3 geometric_normal, std::span<float> visibility) {
    ShadowSample s;
    glm::vec3 scaled_offset = shadow_ray_offset(position) * geometric_normal;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!light.cast_shadows || !light_reaches(light, position, normal)) continue;
        ToLight t = to_light(light, position);
        glm::vec3 origin = position + (glm::dot(geometric_normal, t.l) >= 0.0f ? scaled_offset : -scaled_offset);
        bool blocked = occluded1(embree, origin, t.l, t.distance);
        visibility[i] = blocked ? 0.0f : 1.0f;
        s.occluded_any = s.occluded_any || blocked;
        ++s.rays;
    }
    return s;
}

void add_shadow_boundary(Image& image, int radius) {
    const Aov& mask = image.aovs.at("shadow");
    std::vector<float> band(image.pixel_count(), 0.0f);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.rgba[image.index(x, y)].a == 1.0f && mixed_window(image, mask, x, y, radius))
                band[image.index(x, y)] = 1.0f;
    image.add_aov("shadow_boundary", {"mask"}, 0.0f).data = std::move(band);
}

} // namespace rt
