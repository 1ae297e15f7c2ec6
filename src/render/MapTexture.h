#pragma once
// One of MATERIALS.md's lighting maps as a GL texture: uploaded when its image, the gamma it is
// linearised by or its filter changes, its wrap and filter set as the state says. Texel values
// are T / 255 (RGBA8) where gamma is 1, else T^gamma in half floats (RGBA16F: linearised before
// filtering). A mipmapped map gets its chain of box-filtered levels made here (core::nextMipLevel,
// the same on every driver and in WebGL 2, which cannot generate a half-float chain), not by
// glGenerateMipmap.
#include "core/Texture.h"
#include "render/GlObject.h"

#include <memory>

namespace lightlab::render {

class MapTexture {
public:
    // Makes the texture hold `map`'s image for this filter, wrap and gamma (uploading only what
    // changed); throws std::runtime_error where the image is larger than the driver allows.
    void prepare(const core::TextureMap& map, core::TextureFilter filter, core::TextureWrap wrap, float gamma);
    // Binds it to texture unit `unit` (then makes unit 0 active again).
    void bind(int unit) const;

private:
    Texture mTexture;
    std::shared_ptr<const core::Image> mImage;
    bool mMipmapped = false;
    float mGamma = 1.0f;
    core::TextureFilter mFilter = core::TextureFilter::Mipmap;
    core::TextureWrap mWrap = core::TextureWrap::Repeat;
    bool mParameters = false;  // filter and wrap set once at least
};

}  // namespace lightlab::render
