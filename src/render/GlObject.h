#pragma once
// Move-only owners of GL object names (as Magnum's GL::Buffer): copying is deleted, a move takes
// the name and zeroes the source, the destructor deletes a non-zero name. They need a current
// context for their whole life: declare the context owner before any of them.
#include "render/Gl.h"
#include <utility>

namespace lightlab::render {

template <class Traits>
class GlObject {
public:
    GlObject() : mId(Traits::create()) {}
    explicit GlObject(GLuint adopted) : mId(adopted) {}
    ~GlObject() {
        if (mId != 0) Traits::destroy(mId);
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    GlObject(GlObject&& other) noexcept : mId(std::exchange(other.mId, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            if (mId != 0) Traits::destroy(mId);
            mId = std::exchange(other.mId, 0);
        }
        return *this;
    }
    GLuint id() const { return mId; }

private:
    GLuint mId = 0;
};

struct BufferTraits {
    static GLuint create() { GLuint id = 0; glGenBuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static GLuint create() { GLuint id = 0; glGenVertexArrays(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct FramebufferTraits {
    static GLuint create() { GLuint id = 0; glGenFramebuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferTraits {
    static GLuint create() { GLuint id = 0; glGenRenderbuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct TextureTraits {
    static GLuint create() { GLuint id = 0; glGenTextures(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct ProgramTraits {
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct ShaderTraits {
    static GLuint create() { return 0; }  // shaders are adopted: glCreateShader needs a type
    static void destroy(GLuint id) { glDeleteShader(id); }
};

using Buffer = GlObject<BufferTraits>;
using VertexArray = GlObject<VertexArrayTraits>;
using FramebufferObject = GlObject<FramebufferTraits>;
using Renderbuffer = GlObject<RenderbufferTraits>;
using Texture = GlObject<TextureTraits>;
using Program = GlObject<ProgramTraits>;
using Shader = GlObject<ShaderTraits>;

}  // namespace lightlab::render
