// The scene format's `reflection` section (15.5.1): defaults, --set, and bad values naming their key.
#include "core/error.h"
#include "core/scene_load.h"
#include "tests/core/temp_dir.h"

#include <catch2/catch.hpp>

using Catch::Contains;
using rt::test::TempDir;

namespace {

rt::Scene load_with(const TempDir& dir, const std::vector<std::string>& sets) {
    std::vector<rt::Override> overrides;
    for (const std::string& s : sets) overrides.push_back(rt::parse_override(s));
    return rt::load_scene(dir.write("scene.json", "{}"), overrides);
}

std::string error_of(const TempDir& dir, const std::vector<std::string>& sets) {
    try {
        load_with(dir, sets);
    } catch (const rt::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("reflection parameters: defaults and overrides", "[scene][reflection]") {
    TempDir dir;
    rt::Scene s = load_with(dir, {});
    CHECK(s.reflection.cube_size == 256);
    CHECK(s.reflection.near == Approx(0.01f));
    CHECK_FALSE(s.reflection.has_probe);
    CHECK_FALSE(s.reflection.has_proxy);
    CHECK(s.reflection.mode == rt::ReflectionMode::single_viewpoint);
    CHECK(s.resolved["reflection"]["probe"].is_null());

    s = load_with(dir, {"reflection.cube_size=1", "reflection.near=0.5", "reflection.probe=[1,2,3]",
                        "reflection.mode=box_projected", "reflection.proxy_min=[-1,0,-1]",
                        "reflection.proxy_max=[1,5,1]"});
    CHECK(s.reflection.cube_size == 1);
    CHECK(s.reflection.near == Approx(0.5f));
    CHECK(s.reflection.has_probe);
    CHECK(s.reflection.probe == glm::vec3(1, 2, 3));
    CHECK(s.reflection.mode == rt::ReflectionMode::box_projected);
    CHECK(s.reflection.has_proxy);
    CHECK(s.reflection.proxy_min == glm::vec3(-1, 0, -1));
    CHECK(s.reflection.proxy_max == glm::vec3(1, 5, 1));
}

TEST_CASE("reflection parameters: bad values name their key", "[scene][reflection][errors]") {
    TempDir dir;
    CHECK_THAT(error_of(dir, {"reflection.cube_size=0"}), Contains("reflection.cube_size") && Contains("[1, 4096]"));
    CHECK_THAT(error_of(dir, {"reflection.cube_size=2.5"}), Contains("reflection.cube_size"));
    CHECK_THAT(error_of(dir, {"reflection.near=0"}), Contains("reflection.near"));
    CHECK_THAT(error_of(dir, {"reflection.mode=parallax"}), Contains("reflection.mode") && Contains("box_projected"));
    CHECK_THAT(error_of(dir, {"reflection.probe=[1,2]"}), Contains("reflection.probe"));
    CHECK_THAT(error_of(dir, {"reflection.proxy_min=[0,0,0]"}), Contains("reflection.proxy_max") && Contains("together"));
    CHECK_THAT(error_of(dir, {"reflection.proxy_min=[0,0,0]", "reflection.proxy_max=[1,0,1]"}),
               Contains("reflection.proxy_max.1"));
    CHECK_THAT(error_of(dir, {"reflection.size=3"}), Contains("reflection.size") && Contains("cube_size"));
}
