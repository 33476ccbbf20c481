#include "app/gl_renderer.h"

namespace rt {

void add_gl_device_option(CLI::App& cmd, std::string& device) {
    cmd.add_option("--gl-device", device, "EGL device of the gl renderer: auto (surfaceless Mesa, else device 0) or an index")
        ->capture_default_str();
}

nlohmann::json gl_context_json(const std::string& device) {
    const gl::GlInfo& info = gl_info(device);
    return {{"GL_RENDERER", info.renderer}, {"GL_VERSION", info.version}, {"device", info.device}};
}

} // namespace rt
