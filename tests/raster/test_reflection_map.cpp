// Reflection mapping (15.5.1) on the raster side: the six face views against core/cubemap.h's orientation
// (what a face saw is what sample_cube reads back), box projection in closed form, the passes the plan calls
// for, and the hard cases (1x1 faces, a probe inside geometry, a mirror that sees itself, thread count).
#include "core/cubemap.h"
#include "core/scene_load.h"
#include "core/shapes.h"
#include "raster/environment_map.h"
#include "raster/pipeline.h"
#include "raster/raster.h"
#include "raster/reflection_map.h"
#include "raster/vertex_stage.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <vector>

using namespace rt;

namespace {

// A material of colour `c` seen with ambient light 1 and no lights: shade() gives exactly c.
int flat_material(Scene& s, glm::vec3 c, bool mirror = false) {
    Material m;
    m.name = "m";
    m.name += std::to_string(s.materials.size());  // (not "m" + ...: GCC 12's false -Wrestrict)
    m.diffuse = c;
    m.mirror = mirror;
    s.materials.push_back(m);
    return int(s.materials.size() - 1);
}

void add_object(Scene& s, Mesh mesh, int material) {
    mesh.material = material;
    mesh.object_id = int(s.object_names.size());
    s.object_names.push_back("object_" + std::to_string(mesh.object_id));
    s.meshes.push_back(std::move(mesh));
}

Mesh box_at(glm::vec3 centre, glm::vec3 size) {
    Mesh m = make_box(size, {1.0f, 1.0f}, 1);
    transform_mesh(m, object_matrix(centre, glm::vec3(0.0f), glm::vec3(1.0f)));
    return m;
}

// A grey room (box of side 8 around the origin, seen from inside) with a small mirror sphere at the origin
// (object 1), ambient 1, no lights; the camera looks at the sphere from +z.
Scene room_scene(int cube_size) {
    Scene s;
    s.ambient = glm::vec3(1.0f);
    s.camera.eye = {0.0f, 0.0f, 3.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.width = s.camera.height = 32;
    add_object(s, box_at({0, 0, 0}, {8, 8, 8}), flat_material(s, glm::vec3(0.5f)));
    add_object(s, make_sphere(0.5f, 24, 12, {1, 1}), flat_material(s, glm::vec3(0.0f), true));
    s.reflection.cube_size = cube_size;
    return s;
}

glm::vec3 rgb(glm::vec4 c) { return glm::vec3(c); }

bool bitwise_equal(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) == 0;
}

bool all_finite(const Image& image) {
    for (const glm::vec4& p : image.rgba)
        if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b)) return false;
    return true;
}

RenderResult render_with(const Scene& s, int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    return render_raster(s, plan_effects(s));
}

} // namespace

TEST_CASE("reflection map: each face view looks along its axis with table 8.19's orientation",
          "[reflection_map]") {
    // The view of face f maps cube_direction(f, uv) to the window position of texel uv, rows flipped (GL ups).
    for (int f = 0; f < 6; ++f)
        for (glm::vec2 uv : {glm::vec2(0.5f), glm::vec2(0.2f, 0.7f), glm::vec2(0.9f, 0.1f)}) {
            raster::View v = raster::cube_face_view({1, 2, 3}, f, 64, 0.1f, 10.0f, -1);
            glm::vec4 clip = v.view_projection * glm::vec4(glm::vec3(1, 2, 3) + 2.0f * cube_direction(f, uv), 1.0f);
            INFO("face " << f << " uv " << uv.x << ", " << uv.y);
            REQUIRE(clip.w > 0.0f);
            CHECK(0.5f * (clip.x / clip.w + 1.0f) == Approx(uv.x).margin(1e-5));
            CHECK(0.5f * (clip.y / clip.w + 1.0f) == Approx(uv.y).margin(1e-5));  // t grows up the window
        }
}

