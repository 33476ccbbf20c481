// The OpenGL context of the gl renderer: EGL without a window (EGL_PLATFORM_SURFACELESS_MESA, or an EGL device
// chosen by index), an OpenGL 3.3 core context made current on this thread. Mesa's llvmpipe is what a machine
// without a GPU gets. One context per process and device, made on first use and kept (GL state is per thread:
// call from one thread).
#pragma once

#include <string>

namespace rt::gl {

// What the context runs on, for reports.
struct GlInfo {
    std::string device;    // "surfaceless" or "device N"
    std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;   // GL_VERSION
    int max_texture_size = 0;       // GL_MAX_TEXTURE_SIZE, texels
    int max_cube_map_size = 0;      // GL_MAX_CUBE_MAP_TEXTURE_SIZE, texels
    int max_renderbuffer_size = 0;  // GL_MAX_RENDERBUFFER_SIZE, pixels
};

// Makes (or reuses) the context for `device` ("auto": the surfaceless platform, else the first EGL device;
// "N": EGL device N of eglQueryDevicesEXT) current. Throws InputError (key "--gl-device") with the EGL error
// when no display or no 3.3 core context can be made.
const GlInfo& make_current(const std::string& device);

} // namespace rt::gl
