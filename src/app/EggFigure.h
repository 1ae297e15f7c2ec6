#pragma once
// The figure no egg tool makes: the 1,400 species of Stoddard et al. (2017) as points in the
// plane of asymmetry and ellipticity (their figure 1), with eggs rendered by lightlab at the
// points of a few of them (`lightlab eggs --plot FILE.png`, docs/egg-morphospace.png).
#include "core/Image.h"
#include "core/SceneState.h"

#include <functional>

namespace lightlab::app {

// Draws a state's picture (the headless renderer's, natively).
using EggPicture = std::function<core::Image(const core::SceneState&)>;

core::Image eggMorphospace(const EggPicture& picture);

}  // namespace lightlab::app
