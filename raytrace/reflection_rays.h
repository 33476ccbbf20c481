// The ground truth of environment-mapped mirrors (15.3) and of reflection maps (15.5.1): at a mirror hit, the
// reflected ray reflect(d, n) is traced into the scene, recursively through mirrors, beside
// raster/environment_map.cpp. The evaluator takes a batch of mirror hits (a tile's); the hits of its reflected
// rays are lit as one batch, and the mirrors among them recurse as the next batch.
//
// Tracing: a batch's reflected rays in the batch's order, 16 at a time (rtcIntersect16 with a coherent context;
// TruthContext::reflection_trace): a tile's mirror hits are neighbouring pixels, and their reflected rays, even a
// sphere's, stay close enough for packets to beat one rtcIntersect1 per ray (bench/). Each ray's hit is
// rtcIntersect1's, bit for bit, on fig15_8 (tests/raytrace/test_reflection_rays.cpp); only two triangles at
// exactly the same distance could let the packet pick the other one, and the packets depend on the batch alone,
// never on the thread count.
// Depth: a path has at most scene.truth.max_depth segments, the primary ray included (max_depth 1: primary rays
// only). A mirror reached by the last allowed segment returns black: the light of the paths cut off is missing,
// which bounds the error by reflectance^max_depth times the brightest radiance.
// Origin offset: as shadow rays (shadow_rays.h), the hit point moves along the geometric normal, by
// shadow_ray_offset(p), to the side the reflected ray leaves on.
// Secondary hits on ordinary surfaces are lit as primary hits are, by direct_light() (shade_hits.h: shadow and
// projector rays as the plan calls for them) seen from the mirror point, with lod 0 for their textures
// (reflected rays carry no differentials).
// Escaped rays read the environment with its filter at lod 0, as the raster does, or the background colour.
#pragma once

#include "core/scene.h"
#include "raytrace/hit.h"
#include "raytrace/shade_hits.h"

#include <glm/vec3.hpp>

#include <memory>
#include <span>
#include <vector>

namespace rt {

// The radiance each mirror hit mirrors[i] (on a ray of direction d, the path's `depth`-th segment, 1 for a
// primary ray) sends back along -d: reflectance times the radiance arriving along mirror_reflect(d, n)
// (core/shading.h); out is resized to mirrors.size(). The hits' geometric normals must have been computed.
// Adds the reflected rays, and the shadow and projector rays of their hits, to `tally` (not their times).
// With `seen`, also (*seen)[i]: the masks of the ordinary surface mirrors[i]'s reflected path reaches (its
// "shadow", "projector_lit", "projector_occluded"; radiance unused), all 0 where the path escapes or is cut off.
// Scratch space of mirror_radiance(), kept from batch to batch by its caller (one per thread): the facts of
// the triangles reflected rays hit (hit.h; what is cached never changes a result) and one set of buffers per
// path segment, grown on first use, so a batch allocates nothing once they have grown.
struct ReflectionScratch {
    struct Level;
    ReflectionScratch();
    ~ReflectionScratch();
    ReflectionScratch(ReflectionScratch&&) noexcept;
    ReflectionScratch& operator=(ReflectionScratch&&) noexcept;

    TriangleCache triangles;
    std::vector<std::unique_ptr<Level>> levels;  // [depth - 1]: the buffers of the depth-th segment's batch
};

void mirror_radiance(const TruthContext& context, std::span<const SurfaceHit> mirrors, int depth,
                     ReflectionScratch& scratch, std::vector<glm::vec3>& out, EvaluatorTally& tally,
                     std::vector<DirectLight>* seen = nullptr);

} // namespace rt
