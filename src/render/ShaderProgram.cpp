#include "render/ShaderProgram.h"

#include "core/Translate.h"
#include "render/EmbeddedShaders.h"

#include <atomic>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>

namespace lightlab::render {
namespace {

// One set of sources for both targets: GLSL 3.30 natively, GLSL ES 3.00 in the browser (WebGL 2),
// where every float and int is asked for at full precision (what the native pictures have).
#ifdef __EMSCRIPTEN__
constexpr const char* GLSL_VERSION = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
#else
constexpr const char* GLSL_VERSION = "#version 330 core\n";
#endif

std::atomic<std::size_t> gUniformLookups{0};

std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    isProgram ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    isProgram ? glGetProgramInfoLog(object, length, nullptr, log.data())
              : glGetShaderInfoLog(object, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

Shader compile(GLenum type, std::initializer_list<std::string_view> files, std::span<const std::string_view> defines,
               std::string_view generated) {
    // Source string 0 is the version line and the defines; file k (from 1) follows "#line 1 k",
    // so a message "k:LINE(COL)" from the driver means line LINE of file k.
    std::vector<std::string> pieces{GLSL_VERSION};
    for (std::string_view define : defines) {
        pieces[0] += "#define ";
        pieces[0] += define;
        pieces[0] += define.find(' ') == std::string_view::npos ? " 1\n" : "\n";
    }
    std::string legend;
    int number = 1;
    for (std::string_view file : files) {
        const char* source = embeddedShader(file);
        if (!source) throw std::runtime_error(core::fill(core::tr("no embedded shader named %s"), {file}));
        pieces.push_back("#line 1 " + std::to_string(number) + "\n" + source + "\n");
        // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on " " + std::string.
        legend.append(" ").append(std::to_string(number++)).append(" = ").append(file).append(";");
    }
    if (!generated.empty()) {
        pieces.push_back("#line 1 " + std::to_string(number) + "\n" + std::string(generated) + "\n");
        legend.append(" ").append(std::to_string(number)).append(" = generated;");
    }
    std::vector<const char*> pointers;
    for (const std::string& piece : pieces) pointers.push_back(piece.c_str());

    Shader shader(glCreateShader(type));
    glShaderSource(shader.id(), GLsizei(pointers.size()), pointers.data(), nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE)
        throw std::runtime_error(core::fill(core::tr("GLSL compile error (source numbers:%s)\n%s"), {legend, infoLog(shader.id(), false)}));
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(std::initializer_list<std::string_view> vertexFiles,
                             std::initializer_list<std::string_view> fragmentFiles,
                             std::span<const std::string_view> uniforms,
                             std::span<const std::string_view> defines, std::string_view generatedFragment) {
    const Shader vertex = compile(GL_VERTEX_SHADER, vertexFiles, defines, {});
    const Shader fragment = compile(GL_FRAGMENT_SHADER, fragmentFiles, defines, generatedFragment);
    glAttachShader(mProgram.id(), vertex.id());
    glAttachShader(mProgram.id(), fragment.id());
    glLinkProgram(mProgram.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(mProgram.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) throw std::runtime_error(core::fill(core::tr("GLSL link error\n%s"), {infoLog(mProgram.id(), true)}));
    glDetachShader(mProgram.id(), vertex.id());
    glDetachShader(mProgram.id(), fragment.id());
    for (std::string_view name : uniforms) {
        const std::string key(name);
        mLocations.emplace_back(key, glGetUniformLocation(mProgram.id(), key.c_str()));
        ++gUniformLookups;
    }
}

std::size_t ShaderProgram::uniformLookups() { return gUniformLookups.load(); }

GLint ShaderProgram::location(std::string_view name) const {
    for (const auto& [key, location] : mLocations)
        if (key == name) return location;
    throw std::logic_error(core::fill(core::tr("uniform %s was not declared to ShaderProgram"), {name}));
}

void ShaderProgram::set(std::string_view name, int value) const { glUniform1i(location(name), value); }
void ShaderProgram::set(std::string_view name, float value) const { glUniform1f(location(name), value); }
void ShaderProgram::set(std::string_view name, const glm::vec3& value) const {
    glUniform3fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(std::string_view name, const glm::mat3& value) const {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::set(std::string_view name, const glm::mat4& value) const {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}

void ShaderProgram::setAt(std::size_t uniform, int value) const { glUniform1i(mLocations.at(uniform).second, value); }
void ShaderProgram::setAt(std::size_t uniform, float value) const { glUniform1f(mLocations.at(uniform).second, value); }
void ShaderProgram::setAt(std::size_t uniform, const glm::vec2& value) const {
    glUniform2fv(mLocations.at(uniform).second, 1, glm::value_ptr(value));
}
void ShaderProgram::setAt(std::size_t uniform, const glm::vec3& value) const {
    glUniform3fv(mLocations.at(uniform).second, 1, glm::value_ptr(value));
}
void ShaderProgram::setAt(std::size_t uniform, const glm::vec4& value) const {
    glUniform4fv(mLocations.at(uniform).second, 1, glm::value_ptr(value));
}
void ShaderProgram::setAt(std::size_t uniform, const glm::mat3& value) const {
    glUniformMatrix3fv(mLocations.at(uniform).second, 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::setAt(std::size_t uniform, const glm::mat4& value) const {
    glUniformMatrix4fv(mLocations.at(uniform).second, 1, GL_FALSE, glm::value_ptr(value));
}
}  // namespace lightlab::render
