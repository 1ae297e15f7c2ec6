#pragma once
// The GL objects alive in the current context, for the tests that a run of frames leaks none.
#include <algorithm>
#include <epoxy/gl.h>

namespace lightlab::test {

// Every live GL name of every kind. Names are handed out upwards (a new mesh each frame takes new
// ones), so the count goes up to the next name each kind would hand out now.
inline int liveGlObjects() {
    GLuint buffer = 0, texture = 0, array = 0, framebuffer = 0, renderbuffer = 0;
    glGenBuffers(1, &buffer);
    glGenTextures(1, &texture);
    glGenVertexArrays(1, &array);
    glGenFramebuffers(1, &framebuffer);
    glGenRenderbuffers(1, &renderbuffer);
    const GLuint program = glCreateProgram(), shader = glCreateShader(GL_VERTEX_SHADER);
    const GLuint upper = std::max({buffer, texture, array, framebuffer, renderbuffer, program, shader}) + 16;
    glDeleteBuffers(1, &buffer);
    glDeleteTextures(1, &texture);
    glDeleteVertexArrays(1, &array);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &renderbuffer);
    glDeleteProgram(program);
    glDeleteShader(shader);
    int live = 0;
    for (GLuint n = 1; n < upper; ++n)
        live += glIsBuffer(n) + glIsTexture(n) + glIsVertexArray(n) + glIsProgram(n) + glIsShader(n) +
                glIsFramebuffer(n) + glIsRenderbuffer(n);
    return live;
}

}  // namespace lightlab::test
