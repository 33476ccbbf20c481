// Shadow maps (15.5.2) on their own: the light views, the stored linear depth against closed forms, lookups at
// cube-face seams and outside the frustum, and the depth-pass count per light type.
#include "core/shapes.h"
#include "raster/depth_tiles.h"
#include "raster/pipeline.h"
#include "raster/shadow_map.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <set>
#include <vector>

using namespace rt;

namespace {

// A 20 x 20 ground plane at y = 0 and one shadow-casting light.
Scene plane_scene(LightType type, glm::vec3 position, glm::vec3 direction) {
    Scene s;
    s.materials.push_back(Material{});
    Mesh plane = make_plane({20.0f, 20.0f}, {1.0f, 1.0f}, 4);
    s.meshes.push_back(plane);
    Light l;
    l.type = type;
    l.position = position;
    l.direction = glm::normalize(direction);
    l.cast_shadows = true;
    l.shadow.map_size = 256;
    s.lights.push_back(l);
    return s;
}

// The linear depth of a stored z_ndc as the header states it (GL: [-1, 1] from near to far), in double.
float linear_from_ndc(const raster::ShadowView& v, float z_ndc) {
    if (!std::isfinite(z_ndc)) return INFINITY;
    double n = v.near, f = v.far, z = z_ndc;
    if (v.orthographic) return float(n + 0.5 * (z + 1.0) * (f - n));
    return float(2.0 * n * f / ((f + n) - z * (f - n)));
}

} // namespace

TEST_CASE("shadow map: the tiled layout puts texel (i, j) in 8x8 tile (i / 8, j / 8), once each", "[shadow_map]") {
    // tile (1, 0), row 1, column 1 of a 16-texel map; tile (0, 1) of it starts after two whole tiles
    CHECK(raster::depth_index(9, 1, 16) == 64 + 8 + 1);
    CHECK(raster::depth_index(0, 8, 16) == 128);
    CHECK(raster::depth_index(7, 7, 16) == 63);
    for (int size : {16, 21, 40}) {
        std::set<std::size_t> seen;
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                std::size_t k = raster::depth_index(i, j, size);
                CHECK(k < raster::depth_tiled_count(size));
                seen.insert(k);
            }
        CHECK(seen.size() == std::size_t(size) * std::size_t(size));
    }
    CHECK(raster::depth_tiled_count(21) == 24 * 24);
}

TEST_CASE("shadow map: every texel read through at() is the depth pass's z_ndc made linear, bit for bit",
          "[shadow_map]") {
    for (LightType type : {LightType::spot, LightType::directional})
        for (int size : {64, 100}) {  // whole tiles and padded ones
            Scene s = plane_scene(type, {0.0f, 6.0f, 1.0f}, {0.0f, -1.0f, -0.2f});
            Mesh ball = make_sphere(1.5f, 24, 12, {1.0f, 1.0f});
            for (glm::vec3& p : ball.positions) p.y += 2.0f;
            s.meshes.push_back(ball);
            s.lights[0].shadow.map_size = size;
            raster::ShadowMaps maps = raster::render_shadow_maps(s, size == 64 ? 32 : 13);  // 13: tiles unaligned
            const raster::ShadowView& v = maps.maps[0].faces[0];
            raster::View view{v.view_projection, v.size, v.size, s.lights[0].position};
            raster::VisibilityPass pass = raster::render_visibility(s, view, 32, false);
            REQUIRE(v.depth.size() == raster::depth_tiled_count(size));
            int differ = 0, finite = 0, distinct_rows = 0;
            for (int j = 0; j < size; ++j)
                for (int i = 0; i < size; ++i) {
                    float expected = linear_from_ndc(v, pass.visibility.depth[std::size_t(j * size + i)]);
                    float got = v.at(i, j);
                    if (std::memcmp(&expected, &got, sizeof got) != 0) ++differ;
                    finite += std::isfinite(got) ? 1 : 0;
                }
            for (int j = 1; j < size; ++j) distinct_rows += v.at(size / 2, j) != v.at(size / 2, j - 1) ? 1 : 0;
            // the image a reader sees: every step-th texel (step 3 of 64 for 30 pixels, 2 of 100 for 50)
            int max_face = size == 64 ? 30 : 50, step = size == 64 ? 3 : 2;
            Image dump = raster::shadow_map_image(maps.maps[0], max_face);
            REQUIRE(dump.width == (size + step - 1) / step);
            for (int j = 0; j < dump.height; ++j)
                for (int i = 0; i < dump.width; ++i) {
                    float d = v.at(i * step, j * step);
                    glm::vec4 expected = std::isfinite(d) ? glm::vec4(d, d, d, 1.0f) : glm::vec4(0.0f);
                    if (dump.at(i, j) != expected) ++differ;
                }
            CHECK(differ == 0);
            CHECK(finite > size * size / 4);   // the plane and the ball fill much of the map
            CHECK(distinct_rows > size / 4);   // and the depths vary, so a misplaced texel would show
        }
}

