// Shadow maps (15.5.2) on their own: the light views, the stored linear depth against closed forms, lookups at
// cube-face seams and outside the frustum, and the depth-pass count per light type.
#include "core/shapes.h"
#include "raster/shadow_map.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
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

} // namespace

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
        for (float d : v.depth)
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

TEST_CASE("shadow map: its image holds every step-th texel of each face side by side, black where no depth",
          "[shadow_map]") {
    Scene s = plane_scene(LightType::point, {0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    s.lights[0].shadow.map_size = 96;
    raster::ShadowMaps maps = raster::render_shadow_maps(s, 32);
    const raster::ShadowMap& m = maps.maps[0];
    REQUIRE(m.faces.size() == 6);
    Image dump = raster::shadow_map_image(m, 40);  // step 3: 32 texels a side
    REQUIRE(dump.width == 6 * 32);
    REQUIRE(dump.height == 32);
    int finite = 0, mismatches = 0;
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) {
                float d = m.faces[std::size_t(f)].depth[std::size_t(3 * j) * 96 + std::size_t(3 * i)];
                glm::vec4 expected = std::isfinite(d) ? glm::vec4(d, d, d, 1.0f) : glm::vec4(0.0f);
                finite += std::isfinite(d) ? 1 : 0;
                mismatches += dump.at(32 * f + i, j) == expected ? 0 : 1;
            }
    CHECK(mismatches == 0);
    CHECK(finite > 0);           // the plane below the light is seen by some faces
    CHECK(finite < 6 * 32 * 32); // and the faces looking up see nothing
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

TEST_CASE("shadow map: the batch evaluator and its form over whole quads give shadow_map_visibility's bits at every point", "[shadow_map]") {
    // spot and directional lights take whole quads of points (point lights call shadow_map_visibility itself);
    // radius 0 is one tap (filtered_compare_lanes takes it without the uniform test), radius 4 makes the bilinear
    // window wider than CompareWindow's, and the grid reaches the map's edges.
    LightType type = GENERATE(LightType::spot, LightType::directional);
    ShadowFilter filter = GENERATE(ShadowFilter::none, ShadowFilter::pcf, ShadowFilter::bilinear);
    int radius = GENERATE(0, 1, 2, 4);
    INFO("filter " << int(filter) << ", radius " << radius);
    Scene s = plane_scene(type, {0.5f, 4.0f, -0.3f}, {-0.2f, -1.0f, 0.1f});
    s.lights[0].shadow.filter = filter;
    s.lights[0].shadow.pcf_radius = radius;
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
    for (int i = 0; i < 32 * 32; ++i) {  // and a coarse one past the plane's edges, across the map's
        batch.position.push_back({-15.0f + 0.95f * float(i % 32), 0.1f * std::cos(float(i)), -15.0f + 0.95f * float(i / 32)});
        batch.normal.push_back({0.0f, 1.0f, 0.0f});
        batch.x.push_back(0);
    }
    std::vector<float> out(batch.size(), -1.0f);
    auto evaluator = raster::shadow_map_evaluator(maps, s);
    evaluator(batch, out);
    std::vector<float> quads(batch.size(), -1.0f);  // the quads' form over every four consecutive points, at once
    REQUIRE(evaluator.evaluate_quads);
    std::vector<raster::QuadPoints> points;
    for (std::size_t k = 0; k + 4 <= batch.size(); k += 4)
        points.push_back({batch.position.data() + k, batch.normal.data() + k});
    evaluator(points, std::span<float>(quads).first(4 * points.size()));
    int differ = 0, quad_differ = 0, shadowed = 0;
    for (std::size_t k = 0; k < batch.size(); ++k) {
        float v = raster::shadow_map_visibility(maps.maps[0], s.lights[0], batch.position[k], batch.normal[k]);
        differ += std::memcmp(&v, &out[k], sizeof v) == 0 ? 0 : 1;
        if (k < batch.size() / 4 * 4) quad_differ += std::memcmp(&v, &quads[k], sizeof v) == 0 ? 0 : 1;
        shadowed += v < 1.0f ? 1 : 0;
    }
    CHECK(differ == 0);
    CHECK(quad_differ == 0);
    CHECK(shadowed > 20);
}

TEST_CASE("shadow map: a directional light's clip w row is exactly (0, 0, 0, 1), so w is 1 at every finite point",
          "[shadow_map]") {
    // The 4- and 8-lane lookups skip the divisions by w of such a face (shadow_lanes.inc LookupConstants::unit_w).
    for (glm::vec3 direction : {glm::vec3(0, -1, 0), glm::vec3(-0.2f, -1.0f, 0.1f), glm::vec3(0.7f, -0.3f, -0.6f),
                                glm::vec3(1, 0, 0)}) {
        Scene sun = plane_scene(LightType::directional, {}, direction);
        raster::ShadowView v = raster::shadow_views(sun, sun.lights[0])[0];
        for (int c = 0; c < 3; ++c) CHECK(v.view_projection[c][3] == 0.0f);
        CHECK(v.view_projection[3][3] == 1.0f);
        glm::vec4 clip = v.view_projection * glm::vec4(1e6f, -3.5f, 123.25f, 1.0f);
        CHECK(clip.w == 1.0f);
    }
    Scene spot = plane_scene(LightType::spot, {0, 2, 0}, {0, -1, 0});
    CHECK(raster::shadow_views(spot, spot.lights[0])[0].view_projection[3][3] != 1.0f);  // perspective: -z_eye
}

namespace {

// Points for the lanes' test: near the shadow's edges of a box over the plane (random, a little off the plane,
// normals turned every way), outside the map's frustum, behind the light (or nearer than a directional light's
// near plane), and not finite (NaN, infinite, huge coordinates; a NaN normal).
void lane_test_points(std::vector<glm::vec3>& position, std::vector<glm::vec3>& normal, glm::vec3 towards_light) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    auto random_normal = [&] { return glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f); };
    for (int i = 0; i < 400; ++i) {  // around the box's shadow, [-1, 1]^2 at y ~ 0
        position.push_back({1.0f * unit(rng), 0.02f * unit(rng), 1.0f * unit(rng)});
        normal.push_back(i % 3 == 0 ? random_normal() : glm::vec3(0.0f, 1.0f, 0.0f));
    }
    for (int i = 0; i < 40; ++i) {  // outside the frustum's sides
        position.push_back({60.0f * unit(rng) + (i % 2 ? 80.0f : -80.0f), unit(rng), 60.0f * unit(rng)});
        normal.push_back(random_normal());
    }
    for (int i = 0; i < 40; ++i) {  // behind the light, or before a directional light's near plane
        position.push_back(60.0f * towards_light + glm::vec3(unit(rng), unit(rng), unit(rng)));
        normal.push_back(random_normal());
    }
    glm::vec3 odd[] = {{nan, 0, 0}, {0, nan, 0}, {0, 0, nan}, {inf, 0, 0}, {0, -inf, 0}, {0, 0, inf},
                       {1e30f, 0, 0}, {0, -1e30f, 0.1f}};
    for (int i = 0; i < 40; ++i) {
        position.push_back(i % 10 < 8 ? odd[i % 8] : glm::vec3(0.1f * unit(rng), 0.0f, 0.1f * unit(rng)));
        normal.push_back(i % 10 == 9 ? glm::vec3(nan, 1.0f, 0.0f) : random_normal());
    }
    std::shuffle(position.begin() + 400, position.end(), rng);  // the odd points mixed into the quads' lanes
}

} // namespace

