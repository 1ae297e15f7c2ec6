#include "core/Check.h"

#include "core/CheckHidden.h"
#include "core/CheckMasks.h"
#include "core/CheckSearch.h"
#include "core/Translate.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace lightlab::core {

namespace {

constexpr double SCENE_OUTLINE = 0.9;    // below this outline agreement the picture is not of the scene
constexpr double TIE = 0.05;             // mean errors closer than this (out of 255) or 5 % explain equally well
constexpr double EXPLAINED_SHARE = 0.9;  // a mistake explains a picture where this share of its pixels fits
constexpr int BACKGROUND_CANDIDATES = 3;  // the commonest colours tried as the background

using namespace checking;

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }
double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// One explanation tried: a mistake (or none) and the state that draws it; `group` the outline it
// has (the correct one's, or a mistake's that turns the object otherwise).
struct Hypothesis {
    Mistake mistake = Mistake::None;
    std::string variant;
    SceneState state;
    int group = 0;
};

constexpr Mistake SHADING_MISTAKES[] = {Mistake::NormalMatrix,  Mistake::LightSign,    Mistake::EyeSpace,
                                        Mistake::NoRenormalize, Mistake::AbsMax,       Mistake::NoAmbient,
                                        Mistake::AmbientOnly,   Mistake::InwardNormals, Mistake::Gamma,
                                        Mistake::ReflectSign,   Mistake::BackSpecular, Mistake::EyeOrigin};

std::vector<Hypothesis> hypotheses(const SceneState& base, bool rotationMistakes) {
    std::vector<Hypothesis> out{{Mistake::None, "", base, 0}};
    for (Mistake m : SHADING_MISTAKES) {
        SceneState s = base;
        s.mistake = m;
        out.push_back({m, "", s, 0});
    }
    // MATERIALS.md's mistakes, where the scene has what they concern: a named material's highlight (its fraction
    // used as the exponent), a map (upside down), a diffuse map (unlit), a map under gamma.
    const bool maps = base.textures.any();
    for (auto [m, applies] : {std::pair{Mistake::ShininessFraction, base.material && base.hasSpecular()}, {Mistake::FlippedV, maps},
                              {Mistake::UnlitTexture, bool(base.textures.diffuse)},
                              {Mistake::DoubleGamma, maps && base.gamma != 1.0f}}) {
        if (!applies) continue;
        SceneState s = base;
        s.mistake = m;
        out.push_back({m, "", s, 0});
    }
    if (!rotationMistakes) return out;
    // Those that turn the object otherwise, where they do here.
    const glm::mat4 model = modelMatrix(base);
    const auto differs = [&](const glm::mat4& other) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (std::abs(other[c][r] - model[c][r]) > 1e-4f) return true;
        return false;
    };
    int group = 1;
    for (Mistake m : {Mistake::Radians, Mistake::RotationOrder}) {
        SceneState s = base;
        s.mistake = m;
        if (differs(mistakenView(s).model)) out.push_back({m, "", s, group++});
    }
    SceneState twice = base;
    std::tie(twice.rotateX, twice.rotateY) = radiansTwice(base);
    if (differs(modelMatrix(twice))) out.push_back({Mistake::Radians, N_("converted twice"), twice, group++});
    return out;
}

// The fit of a reference picture (RGBA over transparent) to the aligned student's picture over
// `pixels` (the reference's own object pixels, and those the student drew where it has nothing).
Fit fitOf(const std::vector<std::uint8_t>& student, const Image& reference, const Mask& pixels, const Rgb& background,
          int tolerance) {
    Fit f;
    std::uint64_t error = 0;
    std::size_t within = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        if (!pixels[i]) continue;
        const std::uint8_t* r = &reference.pixels[i * 4];
        const int e = r[3] > 0 ? channelDifference(&student[i * 3], r) : channelDifference(&student[i * 3], background);
        error += std::uint64_t(e);
        within += e <= tolerance;
        ++f.pixels;
    }
    if (f.pixels) {
        f.within = double(within) / double(f.pixels);
        f.meanError = double(error) / double(f.pixels);
    }
    return f;
}

// Whether `a` explains the picture as well as `best` does: its mean error no more than a twentieth
// (or 0.05/255) larger, its share within tolerance no more than 0.2 % smaller. Two explanations
// that draw the same picture here tie exactly, whatever noise the screenshot has.
bool explainsAsWell(const Fit& a, const Fit& best) {
    return a.meanError <= best.meanError + std::max(TIE, 0.05 * best.meanError) && a.within >= best.within - 0.002;
}

