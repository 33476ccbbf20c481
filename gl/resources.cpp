#include "gl/resources.h"



#include <cstring>

namespace rt::gl {

namespace {

GLuint upload_texture(const Texture& tex) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (std::size_t level = 0; level < tex.levels.size(); ++level) {
        const MipLevel& m = tex.levels[level];
        glTexImage2D(GL_TEXTURE_2D, GLint(level), GL_RGBA32F, m.width, m.height, 0, GL_RGBA, GL_FLOAT, m.texels.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(tex.levels.size()) - 1);
    return name;
}

GLenum gl_wrap(Wrap w) {
    switch (w) {
    case Wrap::repeat: return GL_REPEAT;
    case Wrap::clamp: return GL_CLAMP_TO_EDGE;
    case Wrap::mirror: break;
    }
    return GL_MIRRORED_REPEAT;
}

GLenum min_filter(Filter f) {
    return f == Filter::nearest ? GL_NEAREST : f == Filter::bilinear ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR;
}

// A sampler object for a material's filter and wrap: nearest and bilinear read level 0 (texture.h).
GLuint make_sampler(const Sampler& s) {
    GLuint name = 0;
    glGenSamplers(1, &name);
    glSamplerParameteri(name, GL_TEXTURE_MIN_FILTER, GLint(min_filter(s.filter)));
    glSamplerParameteri(name, GL_TEXTURE_MAG_FILTER, s.filter == Filter::nearest ? GL_NEAREST : GL_LINEAR);
    glSamplerParameteri(name, GL_TEXTURE_WRAP_S, GLint(gl_wrap(s.wrap_u)));
    glSamplerParameteri(name, GL_TEXTURE_WRAP_T, GLint(gl_wrap(s.wrap_v)));
    return name;
}

void cube_parameters(GLenum min, GLenum mag) {
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GLint(min));
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GLint(mag));
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
}

GLuint upload_cube(const CubeMap& cube, Filter filter) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    std::size_t levels = cube.faces[0].levels.size();
    for (int f = 0; f < 6; ++f)
        for (std::size_t level = 0; level < levels; ++level) {
            const MipLevel& m = cube.faces[std::size_t(f)].levels[level];
            glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), GLint(level), GL_RGBA32F, m.width, m.height, 0,
                         GL_RGBA, GL_FLOAT, m.texels.data());
        }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(levels) - 1);
    cube_parameters(min_filter(filter), filter == Filter::nearest ? GL_NEAREST : GL_LINEAR);
    return name;
}

// Interleaved position, normal, uv, tangent; absent attributes are zero (the shader is told uHasNormals).
std::vector<float> interleave(const Mesh& mesh) {
    std::vector<float> v(mesh.positions.size() * 12, 0.0f);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        float* o = &v[i * 12];
        std::memcpy(o, &mesh.positions[i], 12);
        if (!mesh.normals.empty()) std::memcpy(o + 3, &mesh.normals[i], 12);
        if (!mesh.uvs.empty()) std::memcpy(o + 6, &mesh.uvs[i], 8);
        if (!mesh.tangents.empty()) std::memcpy(o + 8, &mesh.tangents[i], 16);
    }
    return v;
}

GpuMesh upload_mesh(const Mesh& mesh, int index) {
    GpuMesh g{index};
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    std::vector<float> v = interleave(mesh);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    const int sizes[4] = {3, 3, 2, 4}, offsets[4] = {0, 3, 6, 8};
    for (GLuint a = 0; a < 4; ++a) {
        glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, 48, reinterpret_cast<void*>(std::size_t(offsets[a]) * 4));
        glEnableVertexAttribArray(a);
    }
    glGenBuffers(1, &g.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(), GL_STATIC_DRAW);
    g.index_count = GLsizei(mesh.indices.size());
    glBindVertexArray(0);
    return g;
}

void upload_textures(const Scene& scene, GpuScene& gpu) {
    for (const Texture& t : scene.textures) gpu.textures.push_back(t.levels.empty() ? 0 : upload_texture(t));
}

} // namespace