TEST_CASE("shadow map: quads in 8 lanes (AVX2) give the 4-lane road's, the batch's and shadow_map_visibility's bits",
          "[shadow_map]") {
    LightType type = GENERATE(LightType::spot, LightType::directional);
    ShadowFilter filter = GENERATE(ShadowFilter::none, ShadowFilter::bilinear);
    int radius = GENERATE(0, 1, 2);
    INFO("type " << int(type) << ", filter " << int(filter) << ", radius " << radius << ", AVX2 "
                 << (__builtin_cpu_supports("avx2") ? "yes" : "no"));
    Scene s = plane_scene(type, {0.5f, 4.0f, -0.3f}, {-0.2f, -1.0f, 0.1f});
    s.lights[0].shadow.filter = filter;
    s.lights[0].shadow.pcf_radius = radius;
    Light unshadowed;  // light 0 casts none: the shadowed light is light 1, each point's factors two apart
    unshadowed.type = LightType::point;
    s.lights.insert(s.lights.begin(), unshadowed);
    Mesh box = make_box({1.0f, 0.2f, 1.0f}, {1.0f, 1.0f}, 1);
    transform_mesh(box, object_matrix({0.0f, 2.0f, 0.0f}, glm::vec3(0.3f), glm::vec3(1.0f)));
    s.meshes.push_back(box);
    raster::ShadowMaps maps = raster::render_shadow_maps(s, 32);
    REQUIRE(maps.maps.size() == 1);
    const Light& light = s.lights[1];
    std::vector<glm::vec3> position, normal;
    glm::vec3 towards = light.type == LightType::directional ? -light.direction : glm::normalize(light.position);
    lane_test_points(position, normal, towards);
    REQUIRE(position.size() % 4 == 0);
    const std::size_t n = position.size(), lights = 2;

    std::vector<float> expected(n);
    int lit = 0, shadowed = 0, between = 0;
    for (std::size_t k = 0; k < n; ++k) {
        expected[k] = raster::shadow_map_visibility(maps.maps[0], light, position[k], normal[k]);
        lit += expected[k] == 1.0f ? 1 : 0;
        shadowed += expected[k] == 0.0f ? 1 : 0;
        between += expected[k] > 0.0f && expected[k] < 1.0f ? 1 : 0;
    }
    CHECK(lit > 100);
    CHECK(shadowed > 5);
    CHECK(shadowed + between > 40);
    if (filter == ShadowFilter::bilinear && radius > 0) CHECK(between > 5);

    // The quads' form, 8 lanes and 4, handed runs of 1, 3, 16 and 2 quads (odd counts leave a quad to 4 lanes).
    auto quads_form = [&](int max_lanes) {
        auto evaluator = raster::shadow_map_evaluator(maps, s, max_lanes);
        std::vector<float> out(n * lights, -1.0f);
        const std::size_t runs[] = {1, 3, 16, 2};
        for (std::size_t q = 0, r = 0; q < n / 4; q += runs[r % 4], ++r) {
            std::size_t count = std::min(runs[r % 4], n / 4 - q);
            std::vector<raster::QuadPoints> quads;
            for (std::size_t j = q; j < q + count; ++j) quads.push_back({&position[4 * j], &normal[4 * j]});
            evaluator(quads, std::span<float>(out).subspan(4 * q * lights, 4 * count * lights));
        }
        return out;
    };
    auto batch_form = [&](int max_lanes) {
        raster::FragmentBatch batch;
        for (std::size_t k = 0; k < n; ++k) batch.position.push_back(position[k]), batch.normal.push_back(normal[k]);
        batch.x.assign(n, 0);  // batch.size() counts x
        std::vector<float> out(n * lights, -1.0f);
        raster::shadow_map_evaluator(maps, s, max_lanes)(batch, out);
        return out;
    };
    std::vector<float> forms[] = {quads_form(8), quads_form(4), batch_form(8), batch_form(4)};
    for (int f = 0; f < 4; ++f) {
        INFO("form " << f << " (quads 8, quads 4, batch 8, batch 4)");
        int differ = 0, touched = 0;
        for (std::size_t k = 0; k < n; ++k) {
            differ += std::memcmp(&expected[k], &forms[f][k * lights + 1], sizeof(float)) == 0 ? 0 : 1;
            touched += forms[f][k * lights] == -1.0f ? 0 : 1;  // light 0's factors are left as they were
        }
        CHECK(differ == 0);
        CHECK(touched == 0);
    }
}
