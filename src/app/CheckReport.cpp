#include "app/CheckReport.h"

#include "core/CheckHidden.h"
#include "core/Text.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace lightlab::app {

namespace {

// Below this, an unexplained picture's outline is worth a word: a picture of the scene as the
// options give it agrees in nearly every pixel.
constexpr double OUTLINE_OF_THE_SCENE = 0.97;

std::string percent(double share) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f%%", share * 100.0);
    return text;
}

std::string fixed(double v, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

std::string thousands(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string colour(const std::array<std::uint8_t, 3>& c) {
    return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
}

std::string mistakeLabel(const core::CheckResult& r) {
    std::string label(core::mistakeName(r.mistake));
    if (!r.variant.empty()) label += " (" + r.variant + ")";
    return label;
}

// At most three decimals, without trailing zeros: "0.8", "1".
std::string shortNumber(double v) {
    std::string t = fixed(v, 3);
    while (t.back() == '0') t.pop_back();
    if (t.back() == '.') t.pop_back();
    return t;
}

std::string colourText(glm::vec3 c) { return shortNumber(c.r) + ", " + shortNumber(c.g) + ", " + shortNumber(c.b); }

// "normal-matrix", "normal-matrix and abs-max", "a, b and c".
std::string names(const std::vector<core::Mistake>& ms) {
    std::string out;
    for (std::size_t i = 0; i < ms.size(); ++i)
        out += (i == 0 ? "" : i + 1 == ms.size() ? " and " : ", ") + std::string(core::mistakeName(ms[i]));
    return out;
}

// What this state cannot show, and the state that would: a sentence each (empty where nothing hides).
std::vector<std::string> hiddenSentences(const core::CheckResult& r) {
    if (r.hidden.empty()) return {};
    const bool one = r.hidden.size() == 1;
    std::vector<std::string> out{"this picture cannot tell " + names(r.hidden) + " from right: " + (one ? "it draws" : "they draw") +
                                 " exactly the correct picture in this state"};
    if (r.reveal) {
        const std::string x = fixed(r.reveal->rotateX, 0), y = fixed(r.reveal->rotateY, 0);
        out.push_back("to check for " + std::string(one ? "it" : "them") + " too, take a screenshot at rotations " + x + ", " + y +
                      " (from the start: " + core::keyPresses(*r.reveal) + ") and check it with --rotate-x " + x +
                      " --rotate-y " + y);
    }
    return out;
}

// The mistakes that explain the picture: the best, then those that draw the same picture here.
std::vector<core::Mistake> candidates(const core::CheckResult& r) {
    std::vector<core::Mistake> out{r.mistake};
    out.insert(out.end(), r.alsoFits.begin(), r.alsoFits.end());
    return out;
}

// The choices the sheet leaves open that were found, where they differ from lightlab's: the
// rotations (not given), the size, an ellipsoid's a and b, "object colour 0, 0.8, 0 (lightlab's
// 0, 1, 0)".
std::string choicesFound(const core::Found& f) {
    std::string out;
    if (!f.rotationsGiven)
        out = "rotations " + shortNumber(f.rotateX) + ", " + shortNumber(f.rotateY) +
              " (found, not given: any of the rotations that draw this picture; the mistakes that depend on the rotation, "
              "normal-matrix, eye-space, radians and rotation-order, cannot be told this way: give --rotate-x and --rotate-y "
              "to check them)";
    if (f.scale != 1.0f && !f.scaleGiven)
        out += std::string(out.empty() ? "" : "; ") + "your object is " + shortNumber(f.scale) +
               " times the size of lightlab's (a cube " + shortNumber(2.0 * f.scale) +
               " wide where lightlab's is 2; the sheet leaves it to you: --object-scale " + shortNumber(f.scale) + " draws it)";
    if (f.shapeFound)
        out += std::string(out.empty() ? "" : "; ") + "your ellipsoid has a = " + shortNumber(f.eggA) + ", b = " +
               shortNumber(f.eggB) + " (lightlab's are the sheet's example 1.3, 0.7: --egg-a " + shortNumber(f.eggA) +
               " --egg-b " + shortNumber(f.eggB) + " draws it)";
    if (f.objectColorGiven || f.objectColor == f.sceneObjectColor) return out;
    return out + (out.empty() ? "" : "; ") + "object colour " + colourText(f.objectColor) + " (lightlab's " +
           colourText(f.sceneObjectColor) + "; the sheet leaves it to you)";
}

std::string jsonNumber(double v, int digits) {
    if (!std::isfinite(v)) return "null";
    std::string text = fixed(v, digits);
    while (text.find('.') != std::string::npos && (text.back() == '0' || text.back() == '.')) {
        const bool point = text.back() == '.';
        text.pop_back();
        if (point) break;
    }
    return text;
}

}  // namespace

std::string foundText(const core::CheckResult& r) {
    const core::Found& f = r.found;
    const int pictureWidth = f.pictureWidth, pictureHeight = f.pictureHeight;
    std::string line;
    if (f.x == 0 && f.y == 0 && f.width == pictureWidth && f.height == pictureHeight)
        line += "the drawing fills the picture, " + std::to_string(f.width) + " x " + std::to_string(f.height);
    else
        line += "the drawing is the " + std::to_string(f.width) + " x " + std::to_string(f.height) + " area at (" +
                std::to_string(f.x) + ", " + std::to_string(f.y) + ") of the " + std::to_string(pictureWidth) + " x " +
                std::to_string(pictureHeight) + " picture";
    line += "; background " + colour(f.background) + "; field of view " + fixed(f.fovy, 2) + " degrees" +
            (f.fovy == 45.0 ? " (lightlab's)" : f.fovy == f.sceneFovy ? " (the scene's --zoom)" : "") + (f.flipped ? "; upside down (a glReadPixels without the flip)" : "");
    if (f.shiftX || f.shiftY) line += "; moved by " + std::to_string(f.shiftX) + ", " + std::to_string(f.shiftY) + " pixels";
    if (const std::string c = choicesFound(f); !c.empty()) line += "; " + c;
    if (f.lossy) line += "; a JPEG (its compression's noise allowed: " + std::to_string(f.tolerance) + "/255, edges left out)";
    return line;
}

std::string checkMessage(const core::CheckResult& r) {
    std::string m;
    switch (r.verdict) {
        case core::Verdict::NotTheScene: return "not a picture of this scene: " + r.reason;
        case core::Verdict::Correct: m = "right"; break;
        case core::Verdict::Mistake: {
            const std::vector<core::Mistake> all = candidates(r);
            m = all.size() == 1 ? "not right: the mistake is " : "not right: one of " + std::to_string(all.size()) +
                                                                     " mistakes that draw this same picture here: ";
            for (std::size_t i = 0; i < all.size(); ++i) {
                const core::MistakeText& t = core::mistakeText(all[i]);
                m += (i ? "; or " : "") + std::string(core::mistakeName(all[i])) + " (" + std::string(t.what) + "; change: " +
                     std::string(t.fix) + (all.size() > 1 ? "; look at " + std::string(t.look) : "") + ")";
            }
            break;
        }
        case core::Verdict::Unexplained:
            m = "not right, and no known mistake explains it: compare your picture with lightlab's where they differ "
                "(the differences' picture, -o DIFF.png)";
            if (r.mistake != core::Mistake::None) m += "; the closest is " + mistakeLabel(r) + ", which fits " + percent(r.mistakeFit.within) + " of the pixels";
            break;
    }
    if (const std::string c = choicesFound(r.found); !c.empty()) m += "; found: " + c;
    for (const std::string& h : hiddenSentences(r)) m += "; " + h;
    return m;
}

std::string checkReport(const std::string& file, const core::CheckResult& r, const std::string& diffPath, bool wantedDiff) {
    std::ostringstream out;
    const std::string name = core::escaped(file);
    const std::string within = percent(r.correct.within) + " of the object's " + thousands(r.correct.pixels) +
                               " pixels are within " + std::to_string(r.found.tolerance) + "/255 of lightlab's picture";
    const std::string mean = "mean difference " + fixed(r.correct.meanError, 1) + "/255";
    switch (r.verdict) {
        case core::Verdict::NotTheScene:
            out << name << ": not a picture of this scene: " << r.reason << "\n";
            if (wantedDiff) out << "  no differences' picture: there is nothing of the scene to compare\n";
            return out.str();
        case core::Verdict::Correct:
            out << name << ": right. " << within << ".\n";
            break;
        case core::Verdict::Mistake: {
            out << name << ": not right. " << within << " (" << mean << ").\n";
            const std::vector<core::Mistake> all = candidates(r);
            const auto explain = [&](core::Mistake m, const std::string& indent) {
                const core::MistakeText& t = core::mistakeText(m);
                out << indent << "where: " << t.sheet << ".\n" << indent << "change: " << t.fix << ".\n";
                if (all.size() > 1) out << indent << "look at: " << t.look << ".\n";
            };
            if (all.size() == 1) {
                out << "  the mistake: " << mistakeLabel(r) << ": " << core::mistakeText(r.mistake).what << ".\n";
                explain(r.mistake, "  ");
            } else {
                out << "  one of " << all.size() << " mistakes that draw this same picture here; which one it is, the "
                    << "picture cannot tell: look in your program for each.\n";
                for (std::size_t i = 0; i < all.size(); ++i) {
                    out << "  " << i + 1 << ". " << (i == 0 ? mistakeLabel(r) : std::string(core::mistakeName(all[i]))) << ": "
                        << core::mistakeText(all[i]).what << ".\n";
                    explain(all[i], "     ");
                }
            }
            out << "  with " << (all.size() == 1 ? "that mistake " : "these mistakes ") << percent(r.mistakeFit.within)
                << " of the pixels fit (mean difference " << fixed(r.mistakeFit.meanError, 1) << "/255), against "
                << percent(r.correct.within) << " for the correct picture.\n";
            break;
        }
        case core::Verdict::Unexplained:
            out << name << ": not right. " << within << " (" << mean << ").\n";
            if (r.mistake != core::Mistake::None)
                out << "  no known mistake explains it well: the closest, " << mistakeLabel(r) << ", fits "
                    << percent(r.mistakeFit.within) << " of the pixels.\n";
            else
                out << "  it differs from lightlab's picture, but not as any known mistake would: look at where it differs"
                    << (diffPath.empty() ? " (-o DIFF.png draws it)" : "") << ".\n";
            if (r.found.outline < OUTLINE_OF_THE_SCENE)
                out << "  its outline agrees with the scene's in only " << percent(r.found.outline)
                    << ": are the stage, object and rotation those your program draws?\n";
            break;
    }
    for (const std::string& h : hiddenSentences(r)) out << "  " << h << ".\n";
    out << "  found: " << foundText(r) << "\n";
    if (!diffPath.empty()) out << "  differences: " << core::escaped(diffPath) << " (yours | lightlab's"
                               << (r.diff.width == 4 * r.found.width ? " | the mistake's" : "") << " | differences in red)\n";
    return out.str();
}

std::string checkJson(const std::string& file, const core::CheckResult& r, const std::string& diffPath) {
    static constexpr const char* VERDICTS[] = {"correct", "mistake", "unexplained", "not-the-scene"};
    const bool scene = r.verdict != core::Verdict::NotTheScene;
    const bool found = scene || r.found.width > 0;
    const core::Found& f = r.found;
    std::ostringstream out;
    out << "{\"file\":" << core::jsonString(file, true) << ",\"correct\":" << (r.verdict == core::Verdict::Correct ? "true" : "false")
        << ",\"verdict\":\"" << VERDICTS[int(r.verdict)] << "\",\"mistake\":"
        << (r.verdict == core::Verdict::Mistake ? core::jsonString(core::mistakeName(r.mistake), false) : "null")
        << ",\"variant\":" << (r.verdict == core::Verdict::Mistake && !r.variant.empty() ? core::jsonString(r.variant, false) : "null")
        << ",\"also_fits\":[";
    for (std::size_t i = 0; r.verdict == core::Verdict::Mistake && i < r.alsoFits.size(); ++i)
        out << (i ? "," : "") << core::jsonString(core::mistakeName(r.alsoFits[i]), false);
    out << "],\"within\":" << (scene ? jsonNumber(r.correct.within, 4) : "null")
        << ",\"mean_error\":" << (scene ? jsonNumber(r.correct.meanError, 2) : "null") << ",\"closest\":"
        << (scene && r.mistake != core::Mistake::None ? core::jsonString(core::mistakeName(r.mistake), false) : "null")
        << ",\"mistake_within\":" << (scene && r.mistake != core::Mistake::None ? jsonNumber(r.mistakeFit.within, 4) : "null")
        << ",\"mistake_mean_error\":"
        << (scene && r.mistake != core::Mistake::None ? jsonNumber(r.mistakeFit.meanError, 2) : "null")
        << ",\"pixels\":" << r.correct.pixels;
    if (found)
        out << ",\"background\":[" << int(f.background[0]) << "," << int(f.background[1]) << "," << int(f.background[2])
            << "],\"size\":[" << f.width << "," << f.height << "],\"area\":[" << f.x << "," << f.y << "," << f.width << ","
            << f.height << "]";
    else
        out << ",\"background\":null,\"size\":null,\"area\":null";
    if (scene || f.outline > 0.0)
        out << ",\"fovy\":" << jsonNumber(f.fovy, 3) << ",\"flipped\":" << (f.flipped ? "true" : "false") << ",\"shift\":["
            << f.shiftX << "," << f.shiftY << "],\"outline\":" << jsonNumber(f.outline, 4);
    else
        out << ",\"fovy\":null,\"flipped\":null,\"shift\":null,\"outline\":null";
    out << ",\"candidates\":[";
    for (std::size_t i = 0; r.verdict == core::Verdict::Mistake && i < candidates(r).size(); ++i) {
        const core::Mistake m = candidates(r)[i];
        const core::MistakeText& t = core::mistakeText(m);
        out << (i ? "," : "") << "{\"mistake\":" << core::jsonString(core::mistakeName(m), false)
            << ",\"what\":" << core::jsonString(t.what, false) << ",\"where\":" << core::jsonString(t.sheet, false)
            << ",\"change\":" << core::jsonString(t.fix, false) << ",\"look\":" << core::jsonString(t.look, false) << "}";
    }
    out << "],\"hidden\":[";
    for (std::size_t i = 0; scene && i < r.hidden.size(); ++i)
        out << (i ? "," : "") << core::jsonString(core::mistakeName(r.hidden[i]), false);
    out << "],\"reveal\":";
    if (scene && r.reveal)
        out << "{\"rotate_x\":" << jsonNumber(r.reveal->rotateX, 1) << ",\"rotate_y\":" << jsonNumber(r.reveal->rotateY, 1)
            << ",\"keys\":" << core::jsonString(core::keyPresses(*r.reveal), false) << "}";
    else
        out << "null";
    out << ",\"found\":";
    if (scene)
        out << "{\"rotate_x\":{\"value\":" << jsonNumber(f.rotateX, 3) << ",\"given\":" << (f.rotationsGiven ? "true" : "false")
            << "},\"rotate_y\":{\"value\":" << jsonNumber(f.rotateY, 3) << ",\"given\":" << (f.rotationsGiven ? "true" : "false") << "},\"object_color\":{\"value\":[" << jsonNumber(f.objectColor.r, 3)
            << "," << jsonNumber(f.objectColor.g, 3) << "," << jsonNumber(f.objectColor.b, 3) << "],\"given\":"
            << (f.objectColorGiven ? "true" : "false") << ",\"lightlab\":[" << jsonNumber(f.sceneObjectColor.r, 3) << ","
            << jsonNumber(f.sceneObjectColor.g, 3) << "," << jsonNumber(f.sceneObjectColor.b, 3)
            << "]},\"scale\":{\"value\":" << jsonNumber(f.scale, 3) << ",\"given\":" << (f.scaleGiven ? "true" : "false")
            << "},\"egg_a\":{\"value\":" << jsonNumber(f.eggA, 3) << ",\"given\":" << (f.shapeFound ? "false" : "true")
            << "},\"egg_b\":{\"value\":" << jsonNumber(f.eggB, 3) << ",\"given\":" << (f.shapeFound ? "false" : "true") << "},\"fovy\":{\"value\":" << jsonNumber(f.fovy, 3)
            << ",\"given\":" << (f.fovyGiven ? "true" : "false") << "},\"jpeg\":" << (f.lossy ? "true" : "false")
            << ",\"tolerance\":" << f.tolerance << "}";
    else
        out << "null";
    out << ",\"scene\":" << (scene ? "true" : "false") << ",\"message\":" << core::jsonString(checkMessage(r), false)
        << ",\"diff\":" << (diffPath.empty() ? "null" : core::jsonString(diffPath, true)) << "}";
    return out.str();
}

std::string checkErrorJson(const std::string& file, const std::string& error) {
    // The keys of every other line, each null (so that a script reads every line the same way).
    return "{\"file\":" + core::jsonString(file, true) +
           ",\"correct\":false,\"verdict\":\"error\",\"mistake\":null,\"variant\":null,\"also_fits\":[],"
           "\"within\":null,\"mean_error\":null,\"closest\":null,\"mistake_within\":null,\"mistake_mean_error\":null,"
           "\"pixels\":0,\"background\":null,\"size\":null,\"area\":null,\"fovy\":null,\"flipped\":null,\"shift\":null,"
           "\"outline\":null,\"candidates\":[],\"hidden\":[],\"reveal\":null,\"found\":null,\"scene\":false,\"message\":" +
           core::jsonString(error, false) + ",\"diff\":null}";
}

}  // namespace lightlab::app