// The picture over the background: RGB.
void composite(const Image& reference, const Rgb& background, std::uint8_t* out, std::size_t i) {
    const std::uint8_t* r = &reference.pixels[i * 4];
    for (int c = 0; c < 3; ++c) out[c] = r[3] > 0 ? r[c] : background[std::size_t(c)];
}

}  // namespace

float zoomForFovy(double fovy) {
    if (fovy == 45.0) return 1.0f;
    return float(std::tan(radians(22.5)) / std::tan(radians(fovy) / 2.0));
}

double fovyOfZoom(float zoom) {
    if (zoom == 1.0f) return 45.0;
    return degrees(2.0 * std::atan(std::tan(radians(22.5)) / double(zoom)));
}

namespace {

// The object colour C_m that draws the student's picture best in a hypothesis's state: the state
// drawn in white, and for each channel the least-squares factor from that picture to the
// student's over the object's pixels where neither is clamped (a channel the picture never shows
// unclamped keeps the stage's value). Rounded to a thousandth.
glm::vec3 fittedColour(const std::vector<std::uint8_t>& student, SceneState s, const Mask& pixels, const CheckRender& render,
                       glm::vec3 stageColour) {
    s.objectColor = glm::vec3(1.0f);
    const Image& white = render(s);
    glm::vec3 out = stageColour;
    for (int c = 0; c < 3; ++c) {
        double num = 0.0, den = 0.0;
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            const std::uint8_t* w = &white.pixels[i * 4];
            const int sc = student[i * 3 + std::size_t(c)], wc = w[c];
            if (!pixels[i] || w[3] == 0 || wc < 8 || wc > 247 || sc > 250) continue;
            num += double(wc) * double(sc);
            den += double(wc) * double(wc);
        }
        if (den > 0.0) out[c] = float(std::round(std::clamp(num / den, 0.0, 1.0) * 1000.0) / 1000.0);
    }
    return out;
}

