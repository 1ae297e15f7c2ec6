#pragma once
// `lightlab check`: a student's screenshot against lightlab's picture of the same state, and the
// mistake (core/Mistake.h) that explains it best. GL-free: the pictures come from a function the
// caller gives (the headless renderer, whose renders it may keep for the next screenshot).
//
// What the student's program may do differently without a mistake is found, not assumed: the
// drawable area in a whole window's or desktop's screenshot and the background (from the area's
// border), the size and aspect (the area's), the vertical field of view (searched by fitting the
// object's outline: changing it scales the whole picture about its centre), a picture upside
// down, a shift of a pixel or two, and, where nothing explains the picture otherwise, the
// object's size, an ellipsoid's a and b and the object's colour; the rotations where the student
// gives none (core/CheckSearch.h). A JPEG's noise is allowed for. What the state cannot show is
// said (core/CheckHidden.h).
#include "core/Image.h"
#include "core/Mistake.h"
#include "core/SceneState.h"

#include <glm/vec3.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lightlab::core {

// The state's picture at its size, over a transparent background (alpha 0 where nothing is
// drawn), one sample a pixel, its mistake drawn; the reference stays valid until the next call.
using CheckRender = std::function<const Image&(const SceneState&)>;

constexpr double MIN_FOVY = 30.0, MAX_FOVY = 90.0;  // the field-of-view search, degrees
constexpr double CORRECT_SHARE = 0.95;  // a right picture: this share of the object's pixels within tolerance

struct CheckOptions {
    int tolerance = 3;            // per channel, out of 255
    std::optional<double> fovy;   // given: not searched
    bool diffImage = false;       // make CheckResult::diff
    bool lossy = false;           // a JPEG: compression's noise tolerated (core/CheckMasks.h's LOSSY_*)
    bool searchRotations = false; // the rotations not given: found (core/CheckSearch.h), not the scene's
};

// How well a picture fits the student's over the object's pixels (those of the reference's
// object not on its outline, and those the student drew where the reference has nothing).
struct Fit {
    double within = 0.0;     // the share within tolerance
    double meanError = 0.0;  // the mean of the largest channel's difference, out of 255
    std::size_t pixels = 0;
};

struct Found {
    int pictureWidth = 0, pictureHeight = 0;  // the screenshot's
    int x = 0, y = 0, width = 0, height = 0;  // the drawable area in the picture (width 0: none found)
    std::array<std::uint8_t, 3> background{0, 0, 0};
    double fovy = 45.0;
    double sceneFovy = 45.0;         // the scene's own (45 degrees, or --zoom's)
    bool flipped = false;            // rows bottom to top (a glReadPixels written without the flip)
    int shiftX = 0, shiftY = 0;      // the student's picture is the reference moved by this (pixels, right and down)
    double outline = 0.0;            // how well the outlines agree: intersection over union
    float rotateX = 0.0f, rotateY = 0.0f;  // the rotations the pictures were drawn at (the scene's, or found)
    bool rotationsGiven = true;      // false: found from the picture (the mistakes of the rotation not told)
    bool fovyGiven = false;          // --fovy given: not searched
    float scale = 1.0f;              // the object's size, lightlab's times this: --object-scale's, or found
    bool scaleGiven = false;         // --object-scale given (not 1): not searched
    double eggA = 0.0, eggB = 0.0;   // the ellipsoid's a and b drawn (the scene's, or found)
    bool shapeFound = false;         // a and b found from the picture
    int tolerance = 3;               // the fit's, out of 255 (a JPEG's at least LOSSY_TOLERANCE)
    bool lossy = false;              // a JPEG
    glm::vec3 objectColor{0.0f};     // C_m: the scene's, or the student's own found from the picture
    glm::vec3 sceneObjectColor{0.0f};  // the stage's (or --object-color's)
    bool objectColorGiven = false;   // --object-color given: not searched
};

// A state the sheet's arrow keys reach from the start: rotations on their 5-degree steps.
struct Reveal {
    float rotateX = 0.0f, rotateY = 0.0f;  // degrees
};

enum class Verdict { Correct, Mistake, Unexplained, NotTheScene };

struct CheckResult {
    Verdict verdict = Verdict::NotTheScene;
    std::string reason;              // NotTheScene: why
    Found found;
    Fit correct;                     // the correct picture's fit
    Mistake mistake = Mistake::None; // Mistake: the best; Unexplained: the closest, if any fits better than correct
    std::string variant;             // "converted twice" for radians the other way
    Fit mistakeFit;
    std::vector<Mistake> alsoFits;   // other mistakes that give the same picture here
    std::vector<Mistake> hidden;     // mistakes that draw exactly the correct picture here (core/CheckHidden.h)
    std::optional<Reveal> reveal;    // a state that shows each of them
    Image diff;                      // the student's area | lightlab's | (the mistake's |) the differences
};

CheckResult checkPicture(const Image& picture, const SceneState& scene, const CheckRender& render,
                         const CheckOptions& options = {});

// The zoom that gives a vertical field of view (degrees); exactly 1 at 45.
float zoomForFovy(double fovy);
double fovyOfZoom(float zoom);

}  // namespace lightlab::core
