#include "render/Framebuffer.h"

#include "core/Translate.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lightlab::render {

int maxSamples() {
    GLint n = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &n);
    return std::max(1, int(n));
}

Framebuffer::Framebuffer(int width, int height, int samples)
    : mWidth(width), mHeight(height), mSamples(std::clamp(samples, 1, maxSamples())) {
    while (glGetError() != GL_NO_ERROR) {
    }
    glBindRenderbuffer(GL_RENDERBUFFER, mColor.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, mDepth.id());
    if (mSamples > 1) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, mSamples, GL_DEPTH_COMPONENT24, width, height);
#ifdef __EMSCRIPTEN__
        glBindRenderbuffer(GL_RENDERBUFFER, mMultisampledColor.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, mSamples, GL_RGBA8, width, height);
#else
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, mMultisampledTexture.id());
        glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, mSamples, GL_RGBA8, width, height, GL_TRUE);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
        static constexpr std::string_view RESOLVE_UNIFORMS[] = {"picture"};
        const std::string samplesDefine = "SAMPLES " + std::to_string(mSamples);
        const std::string_view defines[] = {samplesDefine};
        mResolve.emplace(std::initializer_list<std::string_view>{"resolve.vert"}, std::initializer_list<std::string_view>{"resolve.frag"},
                         RESOLVE_UNIFORMS, defines);
#endif
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    }
    GLenum error = glGetError();
    glBindFramebuffer(GL_FRAMEBUFFER, mFramebuffer.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, mColor.id());
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (mSamples > 1) {
        glBindFramebuffer(GL_FRAMEBUFFER, mMultisampled.id());
#ifdef __EMSCRIPTEN__
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, mMultisampledColor.id());
#else
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, mMultisampledTexture.id(), 0);
#endif
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, mDepth.id());
        if (status == GL_FRAMEBUFFER_COMPLETE) status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    } else {
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, mDepth.id());
        status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    }
    if (error == GL_NO_ERROR) error = glGetError();
    if (error == GL_NO_ERROR && status == GL_FRAMEBUFFER_COMPLETE) return;
    const std::size_t mib = (std::size_t(width) * std::size_t(height) * (8 + 8 * std::size_t(mSamples > 1 ? mSamples : 0))) >> 20;
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(error != GL_NO_ERROR ? error : status));
    if (mSamples > 1)
        throw std::runtime_error(core::fill(core::tr("out of memory: the driver cannot make the %s x %s offscreen picture with %s "
                                                     "samples a pixel (about %s MiB; GL %s); try a smaller --width and --height "
                                                     "or fewer --samples"),
                                            {std::to_string(width), std::to_string(height), std::to_string(mSamples),
                                             std::to_string(mib), code}));
    throw std::runtime_error(core::fill(core::tr("out of memory: the driver cannot make the %s x %s offscreen picture (about %s "
                                                 "MiB; GL %s); try a smaller --width and --height"),
                                        {std::to_string(width), std::to_string(height), std::to_string(mib), code}));
}

void Framebuffer::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, mSamples > 1 ? mMultisampled.id() : mFramebuffer.id()); }

void Framebuffer::resolve(const std::optional<DrawnRegion>& drawn) const {
    if (mSamples > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, mMultisampled.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, mFramebuffer.id());
        if (drawn) {
            // The clear colour everywhere, the region then resolved over it (one whole clear
            // costs llvmpipe less than the strips around the region, each a clear of its own).
            glDisable(GL_SCISSOR_TEST);
            glClearColor(drawn->outside.r, drawn->outside.g, drawn->outside.b, drawn->outside.a);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        const DrawnRegion region = drawn.value_or(DrawnRegion{0, 0, mWidth, mHeight});
        if (region.width > 0 && region.height > 0) {
#ifdef __EMSCRIPTEN__
            const int x1 = region.x + region.width, y1 = region.y + region.height;
            glBlitFramebuffer(region.x, region.y, x1, y1, region.x, region.y, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
#else
            glViewport(0, 0, mWidth, mHeight);
            glEnable(GL_SCISSOR_TEST);
            glScissor(region.x, region.y, region.width, region.height);
            glDisable(GL_DEPTH_TEST);
            glDisable(GL_CULL_FACE);
            mResolve->use();
            mResolve->setAt(0, 0);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, mMultisampledTexture.id());
            glBindVertexArray(mResolveVertices.id());
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glBindVertexArray(0);
            glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
            glUseProgram(0);
            glDisable(GL_SCISSOR_TEST);
            glEnable(GL_DEPTH_TEST);
#endif
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, mFramebuffer.id());
}

void Framebuffer::copyInto(int x) const {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, mFramebuffer.id());
    glBlitFramebuffer(0, 0, mWidth, mHeight, x, 0, x + mWidth, mHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
}

std::array<std::uint8_t, 4> Framebuffer::pixel(int x, int y) const {
    std::array<std::uint8_t, 4> rgba{};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, mFramebuffer.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, mHeight - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return rgba;
}

void drawToBackBuffer() {
#ifdef __EMSCRIPTEN__
    const GLenum back = GL_BACK;  // OpenGL ES names the back buffer so, and only in glDrawBuffers
    glDrawBuffers(1, &back);
#else
    glDrawBuffer(GL_BACK);
#endif
}

void Framebuffer::blitToWindow() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, mFramebuffer.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    drawToBackBuffer();
    glBlitFramebuffer(0, 0, mWidth, mHeight, 0, 0, mWidth, mHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

core::Image readPixels(int width, int height) {
    core::Image image(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    // GL's rows run bottom to top; flip them in place.
    const std::size_t row = std::size_t(width) * 4;
    std::vector<std::uint8_t> scratch(row);
    for (int y = 0; y < height / 2; ++y) {
        std::uint8_t* a = image.pixels.data() + std::size_t(y) * row;
        std::uint8_t* b = image.pixels.data() + std::size_t(height - 1 - y) * row;
        std::memcpy(scratch.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, scratch.data(), row);
    }
    return image;
}

}  // namespace lightlab::render