TEST_CASE("reflection map: sample_cube reads back what each face saw, with no flip", "[reflection_map]") {
    // One small marker box per face at an asymmetric direction: the cube map shows the marker along that
    // direction and the room along its mirror images (a flipped s or t would swap them).
    Scene s = room_scene(64);
    const glm::vec3 off[6] = {{3, 1, -1.5f}, {-3, -1.2f, 1}, {1.3f, 3, -1}, {-1, -3, 1.4f}, {1.2f, 0.9f, 3}, {-1.1f, 1.4f, -3}};
    for (int f = 0; f < 6; ++f) add_object(s, box_at(off[f], glm::vec3(0.6f)), flat_material(s, {1, 0, 0}));
    raster::ReflectionMaps maps = raster::render_reflection_maps(s, {});
    REQUIRE(maps.probes.size() == 1);
    CHECK(maps.passes == 6);
    const raster::ReflectionProbe& probe = maps.probes[0];
    CHECK(probe.object == 1);
    CHECK(glm::length(probe.centre) < 1e-5f);  // the sphere's bounds centre
    for (int f = 0; f < 6; ++f) {
        INFO("face " << f);
        glm::vec3 d = off[f];
        CHECK(cube_coord(d).face == f);
        CHECK(rgb(sample_cube(probe.cube, d, Filter::nearest, 0.0f)) == glm::vec3(1, 0, 0));
        int major = f / 2;
        for (int axis = 0; axis < 3; ++axis) {
            if (axis == major) continue;
            glm::vec3 mirrored = d;
            mirrored[axis] = -mirrored[axis];
            CHECK(rgb(sample_cube(probe.cube, mirrored, Filter::nearest, 0.0f)) == glm::vec3(0.5f));
        }
    }
}

TEST_CASE("reflection map: box projection reads the map towards where the reflected ray leaves the proxy",
          "[reflection_map]") {
    raster::ReflectionProbe probe;
    probe.centre = {0.0f, 1.0f, 0.0f};
    probe.proxy_min = {-10.0f, 0.0f, -10.0f};
    probe.proxy_max = {10.0f, 10.0f, 10.0f};
    glm::vec3 down(0.0f, -1.0f, 0.0f);
    // single viewpoint: the reflected direction itself
    CHECK(raster::reflection_lookup_direction(probe, ReflectionMode::single_viewpoint, {1, 1, 0}, down) == down);
    // box projected: from (1, 1, 0) straight down the ray meets the floor at (1, 0, 0), seen from the probe
    // along (1, -1, 0)
    glm::vec3 d = raster::reflection_lookup_direction(probe, ReflectionMode::box_projected, {1, 1, 0}, down);
    CHECK(glm::length(d - glm::vec3(1, -1, 0)) < 1e-5f);
    // along +x from (0, 2, 3): the wall x = 10 at (10, 2, 3), from the probe (10, 1, 3)
    d = raster::reflection_lookup_direction(probe, ReflectionMode::box_projected, {0, 2, 3}, {1, 0, 0});
    CHECK(glm::length(d - glm::vec3(10, 1, 3)) < 1e-4f);
    // a point outside the proxy falls back to the reflected direction
    CHECK(raster::reflection_lookup_direction(probe, ReflectionMode::box_projected, {0, 20, 0}, down) == down);
    // at the probe itself box projection changes nothing (up to scale)
    d = raster::reflection_lookup_direction(probe, ReflectionMode::box_projected, probe.centre, glm::normalize(glm::vec3(1, 2, 3)));
    CHECK(glm::length(glm::normalize(d) - glm::normalize(glm::vec3(1, 2, 3))) < 1e-5f);
}

TEST_CASE("reflection map: passes only for mirrors that see other geometry", "[reflection_map][counters]") {
    // no mirror: no reflection in the plan, no pass, no counter
    Scene plain = room_scene(8);
    plain.materials[1].mirror = false;
    RenderResult r0 = render_raster(plain, plan_effects(plain));
    CHECK_FALSE(plan_effects(plain).reflection);
    CHECK(r0.counters.count("passes.reflection") == 0);
    for (const PassTime& p : r0.passes) CHECK(p.name != "reflection");

    // one mirror in a room: exactly six faces, timed as "reflection", shown as reflection_map_<object>
    Scene one = room_scene(8);
    RenderResult r1 = render_raster(one, plan_effects(one));
    CHECK(r1.counters.at("passes.reflection") == 6);
    int reflection_passes = 0;
    for (const PassTime& p : r1.passes) reflection_passes += p.name == "reflection" ? 1 : 0;
    CHECK(reflection_passes == 1);
    REQUIRE(r1.side_images.count("reflection_map_1_object_1") == 1);
    CHECK(r1.side_images.at("reflection_map_1_object_1").width == 6 * 8);
    CHECK(r1.side_images.at("reflection_map_1_object_1").height == 8);

    // a mirror alone: it looks the environment (or background) up directly, no passes
    Scene alone = room_scene(8);
    alone.meshes.erase(alone.meshes.begin());
    RenderResult r2 = render_raster(alone, plan_effects(alone));
    CHECK(plan_effects(alone).reflection);
    CHECK(r2.counters.at("passes.reflection") == 0);
    CHECK(r2.side_images.empty());
}