TEST_CASE("shadow map: one view per spot and directional light, six 90-degree faces per point light",
          "[shadow_map]") {
    Scene spot = plane_scene(LightType::spot, {0, 2, 0}, {0, -1, 0});
    CHECK(raster::shadow_views(spot, spot.lights[0]).size() == 1);
    Scene point = plane_scene(LightType::point, {0, 2, 0}, {0, -1, 0});
    std::vector<raster::ShadowView> faces = raster::shadow_views(point, point.lights[0]);
    REQUIRE(faces.size() == 6);
    // each face looks along its axis: the point 1 unit along it has light depth 1
    glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) CHECK(raster::light_depth(faces[std::size_t(f)], point.lights[0].position + axes[f]) == Approx(1.0f));
    Scene sun = plane_scene(LightType::directional, {}, {0, -1, 0});
    std::vector<raster::ShadowView> ortho = raster::shadow_views(sun, sun.lights[0]);
    REQUIRE(ortho.size() == 1);
    CHECK(ortho[0].orthographic);
}

TEST_CASE("shadow map: stored depth is the linear distance along the light's axis", "[shadow_map]") {
    for (LightType type : {LightType::spot, LightType::directional}) {
        Scene s = plane_scene(type, {0.0f, 2.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
        raster::ShadowMaps maps = raster::render_shadow_maps(s, 32);
        REQUIRE(maps.maps.size() == 1);
        CHECK(maps.passes == 1);
        const raster::ShadowView& v = maps.maps[0].faces[0];
        // the plane y = 0 seen straight down: every texel stores the light depth of the plane
        float expected = raster::light_depth(v, {0.0f, 0.0f, 0.0f});
        int covered = 0;
        for (float d : v.depth)  // padding texels are +infinity
            if (std::isfinite(d)) {
                ++covered;
                CHECK(d == Approx(expected).epsilon(1e-4));
            }
        CHECK(covered > 0);
    }
}

TEST_CASE("shadow map: an unoccluded plane is lit everywhere, across cube seams and outside the frustum",
          "[shadow_map]") {
    Scene s = plane_scene(LightType::point, {0.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    raster::ShadowMaps maps = raster::render_shadow_maps(s, 32);
    CHECK(maps.passes == 6);
    const Light& light = s.lights[0];
    // points on the plane along the diagonals, where the -y face meets the side faces (|x| = 1 or |z| = 1)
    for (float t = -6.0f; t <= 6.0f; t += 0.0625f)
        for (glm::vec3 p : {glm::vec3(t, 0, t), glm::vec3(t, 0, -t), glm::vec3(1.0f, 0, t), glm::vec3(t, 0, 1.0f)}) {
            float v = raster::shadow_map_visibility(maps.maps[0], light, p, {0.0f, 1.0f, 0.0f});
            INFO("point " << p.x << ", " << p.z);
            CHECK(v == 1.0f);
        }
    // a spot light's map: points outside its cone are not in its frustum, and are lit by the map
    Scene spot = plane_scene(LightType::spot, {0.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    spot.lights[0].outer_cone_deg = 10.0f;
    raster::ShadowMaps spot_maps = raster::render_shadow_maps(spot, 32);
    float outside = raster::shadow_map_visibility(spot_maps.maps[0], spot.lights[0], {5.0f, 0.0f, 0.0f}, {0, 1, 0});
    float behind = raster::shadow_map_visibility(spot_maps.maps[0], spot.lights[0], {0.0f, 3.0f, 0.0f}, {0, 1, 0});
    CHECK(outside == 1.0f);
    CHECK(behind == 1.0f);
}

TEST_CASE("shadow map: a caster between light and plane shadows the plane under it", "[shadow_map]") {
    Scene s = plane_scene(LightType::spot, {0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    Mesh box = make_box({1.0f, 0.2f, 1.0f}, {1.0f, 1.0f}, 1);
    transform_mesh(box, object_matrix({0.0f, 2.0f, 0.0f}, glm::vec3(0.0f), glm::vec3(1.0f)));
    s.meshes.push_back(box);
    raster::ShadowMaps maps = raster::render_shadow_maps(s, 32);
    const raster::ShadowMap& m = maps.maps[0];
    // the box's shadow on y = 0 spans |x|, |z| < 0.5 * 4 / (4 - 2.1) = 1.05 (its top edge's projection)
    CHECK(raster::shadow_map_visibility(m, s.lights[0], {0.0f, 0.0f, 0.0f}, {0, 1, 0}) == 0.0f);
    CHECK(raster::shadow_map_visibility(m, s.lights[0], {0.8f, 0.0f, -0.8f}, {0, 1, 0}) == 0.0f);
    CHECK(raster::shadow_map_visibility(m, s.lights[0], {1.2f, 0.0f, 0.0f}, {0, 1, 0}) == 1.0f);
    // the box's lit top is not shadowed by itself
    CHECK(raster::shadow_map_visibility(m, s.lights[0], {0.1f, 2.1f, 0.2f}, {0, 1, 0}) == 1.0f);
    Image dump = raster::shadow_map_image(m, 128);
    CHECK(dump.width == 128);
    CHECK(dump.at(64, 64).a == 1.0f);
    CHECK(dump.at(64, 64).r == Approx(1.9f).epsilon(1e-3));  // the box's top, 1.9 below the light
}

TEST_CASE("shadow map: filtered lookups are exactly 0 or 1 away from a shadow's edge and step between at it",
          "[shadow_map]") {
    Scene s = plane_scene(LightType::spot, {0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    Mesh box = make_box({1.0f, 0.2f, 1.0f}, {1.0f, 1.0f}, 1);
    transform_mesh(box, object_matrix({0.0f, 2.0f, 0.0f}, glm::vec3(0.0f), glm::vec3(1.0f)));
    s.meshes.push_back(box);
    for (ShadowFilter filter : {ShadowFilter::none, ShadowFilter::pcf, ShadowFilter::bilinear})
        for (int radius : {0, 1, 2, 5}) {  // 5: wider than the comparison window, some taps read the map directly
            s.lights[0].shadow.filter = filter;
            s.lights[0].shadow.pcf_radius = radius;
            raster::ShadowMaps maps = raster::render_shadow_maps(s, 32);
            INFO("filter " << int(filter) << ", radius " << radius);
            // along x across the shadow's edge near x = 1.05: shadowed, then a ramp (the filter's taps), then lit
            float previous = 0.0f;
            int between = 0;
            for (float x = 0.0f; x <= 2.0f; x += 1.0f / 256.0f) {
                float v = raster::shadow_map_visibility(maps.maps[0], s.lights[0], {x, 0.0f, 0.3f}, {0, 1, 0});
                CHECK(v >= previous - 1e-6f);
                if (x < 0.5f) CHECK(v == 0.0f);
                if (x > 1.7f) CHECK(v == 1.0f);
                if (v > 0.0f && v < 1.0f) ++between;
                previous = v;
            }
            if (filter != ShadowFilter::none && radius > 0) CHECK(between > 0);
        }
}

TEST_CASE("shadow map: the batch evaluator gives shadow_map_visibility's bits at every point", "[shadow_map]") {
    // spot and directional lights take four points at a time (point lights call shadow_map_visibility itself).
    LightType type = GENERATE(LightType::spot, LightType::directional);
    ShadowFilter filter = GENERATE(ShadowFilter::none, ShadowFilter::bilinear);
    Scene s = plane_scene(type, {0.5f, 4.0f, -0.3f}, {-0.2f, -1.0f, 0.1f});
    s.lights[0].shadow.filter = filter;
    Mesh box = make_box({1.0f, 0.2f, 1.0f}, {1.0f, 1.0f}, 1);
    transform_mesh(box, object_matrix({0.0f, 2.0f, 0.0f}, glm::vec3(0.3f), glm::vec3(1.0f)));
    s.meshes.push_back(box);
    raster::ShadowMaps maps = raster::render_shadow_maps(s, 32);
    raster::FragmentBatch batch;
    for (int i = 0; i < 1027; ++i) {  // a grid across the box's shadow, points a little below or above the plane
        float t = float(i);
        batch.position.push_back({-2.0f + 0.125f * float(i % 32), 0.05f * std::sin(t), -2.0f + 0.125f * float(i / 32)});
        batch.normal.push_back(glm::normalize(glm::vec3(0.3f * std::sin(17.0f * t), std::cos(5.0f * t), 0.3f)));
        batch.x.push_back(0);  // batch.size() counts x
    }
    std::vector<float> out(batch.size(), -1.0f);
    raster::shadow_map_evaluator(maps, s)(batch, out);
    int differ = 0, shadowed = 0;
    for (std::size_t k = 0; k < batch.size(); ++k) {
        float v = raster::shadow_map_visibility(maps.maps[0], s.lights[0], batch.position[k], batch.normal[k]);
        differ += std::memcmp(&v, &out[k], sizeof v) == 0 ? 0 : 1;
        shadowed += v < 1.0f ? 1 : 0;
    }
    CHECK(differ == 0);
    CHECK(shadowed > 20);
}
