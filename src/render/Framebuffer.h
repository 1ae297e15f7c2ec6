#pragma once
// An offscreen RGBA8 colour + 24-bit depth framebuffer (headless rendering and tests), and the
// read-back of whatever framebuffer is bound, as an Image with rows top to bottom. Multisampled
// (--samples), it is drawn with that many samples a pixel and resolved into a plain picture, the
// one every copy and read takes.
#include "core/Image.h"
#include "render/GlObject.h"
#include "render/ShaderProgram.h"

#include <array>
#include <glm/vec4.hpp>
#include <optional>
#include <cstdint>

namespace lightlab::render {

// The rectangle of a multisampled picture that was drawn (pixels from the bottom-left, GL's
// way), and the clear colour everywhere else: a resolve copies only the rectangle.
struct DrawnRegion {
    int x = 0, y = 0, width = 0, height = 0;
    glm::vec4 outside{0.0f};
};

class Framebuffer {
public:
    // Throws std::runtime_error when the driver cannot make it complete. `samples` above what the
    // driver offers (GL_MAX_SAMPLES) become that many: samples() says how many it has.
    Framebuffer(int width, int height, int samples = 1);
    // Binds the framebuffer to draw into (the multisampled one, where there are samples).
    void bind() const;
    // After drawing: averages each pixel's samples into the picture (nothing to do at 1 sample)
    // and binds that picture, to read it or to draw more over it without samples. Given the
    // region the drawing covered, only that is averaged, the rest cleared to its colour (on
    // llvmpipe a resolve costs more than the frame at 1 sample).
    void resolve(const std::optional<DrawnRegion>& drawn = std::nullopt) const;
    // The resolved picture's framebuffer.
    GLuint id() const { return mFramebuffer.id(); }
    int samples() const { return mSamples; }
    // Copies the colour, pixel for pixel, into the bound window's back buffer (same size): the
    // window shows exactly the offscreen pixels, whatever its own format's rounding would be.
    void blitToWindow() const;
    // Copies the colour, pixel for pixel, into the draw framebuffer that was bound, with its
    // left edge at column x (a half of a comparison), and binds that one again.
    void copyInto(int x) const;
    // The colour of pixel (x, y), counted from the top-left corner, as 8-bit RGBA.
    std::array<std::uint8_t, 4> pixel(int x, int y) const;
    int width() const { return mWidth; }
    int height() const { return mHeight; }

private:
    int mWidth, mHeight, mSamples;
    Renderbuffer mColor;
    Renderbuffer mDepth;
    FramebufferObject mFramebuffer;
    // Where there are samples: what is drawn into (mDepth is its depth, mColor the resolved colour).
    Renderbuffer mMultisampledColor;  // the page's (WebGL 2 has no multisampled textures)
    Texture mMultisampledTexture;     // natively: read by mResolve
    FramebufferObject mMultisampled;
    std::optional<ShaderProgram> mResolve;
    VertexArray mResolveVertices;  // none: resolve.vert makes its triangle from gl_VertexID
};

// The most samples a pixel the current context's framebuffers can have.
int maxSamples();

// The default framebuffer's back buffer as the one drawn into (bound as GL_DRAW_FRAMEBUFFER).
void drawToBackBuffer();

// Reads the bound read framebuffer (its colour attachment 0 or, for the window, its back buffer).
core::Image readPixels(int width, int height);

}  // namespace lightlab::render