TEST_CASE("reflection map: the mirror shows reflectance times the map", "[reflection_map]") {
    // In a uniform grey room every direction of the map is 0.5: the mirror's pixels are reflectance * 0.5.
    Scene s = room_scene(16);
    s.materials[1].reflectance = {0.8f, 0.6f, 0.4f};
    RenderResult r = render_raster(s, plan_effects(s));
    const Aov& id = r.image.aovs.at("object_id");
    int mirror_pixels = 0;
    for (std::size_t i = 0; i < r.image.pixel_count(); ++i) {
        if (id.data[i] != 1.0f) continue;
        ++mirror_pixels;
        CHECK(glm::length(rgb(r.image.rgba[i]) - glm::vec3(0.4f, 0.3f, 0.2f)) < 1e-5f);
    }
    CHECK(mirror_pixels > 20);
}

TEST_CASE("reflection map: hard cases stay finite and deterministic", "[reflection_map][hard]") {
    SECTION("1x1 cube faces") {
        Scene s = room_scene(1);
        RenderResult r = render_raster(s, plan_effects(s));
        CHECK(r.counters.at("passes.reflection") == 6);
        CHECK(all_finite(r.image));
    }
    SECTION("a probe inside geometry") {
        Scene s = room_scene(16);
        add_object(s, box_at({2, 0, 0}, glm::vec3(1.0f)), flat_material(s, {0, 0, 1}));
        s.reflection.has_probe = true;
        s.reflection.probe = {2.0f, 0.0f, 0.0f};  // inside the blue box: every face sees its inside
        raster::ReflectionMaps maps = raster::render_reflection_maps(s, {});
        REQUIRE(maps.probes.size() == 1);
        for (glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0.3f, 0.2f, -1)})
            CHECK(rgb(sample_cube(maps.probes[0].cube, d, Filter::bilinear, 0.0f)) == glm::vec3(0, 0, 1));
        CHECK(all_finite(render_raster(s, plan_effects(s)).image));
    }
    SECTION("the camera inside the proxy box, box projected") {
        Scene s = room_scene(16);
        s.reflection.mode = ReflectionMode::box_projected;
        s.reflection.has_proxy = true;
        s.reflection.proxy_min = glm::vec3(-4.0f);
        s.reflection.proxy_max = glm::vec3(4.0f);
        RenderResult r = render_raster(s, plan_effects(s));
        CHECK(all_finite(r.image));
        // the room is uniform, so the correction changes nothing here
        const Aov& id = r.image.aovs.at("object_id");
        for (std::size_t i = 0; i < r.image.pixel_count(); ++i)
            if (id.data[i] == 1.0f) CHECK(glm::length(rgb(r.image.rgba[i]) - glm::vec3(0.5f)) < 1e-5f);
    }
    SECTION("a mirror that sees itself: no inter-reflection") {
        // one mirror object made of two facing walls: neither is in the object's own map
        Scene s = room_scene(16);
        Mesh walls = box_at({0, 0, -1.5f}, {3, 3, 0.1f});
        Mesh other = box_at({0, 0, 1.5f}, {3, 3, 0.1f});
        std::uint32_t base = std::uint32_t(walls.positions.size());
        walls.positions.insert(walls.positions.end(), other.positions.begin(), other.positions.end());
        walls.normals.insert(walls.normals.end(), other.normals.begin(), other.normals.end());
        walls.uvs.insert(walls.uvs.end(), other.uvs.begin(), other.uvs.end());
        for (std::uint32_t i : other.indices) walls.indices.push_back(base + i);
        s.meshes[1] = walls;
        s.meshes[1].material = 1;
        s.meshes[1].object_id = 1;
        s.camera.eye = {0.5f, 0.3f, 1.0f};
        RenderResult r = render_raster(s, plan_effects(s));
        CHECK(r.counters.at("passes.reflection") == 6);
        CHECK(all_finite(r.image));
        const Aov& id = r.image.aovs.at("object_id");
        for (std::size_t i = 0; i < r.image.pixel_count(); ++i)
            if (id.data[i] == 1.0f) CHECK(glm::length(rgb(r.image.rgba[i]) - glm::vec3(0.5f)) < 1e-5f);
    }
    SECTION("same bits with 1 and 2 threads") {
        Scene s = room_scene(32);
        const glm::vec3 off[3] = {{3, 1, -1.5f}, {-1, -3, 1.4f}, {1.2f, 0.9f, 3}};
        for (glm::vec3 o : off) add_object(s, box_at(o, glm::vec3(0.6f)), flat_material(s, {1, 0.2f, 0}));
        s.materials[0].specular = glm::vec3(0.3f);
        Light light;
        light.position = {1.0f, 2.0f, 1.5f};
        s.lights.push_back(light);
        s.camera.width = s.camera.height = 48;
        RenderResult a = render_with(s, 1), b = render_with(s, 2);
        CHECK(bitwise_equal(a.image, b.image));
        CHECK(bitwise_equal(a.side_images.at("reflection_map_1_object_1"), b.side_images.at("reflection_map_1_object_1")));
    }
}

