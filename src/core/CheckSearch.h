#pragma once
// What a student did not say, searched on small pictures of the screenshot's drawing: the
// rotations, and an ellipsoid's own a and b (the sheet's 1.3 and 0.7 are an example).
//
// The rotations: the state on the sheet's arrow keys' 5-degree grid whose correct picture fits
// the screenshot best. Several rotations draw one
// picture (the cube's 24 symmetries turn its faces onto each other, and the light stays put), and
// any of them will do: the check that follows sees the same picture whichever it is. Mistakes of
// the rotation itself (radians, rotation-order) cannot be looked for this way.
#include "core/Check.h"
#include "core/CheckMasks.h"

namespace lightlab::core {

// The rotations, searched on a coarse grid over every turn about X and Y, then on the 5-degree
// grid about the best few: the outline first (the share of agreement of what is drawn, in small
// pictures of the area's aspect), then the colours among those whose outlines agree as well.
// `flip`: the area's rows read bottom to top (a glReadPixels written without the flip).
struct FoundRotations {
    Reveal rotations;
    double outline = 0.0;  // how well the best one's outline agrees, in the small pictures
};
FoundRotations findRotations(const Image& picture, const checking::Area& area, const SceneState& scene,
                             const CheckRender& render, int drawnTolerance, bool flip = false);

// An ellipsoid's a and b (MakeEgg's), each on a tenth's grid (a in [0.5, 3], b in [0.2, 1.5]),
// whose correct picture's outline, then colours, fit best at the scene's rotations; `flip` as above.
std::pair<double, double> findEllipsoid(const Image& picture, const checking::Area& area, const SceneState& scene,
                                        const CheckRender& render, int drawnTolerance, bool flip = false);

}  // namespace lightlab::core
