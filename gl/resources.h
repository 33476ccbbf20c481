// What the gl renderer uploads: the scene's textures with our own decoded linear texels and mip chains
// (core/texture.h), the environment cube map (core/cubemap.h), one vertex array per mesh the raster sees, the
// materials' samplers, and the render targets of the passes. Texel rows go up top row first, so GL's t = 0 is
// our v = 0 and a lookup at our uv reads our texel. The sizes are checked against the context's limits first
// (gl/limits.h).
#pragma once

#include "gl/context.h"
#include "gl/gl_api.h"

#include "core/image.h"
#include "core/scene.h"

#include <vector>

namespace rt::gl {

struct GpuMesh {
    int mesh = -1;  // index into Scene::meshes
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei index_count = 0;
};

struct GpuScene {
    std::vector<GLuint> textures;           // per Scene::textures, RGBA32F with the mip chain
    GLuint environment = 0;                 // cube map, 0 without an environment
    std::vector<GpuMesh> meshes;            // every mesh with triangles (the raster's geometry, core/height_field.h)
    std::vector<GLuint> diffuse_samplers;   // per material
    std::vector<GLuint> normal_samplers;    // per material
    GLuint projector_sampler = 0;           // bilinear at level 0, clamp to edge (core/projector.h)
};

GpuScene upload_scene(const Scene& scene);
void release(GpuScene& gpu);

// An RGBA32F cube map of `size` texels per face without mips, bilinear, for 15.5.1's reflection maps.
GLuint make_colour_cube(int size);
// A depth texture with hardware comparison (GL_LEQUAL) for 15.5.2: 2D, or a cube for point lights.
GLuint make_shadow_texture(int size, bool cube, bool linear);

// A framebuffer of `width` x `height` with `targets` RGBA32F colour targets (1: colour; 3: colour, aux, normal)
// and a depth buffer, or (for cube faces and depth passes) whatever is attached later.
struct Target {
    GLuint fbo = 0;
    GLuint colour[3] = {0, 0, 0};
    int targets = 0;
    GLuint depth = 0;
    int width = 0, height = 0;
};
Target make_main_target(int width, int height, int targets);
Target make_face_target(int size);   // depth renderbuffer only; the cube face is attached per pass
Target make_depth_target();          // nothing attached; the shadow texture is attached per pass
void release(Target& t);

// The main target read back into our Image: colour with alpha, and with three targets the AOVs depth, normal,
// object_id, uv. GL's rows run bottom up; they are flipped here, so row 0 is the top row.
Image read_back(const Target& t);

} // namespace rt::gl