namespace {

// render_view's image of `view`, turned as render_views stores it: rows bottom-up, every alpha 1.
std::vector<glm::vec4> face_as_stored(const Scene& s, const raster::View& view, const raster::EffectEvaluators& e,
                                      raster::PassCounts& counts) {
    Image image = raster::render_view(s, view, s.raster, e, counts, {}, false);
    std::vector<glm::vec4> out;
    for (int y = image.height - 1; y >= 0; --y)
        for (int x = 0; x < image.width; ++x) out.push_back(glm::vec4(glm::vec3(image.at(x, y)), 1.0f));
    return out;
}

bool same_counts(const raster::PassCounts& a, const raster::PassCounts& b) {
    return a.assembly.submitted == b.assembly.submitted && a.assembly.clipped == b.assembly.clipped &&
           a.assembly.culled == b.assembly.culled && a.assembly.degenerate == b.assembly.degenerate &&
           a.fragments_rasterized == b.fragments_rasterized && a.fragments_shaded == b.fragments_shaded;
}

} // namespace

TEST_CASE("reflection map: faces rendered as one job are each face's own pass, rows bottom-up, alpha 1",
          "[reflection_map][threads]") {
    // fig15_8 (a textured ground, a cube, a mirror sphere) with a second mirror sphere, so that each probe's faces
    // see the other mirror through their own evaluators; faces of 40 and 38 pixels (partial tiles, 38: of rows that
    // are no multiple of four pixels, as the scan for uncovered pixels takes them); with and without an environment
    // behind them.
    bool environment = GENERATE(false, true);
    Scene s = load_scene(std::string(RT_SOURCE_DIR) + "/scenes/fig15_8_moved_cube.json", {});
    Mesh second = make_sphere(0.5f, 24, 12, {1, 1});
    transform_mesh(second, object_matrix({-1.8f, 0.5f, 0.6f}, glm::vec3(0.0f), glm::vec3(1.0f)));
    add_object(s, second, 1);
    if (environment) {
        std::array<Image, 6> faces;
        for (int f = 0; f < 6; ++f) faces[std::size_t(f)] = Image(4, 4, glm::vec4(0.1f * float(f), 0.5f, 1.0f, 1.0f));
        s.environment.cube = cube_from_faces("faces", std::move(faces));
    }
    const int n = GENERATE(40, 38);
    const glm::vec3 probe[2] = {{0.0f, 1.0f, 0.0f}, {-1.8f, 0.5f, 0.6f}};
    const int hidden[2] = {1, 3};
    raster::EffectEvaluators evaluators[2];
    std::vector<raster::ViewJob> jobs;
    std::vector<std::vector<glm::vec4>> together(12, std::vector<glm::vec4>(std::size_t(n) * n));
    for (int p = 0; p < 2; ++p) {
        evaluators[p].radiance = raster::environment_mirror_evaluator(s, probe[p], Evaluator::approx);
        for (int f = 0; f < 6; ++f) {
            raster::ViewJob job;
            job.view = raster::cube_face_view(probe[p], f, n, 0.01f, 30.0f, hidden[p]);
            job.evaluators = &evaluators[p];
            job.out.width = n;
            job.out.row_stride = -n;
            job.out.rgba = together[std::size_t(6 * p + f)].data() + std::ptrdiff_t(n - 1) * n;
            jobs.push_back(job);
        }
    }
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
        raster::render_views(s, s.raster, jobs);
    }
    std::uint64_t shaded = 0;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        INFO("probe " << j / 6 << " face " << j % 6 << (environment ? " with" : " without") << " environment");
        // one at a time on one thread, into rows stored top-down this time
        std::vector<glm::vec4> alone(std::size_t(n) * n);
        raster::ViewJob one = jobs[j];
        one.out.row_stride = n;
        one.out.rgba = alone.data();
        {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
            raster::render_views(s, s.raster, std::span<raster::ViewJob>(&one, 1));
        }
        raster::PassCounts counts;
        std::vector<glm::vec4> reference = face_as_stored(s, jobs[j].view, *jobs[j].evaluators, counts);
        CHECK(std::memcmp(together[j].data(), reference.data(), reference.size() * sizeof(glm::vec4)) == 0);
        for (int y = 0; y < n; ++y)  // the same texels, row y of the pass being stored row n - 1 - y above
            CHECK(std::memcmp(alone.data() + std::ptrdiff_t(y) * n, reference.data() + std::ptrdiff_t(n - 1 - y) * n,
                              std::size_t(n) * sizeof(glm::vec4)) == 0);
        CHECK(same_counts(jobs[j].counts, counts));
        CHECK(same_counts(one.counts, counts));
        shaded += counts.fragments_shaded;
    }
    CHECK(shaded > 12u * n);  // the faces see something besides the background
    // the first probe's +y face sees the sky alone: its tiles take the path of tiles that no triangle overlaps
    CHECK(jobs[2].counts.assembly.submitted > 0);
    CHECK(jobs[2].counts.fragments_rasterized == 0);
}

