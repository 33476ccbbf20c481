// The gl renderer (gl/gl.h) in the command: the --gl-device flag, and what reports record of the context.
#pragma once

#include "gl/gl.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// Adds --gl-device N|auto (gl/context.h) to a subcommand.
void add_gl_device_option(CLI::App& cmd, std::string& device);

// {"GL_RENDERER", "GL_VERSION", "device"} of the context `device` runs on (made if need be).
nlohmann::json gl_context_json(const std::string& device);

} // namespace rt
