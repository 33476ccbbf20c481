// The sizes a scene asks of the GL, against the context's limits (gl/context.h GlInfo), checked before anything
// is uploaded or drawn: a texture's width and height against GL_MAX_TEXTURE_SIZE, the environment's and a
// reflection map's (15.5.1) faces and a point light's shadow cube (15.5.2) against GL_MAX_CUBE_MAP_TEXTURE_SIZE,
// another shadow map against GL_MAX_TEXTURE_SIZE, the camera's image against GL_MAX_RENDERBUFFER_SIZE. Only
// what `plan` calls for is checked (no shadow map is made without the shadow effect).
#pragma once

#include "gl/context.h"

#include "core/effect_plan.h"
#include "core/scene.h"

namespace rt::gl {

// Throws InputError naming the scene key of the first size beyond `info`'s limits (e.g. "textures.0",
// "environment", "lights.1.shadow.map_size", "reflection.cube_size", "camera.width"), with the size and the limit.
void check_limits(const Scene& scene, const EffectPlan& plan, const GlInfo& info);

} // namespace rt::gl