TEST_CASE("reflection map: a face's vertex stage leaves the hidden mirror's vertices out", "[reflection_map]") {
    // room_scene: the room (object 0) and the mirror sphere (object 1) seen from its own probe.
    Scene s = room_scene(16);
    raster::View face = raster::cube_face_view({0, 0, 0}, 4, 16, 0.01f, 20.0f, 1);
    raster::TransformedVertices all = raster::transform_vertices(s, face.view_projection, 16, 16);
    raster::TransformedVertices drawn = raster::transform_vertices(s, face.view_projection, 16, 16, 1);
    std::size_t room = s.meshes[0].positions.size();
    REQUIRE(drawn.clip.size() == room);
    CHECK(all.clip.size() == room + s.meshes[1].positions.size());
    CHECK(drawn.mesh_base == std::vector<std::uint32_t>{0, std::uint32_t(room)});
    // the room's slots are the same bits either way
    CHECK(std::memcmp(drawn.clip.data(), all.clip.data(), room * sizeof(glm::vec4)) == 0);
    CHECK(std::memcmp(drawn.outcode.data(), all.outcode.data(), room) == 0);
    for (std::size_t i = 0; i < room; ++i)
        if (all.outcode[i] == 0) CHECK(std::memcmp(&drawn.window[i], &all.window[i], sizeof(raster::WindowVertex)) == 0);
    // and the face's pass is the same as before: its counts submit the room's triangles alone
    raster::PassCounts counts;
    raster::render_view(s, face, s.raster, {}, counts, {}, false);
    CHECK(counts.assembly.submitted == s.meshes[0].indices.size() / 3);
}

TEST_CASE("reflection map: faces that hide the scene's only mirror are the same without a mirror evaluator",
          "[reflection_map]") {
    // render_reflection_maps drops the mirror radiance evaluator of a probe's faces when its mirror is the scene's
    // only one (fig15_8's sphere, object 1): it could find no fragment to shade. Rendered with and without it,
    // every face's texels and counts agree bit for bit, with and without an environment behind them.
    bool environment = GENERATE(false, true);
    Scene s = load_scene(std::string(RT_SOURCE_DIR) + "/scenes/fig15_8_moved_cube.json", {});
    REQUIRE(raster::mirror_objects(s) == std::vector<int>{1});
    if (environment) {
        std::array<Image, 6> faces;
        for (int f = 0; f < 6; ++f) faces[std::size_t(f)] = Image(4, 4, glm::vec4(0.5f, 0.1f * float(f), 1.0f, 1.0f));
        s.environment.cube = cube_from_faces("faces", std::move(faces));
    }
    const int n = 40;
    const glm::vec3 probe{0.0f, 1.0f, 0.0f};
    raster::EffectEvaluators with, without;
    with.radiance = raster::environment_mirror_evaluator(s, probe, Evaluator::approx);
    std::uint64_t shaded = 0;
    for (int f = 0; f < 6; ++f) {
        INFO("face " << f << (environment ? " with" : " without") << " environment");
        raster::View view = raster::cube_face_view(probe, f, n, 0.01f, 30.0f, 1);
        raster::PassCounts counts_with, counts_without;
        std::vector<glm::vec4> a = face_as_stored(s, view, with, counts_with);
        std::vector<glm::vec4> b = face_as_stored(s, view, without, counts_without);
        CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec4)) == 0);
        CHECK(same_counts(counts_with, counts_without));
        shaded += counts_with.fragments_shaded;
    }
    CHECK(shaded > 6u * n);  // the faces see the ground and the cube
}