// The check of one drawable area of the picture (checkPicture: which area).
CheckResult checkArea(const Image& picture, const Area& area, const SceneState& scene, const CheckRender& render,
                      const CheckOptions& options) {
    CheckResult result;
    result.found.pictureWidth = picture.width;
    result.found.pictureHeight = picture.height;
    Found& found = result.found;
    found.x = area.x;
    found.y = area.y;
    found.width = area.width;
    found.height = area.height;
    found.background = area.background;
    const int width = area.width, height = area.height;
    const std::size_t pixelCount = std::size_t(width) * std::size_t(height);
    const Rgb& background = area.background;
    const int drawnTolerance = options.lossy ? LOSSY_DRAWN_TOLERANCE : DRAWN_TOLERANCE;
    const int tolerance = options.lossy ? std::max(options.tolerance, LOSSY_TOLERANCE) : options.tolerance;
    found.tolerance = tolerance;
    found.rotateX = scene.rotateX;
    found.rotateY = scene.rotateY;
    found.rotationsGiven = !options.searchRotations;
    found.fovyGiven = options.fovy.has_value();
    found.scale = scene.scale;
    found.eggA = scene.eggA;
    found.eggB = scene.eggB;
    found.scaleGiven = scene.scale != 1.0f;
    found.lossy = options.lossy;

    SceneState base = scene;
    base.width = width;
    base.height = height;
    base.transparentBackground = true;
    base.background = glm::vec3(background[0], background[1], background[2]) / 255.0f;
    base.samples = 1;
    base.mistake = Mistake::None;
    std::vector<Hypothesis> tried = hypotheses(base, !options.searchRotations);
    const auto at = [&](SceneState s, double fovy) {
        s.zoom = zoomForFovy(fovy);
        return s;
    };

    // The outline: every hypothesis drawn at the widest field of view; a narrower one is that
    // picture scaled about its centre by tan(widest / 2) / tan(fovy / 2), so the search samples it.
    const std::vector<std::uint8_t> upright = aligned(picture, area, false, 0, 0);
    const Mask drawnUpright = drawnMask(upright, background, drawnTolerance);
    // Nothing drawn on the background (a blank picture, of any size): turned away before any
    // picture is drawn to compare it with.
    if (std::find(drawnUpright.begin(), drawnUpright.end(), std::uint8_t(1)) == drawnUpright.end()) {
        result.reason = tr("nothing is drawn on its background: the whole picture is one colour");
        return result;
    }
    const std::vector<std::uint8_t> turned = aligned(picture, area, true, 0, 0);
    const Mask drawnTurned = drawnMask(turned, background, drawnTolerance);
    // The scene's own field of view (45 degrees, or --zoom's) is tried exactly as well, and
    // preferred where it agrees as well as another.
    const double own = fovyOfZoom(scene.zoom);
    found.sceneFovy = own;
    std::vector<double> fovys;
    if (options.fovy) {
        fovys.push_back(*options.fovy);
    } else {
        for (double f = MIN_FOVY; f <= MAX_FOVY; f += 1.0) fovys.push_back(f);
        if (std::find(fovys.begin(), fovys.end(), own) == fovys.end()) fovys.push_back(own);
    }
    const double narrowest = *std::min_element(fovys.begin(), fovys.end());
    const double widest = std::max(MAX_FOVY, *std::max_element(fovys.begin(), fovys.end()));
    // A large picture that draws far less than every hypothesis does at the widest field of view (a
    // dot on a blank 8192 x 8192 picture) is turned away after small pictures only, not 40 of its
    // size. (A small one is checked as quickly in full.)
    const auto share = [](const Mask& m) {
        return double(std::count(m.begin(), m.end(), std::uint8_t(1))) / double(std::max<std::size_t>(1, m.size()));
    };
    const double shrink = 240.0 / std::max(width, height);
    double least = 1.0;
    for (const Hypothesis& h : tried) {
        if (shrink > 0.25) break;  // at most 960 pixels a side
        SceneState s = h.state;
        s.width = std::max(MIN_SIZE, int(std::lround(width * shrink)));
        s.height = std::max(MIN_SIZE, int(std::lround(height * shrink)));
        s.zoom = zoomForFovy(widest);
        least = std::min(least, share(drawnMask(render(s), background, drawnTolerance)));
    }
    if (const double drawn = share(drawnUpright); shrink <= 0.25 && drawn < least * 0.2) {
        char drawnShare[32], leastShare[32];
        std::snprintf(drawnShare, sizeof drawnShare, "%.2f%%", drawn * 100);
        std::snprintf(leastShare, sizeof leastShare, "%.1f%%", least * 100);
        result.reason = fill(tr("it draws almost nothing on its background (%s of the picture; the scene's object covers at "
                                "least %s)"),
                             {drawnShare, leastShare});
        return result;
    }
    // The rotations, where the student did not give them: those whose picture fits best (searched
    // only now, once the picture is known to draw something).
    if (options.searchRotations) {
        FoundRotations turned = findRotations(picture, area, base, render, drawnTolerance);
        if (turned.outline < SCENE_OUTLINE)  // perhaps upside down
            if (FoundRotations over = findRotations(picture, area, base, render, drawnTolerance, true); over.outline > turned.outline)
                turned = over;
        base.rotateX = found.rotateX = turned.rotations.rotateX;
        base.rotateY = found.rotateY = turned.rotations.rotateY;
        tried = hypotheses(base, false);
    }
    // The widest picture is drawn larger where the screenshot is small, so that the narrowest
    // field of view still samples whole pixels of it.
    int scale = std::clamp(480 / std::min(width, height), 1, 8);
    while (scale > 1 && std::max(width, height) * scale > MAX_SIZE) --scale;
    const int wideWidth = width * scale, wideHeight = height * scale;
    const auto wide = [&](SceneState s) {
        s.width = wideWidth;
        s.height = wideHeight;
        s.zoom = zoomForFovy(widest);
        return s;
    };
    const int step = std::max(1, std::min(width, height) / 120);
    std::vector<std::size_t> samples;
    for (int y = step / 2; y < height; y += step)
        for (int x = step / 2; x < width; x += step) samples.push_back(std::size_t(y) * std::size_t(width) + std::size_t(x));
    // For each field of view, the widest picture's pixel under each sample.
    std::vector<std::vector<std::uint32_t>> lookup(fovys.size());
    for (std::size_t f = 0; f < fovys.size(); ++f) {
        const double k = std::tan(radians(widest) / 2.0) / std::tan(radians(fovys[f]) / 2.0);
        for (std::size_t s : samples) {
            const double nx = ((double(s % std::size_t(width)) + 0.5) / width * 2.0 - 1.0) / k;
            const double ny = ((double(s / std::size_t(width)) + 0.5) / height * 2.0 - 1.0) / k;
            const int x = std::clamp(int(std::floor((nx + 1.0) * 0.5 * wideWidth)), 0, wideWidth - 1);
            const int y = std::clamp(int(std::floor((ny + 1.0) * 0.5 * wideHeight)), 0, wideHeight - 1);
            lookup[f].push_back(std::uint32_t(std::size_t(y) * std::size_t(wideWidth) + std::size_t(x)));
        }
    }
    struct Outline {
        double agreement = -1.0;
        std::size_t fovy = 0;
        bool flipped = false;
    };
    std::vector<Outline> bestOfGroup;
    std::size_t bestHypothesis = 0;
    double bestAgreement = -1.0;
    std::vector<Mask> searched;  // masks already searched: many hypotheses draw the same outline
    for (std::size_t h = 0; h < tried.size(); ++h) {
        Mask reference = drawnMask(render(wide(tried[h].state)), background, drawnTolerance);
        const std::size_t group = std::size_t(tried[h].group);
        if (bestOfGroup.size() <= group) bestOfGroup.resize(group + 1);
        if (tried[h].group == 0 && std::find(searched.begin(), searched.end(), reference) != searched.end()) continue;
        if (tried[h].group == 0) searched.push_back(reference);
        for (std::size_t f = 0; f < fovys.size(); ++f)
            for (bool flip : {false, true}) {
                const Mask& student = flip ? drawnTurned : drawnUpright;
                std::size_t both = 0, either = 0;
                for (std::size_t i = 0; i < samples.size(); ++i) {
                    const bool r = reference[lookup[f][i]], s = student[samples[i]];
                    both += r && s;
                    either += r || s;
                }
                const double agreement = either ? double(both) / double(either) : 0.0;
                if (agreement > bestOfGroup[group].agreement) bestOfGroup[group] = {agreement, f, flip};
                if (agreement > bestAgreement) {
                    bestAgreement = agreement;
                    bestHypothesis = h;
                }
            }
    }
    // The best outline's field of view refined on whole pictures, then the shift.
    const Hypothesis& outlined = tried[bestHypothesis];
    Outline& winner = bestOfGroup[std::size_t(outlined.group)];
    found.flipped = winner.flipped;
    const Mask& student = found.flipped ? drawnTurned : drawnUpright;
    std::vector<double> fovyOfGroup(bestOfGroup.size());
    for (std::size_t g = 0; g < bestOfGroup.size(); ++g) fovyOfGroup[g] = fovys[bestOfGroup[g].fovy];
    double fovy = fovys[winner.fovy];
    Mask reference;  // the outline drawn at `fovy`
    const auto refine = [&](int dx, int dy) {
        // Quarter degrees about the coarse search's best, then twice the field of view whose
        // drawing covers as many pixels as the student's (the area scales with 1 / tan^2(fovy / 2)),
        // each kept where the outlines agree better; the scene's own and lightlab's 45 where they
        // agree as well.
        double best = -1.0;
        std::size_t bestDrawn = 0;
        const auto attempt = [&](double f) {
            f = std::clamp(f, narrowest, widest);
            Mask drawn = drawnMask(render(at(outlined.state, f)), background, drawnTolerance);
            const double agreement = outlineAgreement(student, drawn, width, height, false, dx, dy);
            if (agreement > best + 1e-9 || (agreement >= best - 1e-4 && (f == own || f == 45.0))) {
                best = agreement;
                fovy = f;
                bestDrawn = std::size_t(std::count(drawn.begin(), drawn.end(), std::uint8_t(1)));
                reference = std::move(drawn);
            }
        };
        const double coarse = fovy;
        for (double d = -1.0; d <= 1.0; d += 0.25) attempt(coarse + d);
        const double studentDrawn = double(std::count(student.begin(), student.end(), std::uint8_t(1)));
        for (int i = 0; i < 2 && bestDrawn > 0 && studentDrawn > 0; ++i)
            attempt(degrees(2.0 * std::atan(std::tan(radians(fovy) / 2.0) * std::sqrt(double(bestDrawn) / studentDrawn))));
        attempt(own);
        if (std::abs(fovy - 45.0) <= 0.5) attempt(45.0);
    };
    if (options.fovy) reference = drawnMask(render(at(outlined.state, fovy)), background, drawnTolerance);
    else refine(0, 0);
    {
        double best = -1.0;
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                const double agreement = outlineAgreement(student, reference, width, height, false, dx, dy);
                // The smaller shift where two agree as well.
                if (agreement > best + 1e-9 ||
                    (agreement >= best - 1e-9 && std::abs(dx) + std::abs(dy) < std::abs(found.shiftX) + std::abs(found.shiftY))) {
                    best = agreement;
                    found.shiftX = dx;
                    found.shiftY = dy;
                }
            }
    }
    if (!options.fovy && (found.shiftX || found.shiftY)) refine(found.shiftX, found.shiftY);  // again, where it is moved
    found.outline = outlineAgreement(student, reference, width, height, true, found.shiftX, found.shiftY);
    fovyOfGroup[std::size_t(outlined.group)] = fovy;
    found.fovy = fovy;
    const std::vector<std::uint8_t> student3 = aligned(picture, area, found.flipped, found.shiftX, found.shiftY);
    const Mask studentDrawn = drawnMask(student3, background, drawnTolerance);
    if (found.outline < SCENE_OUTLINE) {
        char overlap[32];
        std::snprintf(overlap, sizeof overlap, "%.1f%%", std::floor(found.outline * 1000.0) / 10.0);
        result.reason = fill(tr("what it draws does not have the scene's outline (it overlaps lightlab's drawing in %s; a "
                                "screenshot of this scene overlaps in at least %s): check that the stage, the object and "
                                "the rotations you gave (--rotate-x, --rotate-y) are those your program drew, and whether "
                                "it draws the axes (--no-axes if not)"),
                             {overlap, std::to_string(int(std::lround(SCENE_OUTLINE * 100))) + "%"});
        return result;
    }

    // Each hypothesis's fit over its object's pixels (its outline and the axes left out) and the
    // pixels the student drew where it draws nothing.
    std::vector<std::optional<Mask>> groups(bestOfGroup.size());
    const auto pixelsOf = [&](const Hypothesis& h) -> const Mask& {
        std::optional<Mask>& g = groups[std::size_t(h.group)];
        if (g) return *g;
        // The group's outline (a mistake that turns the object kept: no other changes what is drawn).
        SceneState bare = at(h.state, fovyOfGroup[std::size_t(h.group)]);
        bare.axes = false;
        Mask object(pixelCount), drawnAll(pixelCount);
        {
            const Image& plain = render(bare);
            for (std::size_t i = 0; i < pixelCount; ++i) object[i] = plain.pixels[i * 4 + 3] > 0;
        }
        if (scene.axes) {
            bare.axes = true;
            const Image withAxes = render(bare);
            SceneState again = bare;
            again.axes = false;
            const Image& plain = render(again);
            for (std::size_t i = 0; i < pixelCount; ++i) {
                drawnAll[i] = withAxes.pixels[i * 4 + 3] > 0;
                if (channelDifference(&withAxes.pixels[i * 4], &plain.pixels[i * 4]) > 0) object[i] = 0;  // an axis over it
            }
        } else {
            drawnAll = object;
        }
        Mask pixels = morph(object, width, height, false);
        Mask near = morph(drawnAll, width, height, true);
        if (options.lossy) {
            // A JPEG's ringing: the pixels near every change of colour left out, and near the
            // outline on the background's side too.
            bare.axes = scene.axes;
            Mask ringing = edgeMask(render(bare));
            for (int k = 0; k < LOSSY_EDGE_BAND; ++k) {
                ringing = morph(ringing, width, height, true);
                near = morph(near, width, height, true);
            }
            for (std::size_t i = 0; i < pixelCount; ++i) pixels[i] = pixels[i] && !ringing[i];
        }
        for (std::size_t i = 0; i < pixelCount; ++i) pixels[i] = pixels[i] || (studentDrawn[i] && !near[i]);
        g = std::move(pixels);
        return *g;
    };
    // Each hypothesis's fit, and the verdict they give.
    const auto judge = [&](const std::vector<Hypothesis>& hs, CheckResult& r) {
        std::vector<Fit> fits(hs.size());
        for (std::size_t h = 0; h < hs.size(); ++h)
            fits[h] = fitOf(student3, render(at(hs[h].state, fovyOfGroup[std::size_t(hs[h].group)])), pixelsOf(hs[h]),
                            background, tolerance);
        r.correct = fits[0];
        r.mistake = Mistake::None;
        r.variant.clear();
        r.mistakeFit = {};
        r.alsoFits.clear();
        std::size_t best = 0;
        for (std::size_t h = 1; h < hs.size(); ++h)
            if (fits[h].meanError < fits[best].meanError) best = h;
        if (explainsAsWell(fits[0], fits[best])) {
            r.verdict = fits[0].within >= CORRECT_SHARE ? Verdict::Correct : Verdict::Unexplained;
            return std::size_t(0);
        }
        r.mistake = hs[best].mistake;
        r.variant = hs[best].variant;
        r.mistakeFit = fits[best];
        for (std::size_t h = 1; h < hs.size(); ++h)
            if (h != best && hs[h].mistake != hs[best].mistake && explainsAsWell(fits[h], fits[best]) &&
                std::find(r.alsoFits.begin(), r.alsoFits.end(), hs[h].mistake) == r.alsoFits.end())
                r.alsoFits.push_back(hs[h].mistake);
        const bool explained = fits[best].within >= EXPLAINED_SHARE || fits[best].meanError < 0.25 * fits[0].meanError;
        r.verdict = explained ? Verdict::Mistake : Verdict::Unexplained;
        return best;
    };
    std::size_t best = judge(tried, result);
    // Nothing explains it in the stage's colour, and the scene gives none: the student's own
    // colour (the sheet names none for the ellipsoid; a green of 0.8) found from the picture, for
    // each hypothesis in turn, and kept where it explains the picture.
    found.sceneObjectColor = scene.effectiveObjectColor();
    if (result.verdict == Verdict::Unexplained && !scene.objectColor) {
        std::vector<Hypothesis> coloured = tried;
        for (Hypothesis& h : coloured)
            h.state.objectColor = fittedColour(student3, at(h.state, fovyOfGroup[std::size_t(h.group)]), pixelsOf(h), render,
                                               found.sceneObjectColor);
        CheckResult again = result;
        const std::size_t colouredBest = judge(coloured, again);
        if (again.verdict != Verdict::Unexplained) {
            result = std::move(again);
            tried = std::move(coloured);
            best = colouredBest;
        }
    }
    if (tried[best].state.objectColor) found.objectColor = *tried[best].state.objectColor;
    else found.objectColor = found.sceneObjectColor;
    found.objectColorGiven = scene.objectColor.has_value();
    Image correctPicture, mistakePicture;
    if (options.diffImage) {
        correctPicture = render(at(tried[0].state, fovyOfGroup[0]));
        if (result.mistake != Mistake::None)
            mistakePicture = render(at(tried[best].state, fovyOfGroup[std::size_t(tried[best].group)]));
    }

    // The mistakes that draw exactly the correct picture here, where another state shows them.
    {
        std::vector<Mistake> identical;
        const Image correct = render(at(tried[0].state, fovyOfGroup[0]));
        for (std::size_t h = 1; h < tried.size(); ++h) {
            if (!tried[h].variant.empty()) continue;
            const Image& drawn = render(at(tried[h].state, fovyOfGroup[std::size_t(tried[h].group)]));
            if (drawn.pixels == correct.pixels) identical.push_back(tried[h].mistake);
        }
        for (Mistake m : {Mistake::Radians, Mistake::RotationOrder})  // tried only where they turn the object otherwise
            if (!options.searchRotations && std::none_of(tried.begin(), tried.end(), [&](const Hypothesis& h) { return h.mistake == m; }))
                identical.push_back(m);
        Hidden h = hiddenMistakes(at(tried[0].state, fovyOfGroup[0]), render, identical);
        result.hidden = std::move(h.mistakes);
        result.reveal = h.reveal;
    }

    if (options.diffImage) {
        // Yours | lightlab's | (the mistake's |) where yours differs from lightlab's, in red.
        const int panels = mistakePicture.width ? 4 : 3;
        result.diff = Image(width * panels, height);
        const Mask& pixels = pixelsOf(tried[0]);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
                const auto out = [&](int panel) {
                    return &result.diff.pixels[(std::size_t(y) * std::size_t(width * panels) + std::size_t(panel * width + x)) * 4];
                };
                std::copy(&student3[i * 3], &student3[i * 3] + 3, out(0));
                composite(correctPicture, background, out(1), i);
                if (panels == 4) composite(mistakePicture, background, out(2), i);
                std::uint8_t reference[3];
                composite(correctPicture, background, reference, i);
                const int e = channelDifference(&student3[i * 3], reference);
                std::uint8_t* d = out(panels - 1);
                const int grey = (int(student3[i * 3]) + int(student3[i * 3 + 1]) + int(student3[i * 3 + 2])) / 9;
                if (pixels[i] && e > tolerance) {
                    d[0] = std::uint8_t(std::min(255, 128 + 2 * e));
                    d[1] = d[2] = std::uint8_t(grey / 2);
                } else {
                    d[0] = d[1] = d[2] = std::uint8_t(grey);
                }
                for (int panel = 0; panel < panels; ++panel) out(panel)[3] = 255;
            }
    }
    return result;
}

}  // namespace