GpuScene upload_scene(const Scene& scene) {
    GpuScene gpu;
    upload_textures(scene, gpu);
    if (scene.environment.present()) gpu.environment = upload_cube(scene.environment.cube, scene.environment.filter);
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& m = scene.meshes[i];
        if (!m.indices.empty()) gpu.meshes.push_back(upload_mesh(m, int(i)));
    }
    for (const Material& m : scene.materials) {
        gpu.diffuse_samplers.push_back(make_sampler(m.sampler));
        gpu.normal_samplers.push_back(make_sampler(m.normal_sampler));
    }
    gpu.projector_sampler = make_sampler({Filter::bilinear, Wrap::clamp, Wrap::clamp});
    return gpu;
}

void release(GpuScene& gpu) {
    for (GLuint t : gpu.textures) glDeleteTextures(1, &t);
    glDeleteTextures(1, &gpu.environment);
    for (GpuMesh& m : gpu.meshes) {
        glDeleteVertexArrays(1, &m.vao);
        glDeleteBuffers(1, &m.vbo);
        glDeleteBuffers(1, &m.ebo);
    }
    glDeleteSamplers(GLsizei(gpu.diffuse_samplers.size()), gpu.diffuse_samplers.data());
    glDeleteSamplers(GLsizei(gpu.normal_samplers.size()), gpu.normal_samplers.data());
    glDeleteSamplers(1, &gpu.projector_sampler);
    gpu = {};
}

GLuint make_colour_cube(int size) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    for (int f = 0; f < 6; ++f)
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA32F, size, size, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, 0);
    cube_parameters(GL_LINEAR, GL_LINEAR);
    return name;
}

GLuint make_shadow_texture(int size, bool cube, bool linear) {
    GLenum target = cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(target, name);
    for (int f = 0; f < (cube ? 6 : 1); ++f)
        glTexImage2D(cube ? GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f) : GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size,
                     size, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    GLint filter = linear ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filter);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTexParameteri(target, wrap, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    return name;
}

Target make_main_target(int width, int height, int targets) {
    Target t{};
    t.width = width, t.height = height, t.targets = targets;
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glGenRenderbuffers(targets, t.colour);
    for (int i = 0; i < targets; ++i) {
        glBindRenderbuffer(GL_RENDERBUFFER, t.colour[i]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_RENDERBUFFER, t.colour[i]);
    }
    glGenRenderbuffers(1, &t.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(targets, buffers);
    return t;
}

Target make_face_target(int size) {
    Target t{};
    t.width = t.height = size;
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glGenRenderbuffers(1, &t.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, size, size);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE};
    glDrawBuffers(3, buffers);
    return t;
}

Target make_depth_target() {
    Target t{};
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    return t;
}

void release(Target& t) {
    glDeleteFramebuffers(1, &t.fbo);
    glDeleteRenderbuffers(3, t.colour);
    glDeleteRenderbuffers(1, &t.depth);
    t = {};
}

namespace {

// Attachment `i` as rows top to bottom (GL reads bottom up).
std::vector<glm::vec4> read_flipped(const Target& t, int i) {
    std::vector<glm::vec4> gl_rows(std::size_t(t.width) * std::size_t(t.height)), rows(gl_rows.size());
    glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + i));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_FLOAT, gl_rows.data());
    std::size_t w = std::size_t(t.width);
    for (int y = 0; y < t.height; ++y)
        std::memcpy(&rows[std::size_t(y) * w], &gl_rows[std::size_t(t.height - 1 - y) * w], w * sizeof(glm::vec4));
    return rows;
}

} // namespace

Image read_back(const Target& t) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
    Image image(t.width, t.height);
    image.rgba = read_flipped(t, 0);
    if (t.targets < 3) return image;
    std::vector<glm::vec4> aux = read_flipped(t, 1), normal = read_flipped(t, 2);
    float* depth = image.add_aov("depth", {"Z"}).data.data();
    float* n = image.add_aov("normal", {"X", "Y", "Z"}).data.data();
    float* id = image.add_aov("object_id", {"id"}).data.data();
    float* uv = image.add_aov("uv", {"U", "V"}).data.data();
    for (std::size_t i = 0; i < aux.size(); ++i) {
        depth[i] = aux[i].x, id[i] = aux[i].y, uv[2 * i] = aux[i].z, uv[2 * i + 1] = aux[i].w;
        for (int c = 0; c < 3; ++c) n[3 * i + std::size_t(c)] = normal[i][c];
    }
    return image;
}

} // namespace rt::gl
