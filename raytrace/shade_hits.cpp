#include "raytrace/shade_hits.h"

#include "core/error.h"
#include "core/shading.h"
#include "raytrace/hit.h"
#include "raytrace/ray_differentials.h"

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <optional>

namespace rt {

namespace {

// Only a textured surface needs its footprint (the lod of its texture lookups).
bool needs_footprint(const TruthContext& context, const RayHit& hit) {
    if (!context.plan.texture) return false;
    const Mesh& mesh = context.scene.meshes[hit.mesh];
    return context.scene.materials[std::size_t(mesh.material)].diffuse_texture >= 0 && !mesh.uvs.empty();
}

// Eye-space depth: distance along the view axis.
float view_depth(glm::dvec3 view_axis, const TracedRay& ray, float t) {
    return float(double(t) * glm::dot(glm::dvec3(ray.direction), view_axis));
}

// Where each pixel's values go: the image's colour and AOV arrays, looked up once (the map is not touched by
// the shading threads).
struct TruthTargets {
    glm::vec4* rgba;
    float* depth;
    float* normal;
    float* object_id;
    float* uv;
};

TruthTargets targets(Image& image) {
    return {image.rgba.data(), image.aovs.at("depth").data.data(), image.aovs.at("normal").data.data(),
            image.aovs.at("object_id").data.data(), image.aovs.at("uv").data.data()};
}

void write_sample(const TruthTargets& t, std::size_t i, const PixelSample& s) {
    t.rgba[i] = s.rgba;
    t.depth[i] = s.depth;
    t.normal[3 * i + 0] = s.normal.x;
    t.normal[3 * i + 1] = s.normal.y;
    t.normal[3 * i + 2] = s.normal.z;
    t.object_id[i] = s.object_id;
    t.uv[2 * i + 0] = s.uv.x;
    t.uv[2 * i + 1] = s.uv.y;
}

Image empty_truth_image(const Scene& scene) {
    const Camera& c = scene.camera;
    Image image(c.width, c.height, glm::vec4(scene.background, 0.0f));
    image.add_aov("depth", {"Z"}, 0.0f);
    image.add_aov("normal", {"X", "Y", "Z"}, 0.0f);
    image.add_aov("object_id", {"id"}, -1.0f);
    image.add_aov("uv", {"U", "V"}, 0.0f);
    return image;
}

} // namespace

PixelSample background_sample(const Scene& scene) {
    PixelSample s;
    s.rgba = glm::vec4(scene.background, 0.0f);
    return s;
}

PixelSample evaluate_pixel(const TruthContext& context, const TracedRay& ray, const RayHit& hit) {
    if (!hit.hit()) return background_sample(context.scene);
    std::optional<RayDifferential> differential;
    if (needs_footprint(context, hit)) differential = primary_ray_differential(context.differentials, ray);
    SurfacePoint p = surface_point(context.scene, ray, hit, differential ? &*differential : nullptr);
    PixelSample s;
    s.rgba = glm::vec4(shade(context.scene, p, ray.origin), 1.0f);
    s.depth = view_depth(context.differentials.view_axis, ray, hit.t);
    s.normal = p.normal;
    s.object_id = float(p.object_id);
    s.uv = p.uv;
    return s;
}

Image shade_primary_hits(const TruthContext& context, const std::vector<TracedRay>& rays,
                         const std::vector<RayHit>& hits) {
    Image image = empty_truth_image(context.scene);
    RT_CHECK(hits.size() == image.pixel_count() && rays.size() == image.pixel_count());
    TruthTargets out = targets(image);
    tbb::parallel_for(tbb::blocked_range<int>(0, image.height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y) {
            for (int x = 0; x < image.width; ++x) {
                std::size_t i = image.index(x, y);
                write_sample(out, i, evaluate_pixel(context, rays[i], hits[i]));
            }
        }
    });
    return image;
}

} // namespace rt
