#pragma once
// A linked GLSL 330 core program built from embedded files, with its uniform locations looked up
// once at construction (the sheet looked them up every frame: its error 4).
#include "render/GlObject.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::render {

class ShaderProgram {
public:
    // Each stage is a list of embedded files joined in order after "#version 330 core" and a
    // "#define NAME 1" for each "NAME" of `defines` ("#define NAME VALUE" for a "NAME VALUE"); `generatedFragment`, when given, follows the
    // fragment files as one more piece. A "#line 1 N" before piece N makes the driver's messages
    // point into it. Throws std::runtime_error naming the pieces, with the info log, when
    // compiling or linking fails. `uniforms` are the names to look up (a name the driver
    // optimised away gets location -1, which glUniform ignores).
    ShaderProgram(std::initializer_list<std::string_view> vertexFiles,
                  std::initializer_list<std::string_view> fragmentFiles,
                  std::span<const std::string_view> uniforms,
                  std::span<const std::string_view> defines = {}, std::string_view generatedFragment = {});

    GLuint id() const { return mProgram.id(); }
    void use() const { glUseProgram(mProgram.id()); }

    // Setters by name use the locations looked up at construction; an unknown name throws.
    void set(std::string_view name, int value) const;
    void set(std::string_view name, float value) const;
    void set(std::string_view name, const glm::vec3& value) const;
    void set(std::string_view name, const glm::mat3& value) const;
    void set(std::string_view name, const glm::mat4& value) const;

    // Setters by position in the `uniforms` list given at construction: no name to search for,
    // for the many uniforms set every frame (the lights).
    void setAt(std::size_t uniform, int value) const;
    void setAt(std::size_t uniform, float value) const;
    void setAt(std::size_t uniform, const glm::vec2& value) const;
    void setAt(std::size_t uniform, const glm::vec3& value) const;
    void setAt(std::size_t uniform, const glm::vec4& value) const;
    void setAt(std::size_t uniform, const glm::mat3& value) const;
    void setAt(std::size_t uniform, const glm::mat4& value) const;

    // How many glGetUniformLocation calls this program has made (all of them at construction).
    static std::size_t uniformLookups();

private:
    GLint location(std::string_view name) const;

    Program mProgram;
    std::vector<std::pair<std::string, GLint>> mLocations;
};

}  // namespace lightlab::render
