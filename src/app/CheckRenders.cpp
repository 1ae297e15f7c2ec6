#include "app/CheckRenders.h"

namespace lightlab::app {

namespace {
// What tells the pictures of one check apart, compared before the whole state (whose lights,
// pattern and names cost more to compare).
bool sameView(const core::SceneState& a, const core::SceneState& b) {
    return a.zoom == b.zoom && a.mistake == b.mistake && a.axes == b.axes && a.rotateX == b.rotateX &&
           a.rotateY == b.rotateY && a.width == b.width && a.height == b.height;
}
}  // namespace

const core::Image& CheckRenders::operator()(const core::SceneState& state) {
    for (const Kept& k : mKept)
        if (sameView(k.state, state) && k.state == state) {
            ++mReused;
            return k.image;
        }
    if (!mFramebuffer || mFramebuffer->width() != state.width || mFramebuffer->height() != state.height)
        mFramebuffer.emplace(state.width, state.height, 1);
    mFramebuffer->bind();
    mRenderer.render(state, state.width, state.height);
    mFramebuffer->resolve();
    core::Image image = render::readPixels(state.width, state.height);
    mBytes += image.pixels.size();
    // The oldest go first; the one just drawn always stays.
    while (!mKept.empty() && mBytes > BUDGET) {
        mBytes -= mKept.front().image.pixels.size();
        mKept.pop_front();
    }
    ++mDrawn;
    mKept.push_back({state, std::move(image)});
    return mKept.back().image;
}

}  // namespace lightlab::app
