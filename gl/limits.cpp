#include "gl/limits.h"

#include "core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace rt::gl {

namespace {

void check(int size, int limit, const std::string& key, const std::string& what, const char* limit_name,
           const char* unit = "texels") {
    if (size > limit)
        throw InputError("", key, fmt::format("{} is {} {}, more than this GL's {} of {}", what, size, unit,
                                              limit_name, limit));
}

void check_textures(const Scene& scene, const GlInfo& info) {
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        const Texture& t = scene.textures[i];
        int size = t.levels.empty() ? 0 : std::max(t.levels[0].width, t.levels[0].height);
        check(size, info.max_texture_size, fmt::format("textures.{}", i), "texture '" + t.name + "'",
              "GL_MAX_TEXTURE_SIZE");
    }
}

void check_shadow_maps(const Scene& scene, const EffectPlan& plan, const GlInfo& info) {
    for (std::size_t i = 0; plan.shadow && i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        if (!l.cast_shadows) continue;
        std::string key = fmt::format("lights.{}.shadow.map_size", i);
        if (l.type == LightType::point)
            check(l.shadow.map_size, info.max_cube_map_size, key, "the shadow cube map",
                  "GL_MAX_CUBE_MAP_TEXTURE_SIZE");
        else
            check(l.shadow.map_size, info.max_texture_size, key, "the shadow map", "GL_MAX_TEXTURE_SIZE");
    }
}

void check_camera(const Camera& c, const GlInfo& info) {
    check(c.width, info.max_renderbuffer_size, "camera.width", "the image's width", "GL_MAX_RENDERBUFFER_SIZE",
          "pixels");
    check(c.height, info.max_renderbuffer_size, "camera.height", "the image's height", "GL_MAX_RENDERBUFFER_SIZE",
          "pixels");
}

} // namespace

void check_limits(const Scene& scene, const EffectPlan& plan, const GlInfo& info) {
    check_textures(scene, info);
    if (scene.environment.present())
        check(scene.environment.cube.size, info.max_cube_map_size, "environment", "the environment cube map",
              "GL_MAX_CUBE_MAP_TEXTURE_SIZE");
    check_shadow_maps(scene, plan, info);
    if (plan.reflection)
        check(scene.reflection.cube_size, info.max_cube_map_size, "reflection.cube_size", "the reflection map",
              "GL_MAX_CUBE_MAP_TEXTURE_SIZE");
    check_camera(scene.camera, info);
}

} // namespace rt::gl
