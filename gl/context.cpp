#include "gl/context.h"

#include "gl/gl_api.h"

#include "core/error.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

#include <cstdlib>
#include <map>

namespace rt::gl {

namespace {

[[noreturn]] void fail(const std::string& what) {
    throw InputError("", "--gl-device", fmt::format("{} (EGL error 0x{:x})", what, unsigned(eglGetError())));
}

template <class F> F egl_proc(const char* name) { return reinterpret_cast<F>(eglGetProcAddress(name)); }

// EGL device `index` of eglQueryDevicesEXT, as a platform display.
EGLDisplay device_display(int index) {
    auto query = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!query || !get_display) fail("EGL_EXT_device_enumeration is not available");
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query(16, devices, &count) || index < 0 || index >= count)
        fail(fmt::format("no EGL device {} ({} found)", index, count));
    return get_display(EGL_PLATFORM_DEVICE_EXT, devices[index], nullptr);
}

EGLDisplay surfaceless_display() {
    auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!get_display) fail("eglGetPlatformDisplayEXT is not available");
    return get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

EGLDisplay open_display(const std::string& device, std::string& name) {
    if (device != "auto") {
        char* end = nullptr;
        long index = std::strtol(device.c_str(), &end, 10);
        if (device.empty() || *end != '\0') fail(fmt::format("--gl-device must be auto or a device index, not '{}'", device));
        name = fmt::format("device {}", index);
        return device_display(int(index));
    }
    name = "surfaceless";
    EGLDisplay d = surfaceless_display();
    if (d != EGL_NO_DISPLAY) return d;
    name = "device 0";
    return device_display(0);
}

void create_context(EGLDisplay display) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) fail("eglInitialize failed: no EGL display");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs < 1) fail("no EGL config for OpenGL");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT) fail("no OpenGL 3.3 core context");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) fail("eglMakeCurrent failed");
}

int get_int(GLenum name) {
    GLint v = 0;
    glGetIntegerv(name, &v);
    return v;
}

GlInfo query_info(std::string device) {
    GlInfo info;
    info.device = std::move(device);
    info.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    info.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    info.max_texture_size = get_int(GL_MAX_TEXTURE_SIZE);
    info.max_cube_map_size = get_int(GL_MAX_CUBE_MAP_TEXTURE_SIZE);
    info.max_renderbuffer_size = get_int(GL_MAX_RENDERBUFFER_SIZE);
    if (get_int(GL_MAJOR_VERSION) * 10 + get_int(GL_MINOR_VERSION) < 33)
        throw InputError("", "--gl-device", "OpenGL " + info.version + " is below the 3.3 core the gl renderer needs");
    return info;
}

} // namespace

const GlInfo& make_current(const std::string& device) {
    static std::map<std::string, GlInfo> contexts;  // per device; EGL keeps the contexts alive
    static std::string current;
    auto it = contexts.find(device);
    if (it != contexts.end() && current == device) return it->second;
    RT_CHECK(it == contexts.end() && "one gl device per process");
    std::string name;
    EGLDisplay display = open_display(device, name);
    if (display == EGL_NO_DISPLAY) fail("no EGL display");
    create_context(display);
    current = device;
    return contexts.emplace(device, query_info(name)).first->second;
}

} // namespace rt::gl
