// gl/limits.h against a made-up context whose limits are small (a real driver's, 16384 on llvmpipe, are beyond
// what a test can allocate, or for the camera beyond what a scene may ask): each size just above its limit
// throws InputError naming its key, each size at its limit passes. No GL context is needed.
#include "gl/limits.h"

#include "core/error.h"

#include <catch2/catch.hpp>

#include <string>

using namespace rt;

namespace {

gl::GlInfo small_gl() {
    gl::GlInfo info;
    info.max_texture_size = 32;
    info.max_cube_map_size = 16;
    info.max_renderbuffer_size = 50;
    return info;
}

// A scene with everything at the made-up limits: a 50 x 50 camera.
Scene at_limits() {
    Scene s;
    s.camera.width = s.camera.height = 50;
    return s;
}

// The key of the InputError that check_limits throws, "" when it passes.
std::string failing_key(const Scene& scene, const EffectPlan& plan) {
    try {
        gl::check_limits(scene, plan, small_gl());
    } catch (const InputError& e) {
        return e.key_path;
    }
    return "";
}

Light light(LightType type, int map_size) {
    Light l;
    l.type = type;
    l.cast_shadows = true;
    l.shadow.map_size = map_size;
    return l;
}

} // namespace

TEST_CASE("gl limits: the camera's width and height against GL_MAX_RENDERBUFFER_SIZE", "[gl][limits]") {
    Scene s = at_limits();
    CHECK(failing_key(s, {}).empty());
    s.camera.width = 51;
    CHECK(failing_key(s, {}) == "camera.width");
    s.camera.width = 50, s.camera.height = 51;
    CHECK(failing_key(s, {}) == "camera.height");
}

TEST_CASE("gl limits: the environment's faces against GL_MAX_CUBE_MAP_TEXTURE_SIZE", "[gl][limits]") {
    Scene s = at_limits();
    s.environment.cube.size = 16;
    CHECK(failing_key(s, {}).empty());
    s.environment.cube.size = 17;  // within GL_MAX_TEXTURE_SIZE, beyond the cube limit
    CHECK(failing_key(s, {}) == "environment");
}

TEST_CASE("gl limits: a texture's width or height against GL_MAX_TEXTURE_SIZE, named", "[gl][limits]") {
    Scene s = at_limits();
    s.textures.push_back({"small", {MipLevel{32, 32, {}}}});
    s.textures.push_back({"tall", {MipLevel{8, 33, {}}}});
    try {
        gl::check_limits(s, {}, small_gl());
        FAIL("no error for a 33-texel texture");
    } catch (const InputError& e) {
        CHECK(e.key_path == "textures.1");
        CHECK(std::string(e.what()).find("'tall'") != std::string::npos);
        CHECK(std::string(e.what()).find("GL_MAX_TEXTURE_SIZE of 32") != std::string::npos);
    }
}

TEST_CASE("gl limits: shadow maps when the plan has shadows, a point light's cube against the cube limit",
          "[gl][limits]") {
    Scene s = at_limits();
    EffectPlan shadows;
    shadows.shadow = true;
    s.lights = {light(LightType::directional, 32), light(LightType::point, 16)};
    CHECK(failing_key(s, shadows).empty());
    s.lights[1].shadow.map_size = 17;  // a cube face: within the 2D limit, beyond the cube limit
    CHECK(failing_key(s, shadows) == "lights.1.shadow.map_size");
    CHECK(failing_key(s, {}).empty());  // no shadow pass, no shadow map
    s.lights[1].shadow.map_size = 16, s.lights[0].shadow.map_size = 33;
    CHECK(failing_key(s, shadows) == "lights.0.shadow.map_size");
    s.lights[0].cast_shadows = false;
    CHECK(failing_key(s, shadows).empty());
}

TEST_CASE("gl limits: the reflection map when the plan has reflections", "[gl][limits]") {
    Scene s = at_limits();
    EffectPlan mirrors;
    mirrors.reflection = true;
    s.reflection.cube_size = 16;
    CHECK(failing_key(s, mirrors).empty());
    s.reflection.cube_size = 17;
    CHECK(failing_key(s, mirrors) == "reflection.cube_size");
    CHECK(failing_key(s, {}).empty());
}
