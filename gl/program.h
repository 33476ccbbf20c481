// GLSL programs: compile and link, with uniform setters by name. A compile or link error is a bug of ours
// (the shaders ship with the binary): it throws std::logic_error with the info log (exit 5 in the app).
#pragma once

#include "gl/gl_api.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <string>

namespace rt::gl {

// Compiles and links a vertex and a fragment shader; `name` labels the error message.
GLuint link_program(const std::string& name, const std::string& vertex, const std::string& fragment);

// Uniform setters on the current program; names the program does not use are ignored (GL's -1 location).
void set(GLuint program, const char* name, int v);
void set(GLuint program, const char* name, float v);
void set(GLuint program, const char* name, glm::vec3 v);
void set(GLuint program, const char* name, glm::vec4 v);
void set(GLuint program, const char* name, const glm::mat3& m);
void set(GLuint program, const char* name, const glm::mat4& m);

} // namespace rt::gl
