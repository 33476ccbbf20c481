#include "gl/program.h"

#include <glm/gtc/type_ptr.hpp>

#include <stdexcept>
#include <vector>

namespace rt::gl {

namespace {

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(length) + 1, '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    return log.data();
}

std::string program_log(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(length) + 1, '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    return log.data();
}

GLuint compile(const std::string& name, GLenum type, const std::string& source) {
    GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::string kind = type == GL_VERTEX_SHADER ? "vertex" : "fragment";
        throw std::logic_error("GLSL " + kind + " shader of '" + name + "' does not compile:\n" + shader_log(shader));
    }
    return shader;
}

} // namespace

GLuint link_program(const std::string& name, const std::string& vertex, const std::string& fragment) {
    GLuint program = glCreateProgram();
    GLuint vs = compile(name, GL_VERTEX_SHADER, vertex), fs = compile(name, GL_FRAGMENT_SHADER, fragment);
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::logic_error("GLSL program '" + name + "' does not link:\n" + program_log(program));
    return program;
}

void set(GLuint p, const char* name, int v) { glUniform1i(glGetUniformLocation(p, name), v); }
void set(GLuint p, const char* name, float v) { glUniform1f(glGetUniformLocation(p, name), v); }
void set(GLuint p, const char* name, glm::vec3 v) { glUniform3fv(glGetUniformLocation(p, name), 1, glm::value_ptr(v)); }
void set(GLuint p, const char* name, glm::vec4 v) { glUniform4fv(glGetUniformLocation(p, name), 1, glm::value_ptr(v)); }
void set(GLuint p, const char* name, const glm::mat3& m) {
    glUniformMatrix3fv(glGetUniformLocation(p, name), 1, GL_FALSE, glm::value_ptr(m));
}
void set(GLuint p, const char* name, const glm::mat4& m) {
    glUniformMatrix4fv(glGetUniformLocation(p, name), 1, GL_FALSE, glm::value_ptr(m));
}

} // namespace rt::gl
