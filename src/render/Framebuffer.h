#pragma once
// An offscreen RGBA8 colour + 24-bit depth framebuffer (headless rendering and tests), and the
// read-back of whatever framebuffer is bound, as an Image with rows top to bottom.
#include "core/Image.h"
#include "render/GlObject.h"

#include <array>
#include <cstdint>

namespace lightlab::render {

class Framebuffer {
public:
    // Throws std::runtime_error when the driver cannot make it complete.
    Framebuffer(int width, int height);
    void bind() const;
    GLuint id() const { return mFramebuffer.id(); }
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
    int mWidth, mHeight;
    Renderbuffer mColor;
    Renderbuffer mDepth;
    FramebufferObject mFramebuffer;
};

// The default framebuffer's back buffer as the one drawn into (bound as GL_DRAW_FRAMEBUFFER).
void drawToBackBuffer();

// Reads the bound read framebuffer (its colour attachment 0 or, for the window, its back buffer).
core::Image readPixels(int width, int height);

}  // namespace lightlab::render