namespace {

// The sheet gives no size: an object of another size than lightlab's looks to the field of
// view's search like a picture of another field of view, which explains it badly. Where nothing
// explained it, the size that field of view suggests (rounded to a quarter, then to a twentieth,
// then as it is) is tried at the scene's own field of view, and kept where it explains the picture;
// then, for the sheet's ellipsoid, the a and b whose outline fits best (core/CheckSearch.h).
std::optional<CheckResult> checkSized(const Image& picture, const Area& area, const SceneState& scene, const CheckRender& render,
                                      const CheckOptions& options, const Found& unsized) {
    const double own = fovyOfZoom(scene.zoom);
    const double k = std::tan(radians(own) / 2.0) / std::tan(radians(unsized.fovy) / 2.0);
    std::vector<float> sizes;
    for (double step : {0.25, 0.05, 0.0}) {
        const float size = float(step > 0.0 ? std::round(k / step) * step : std::round(k * 1000.0) / 1000.0);
        if (size >= 0.01f && std::abs(size - 1.0f) > 1e-3f && std::find(sizes.begin(), sizes.end(), size) == sizes.end())
            sizes.push_back(size);
    }
    CheckOptions atOwn = options;
    atOwn.fovy = own;
    atOwn.searchRotations = false;  // found already (scene holds them)
    const auto explained = [&](CheckResult& r) {
        if (r.verdict != Verdict::Correct && r.verdict != Verdict::Mistake) return false;
        r.found.fovyGiven = false;
        r.found.scaleGiven = false;
        r.found.rotationsGiven = unsized.rotationsGiven;
        return true;
    };
    for (float size : sizes) {
        SceneState sized = scene;
        sized.scale = size;
        if (CheckResult r = checkArea(picture, area, sized, render, atOwn); explained(r)) return r;
    }
    // An ellipsoid of the student's own a and b (the sheet's are an example).
    if (scene.effectiveObject() == ObjectKind::Ellipsoid) {
        const int tolerance = options.lossy ? LOSSY_DRAWN_TOLERANCE : DRAWN_TOLERANCE;
        const auto [a, b] = findEllipsoid(picture, area, scene, render, tolerance, unsized.flipped);
        if (a != scene.eggA || b != scene.eggB) {
            SceneState shaped = scene;
            shaped.eggA = a;
            shaped.eggB = b;
            if (CheckResult r = checkArea(picture, area, shaped, render, atOwn); explained(r)) {
                r.found.shapeFound = true;
                return r;
            }
        }
    }
    return std::nullopt;
}

}  // namespace