TEST_CASE("reflection map: a repeated render writes its faces into the previous render's memory, same texels",
          "[reflection_map][reuse]") {
    // Coloured boxes around the mirror and a light, so that every face has texels of its own.
    auto scene = [](int cube_size) {
        Scene s = room_scene(cube_size);
        const glm::vec3 off[3] = {{3, 1, -1.5f}, {-1, -3, 1.4f}, {1.2f, 0.9f, 3}};
        for (glm::vec3 o : off) add_object(s, box_at(o, glm::vec3(0.6f)), flat_material(s, {1, 0.2f, 0}));
        Light light;
        light.position = {1.0f, 2.0f, 1.5f};
        s.lights.push_back(light);
        return s;
    };
    const char* map = "reflection_map_1_object_1";
    Scene s = scene(16);
    RenderResult fresh = render_raster(s, plan_effects(s));
    REQUIRE(fresh.spare_targets.size() == 6);  // the six faces' memory, 16 x 16 texels each
    for (const std::vector<glm::vec4>& block : fresh.spare_targets) CHECK(block.size() == 16u * 16u);

    SECTION("the same size: the same blocks, whatever they held, give the same texels") {
        RenderResult previous = render_raster(s, plan_effects(s));
        std::vector<const glm::vec4*> blocks;
        for (std::vector<glm::vec4>& block : previous.spare_targets) {
            blocks.push_back(block.data());
            std::fill(block.begin(), block.end(), glm::vec4(NAN));  // stale contents must not show
        }
        const glm::vec4* side = previous.side_images.at(map).rgba.data();
        std::fill(previous.side_images.at(map).rgba.begin(), previous.side_images.at(map).rgba.end(), glm::vec4(NAN));
        RenderResult again = render_raster(s, plan_effects(s), std::move(previous));
        CHECK(again.side_images.at(map).rgba.data() == side);  // the side image in the previous one's memory
        CHECK(bitwise_equal(again.side_images.at(map), fresh.side_images.at(map)));
        CHECK(bitwise_equal(again.image, fresh.image));
        REQUIRE(again.spare_targets.size() == 6);
        for (const std::vector<glm::vec4>& block : again.spare_targets)  // each block reused, none new
            CHECK(std::count(blocks.begin(), blocks.end(), block.data()) == 1);
    }
    SECTION("another cube size, fewer or more blocks than faces: the texels of a first render") {
        int size = GENERATE(8, 24);
        std::size_t blocks = GENERATE(std::size_t(2), std::size_t(6), std::size_t(9));
        Scene other = scene(size);
        RenderResult first = render_raster(other, plan_effects(other));
        RenderResult previous = render_raster(s, plan_effects(s));
        previous.spare_targets.resize(blocks, std::vector<glm::vec4>(7, glm::vec4(NAN)));
        RenderResult again = render_raster(other, plan_effects(other), std::move(previous));
        INFO("cube size " << size << ", " << blocks << " spare blocks");
        CHECK(bitwise_equal(again.side_images.at(map), first.side_images.at(map)));
        CHECK(bitwise_equal(again.image, first.image));
        REQUIRE(again.spare_targets.size() == 6);
        for (const std::vector<glm::vec4>& block : again.spare_targets) CHECK(block.size() == std::size_t(size * size));
    }
    SECTION("no reflection pass: nothing kept") {
        Scene plain = scene(16);
        plain.materials[1].mirror = false;
        CHECK(render_raster(plain, plan_effects(plain), std::move(fresh)).spare_targets.empty());
    }
}