CheckResult checkPicture(const Image& picture, const SceneState& scene, const CheckRender& render, const CheckOptions& options) {
    // The commonest colour's area first; where that is no picture of the scene (a desktop or a
    // frame around the window covers more than the window's background), the next colours'.
    CheckResult best;
    for (int rank = 0; rank < BACKGROUND_CANDIDATES; ++rank) {
        std::string why;
        const std::optional<Area> area = findArea(picture, why, rank);
        if (!area) {
            if (rank == 0) {
                best.found.pictureWidth = picture.width;
                best.found.pictureHeight = picture.height;
                best.reason = why;
            }
            continue;
        }
        CheckResult r = checkArea(picture, *area, scene, render, options);
        if (r.verdict == Verdict::Unexplained && scene.scale == 1.0f && !options.fovy) {
            // At the rotations found (if they were searched), not searched again.
            SceneState turned = scene;
            turned.rotateX = r.found.rotateX;
            turned.rotateY = r.found.rotateY;
            if (std::optional<CheckResult> sized = checkSized(picture, *area, turned, render, options, r.found)) return *sized;
        }
        if (r.verdict != Verdict::NotTheScene) return r;
        if (best.found.width == 0 || r.found.outline > best.found.outline) best = std::move(r);
    }
    return best;
}

}  // namespace lightlab::core
