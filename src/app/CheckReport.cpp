#include "app/CheckReport.h"

#include "core/CheckHidden.h"
#include "core/Text.h"
#include "core/Translate.h"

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

// 45,500: the thousands apart, as the language writes them.
std::string thousands(std::size_t n) {
    std::string digits = std::to_string(n), out;
    // TRANSLATORS: between a number's thousands; Polish writes 45 500 (45,500 would read as 45.5).
    const std::string separator = core::trc("thousands separator", ",");
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += separator;
        out += digits[i];
    }
    return out;
}

std::string colour(const std::array<std::uint8_t, 3>& c) {
    return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
}

std::string mistakeLabel(const core::CheckResult& r) {
    std::string label(core::mistakeName(r.mistake));
    if (!r.variant.empty()) label.append(" (").append(core::tr(r.variant)).append(")");  // Check.cpp marks it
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
    for (std::size_t i = 0; i + 1 < ms.size(); ++i) out.append(i == 0 ? "" : ", ").append(core::mistakeName(ms[i]));
    if (ms.empty()) return out;
    return out.empty() ? std::string(core::mistakeName(ms.back())) : core::fill(core::tr("%s and %s"), {out, core::mistakeName(ms.back())});
}

// What this state cannot show, and the state that would: a sentence each (empty where nothing hides).
std::vector<std::string> hiddenSentences(const core::CheckResult& r) {
    if (r.hidden.empty()) return {};
    const auto count = (long long)r.hidden.size();
    std::vector<std::string> out{core::fill(core::trn("this picture cannot tell %s from right: it draws exactly the correct picture in this state",
                                                      "this picture cannot tell %s from right: they draw exactly the correct picture in this state",
                                                      count),
                                            {names(r.hidden)})};
    if (r.reveal) {
        const std::string x = fixed(r.reveal->rotateX, 0), y = fixed(r.reveal->rotateY, 0);
        out.push_back(core::fill(core::trn("to check for it too, take a screenshot at rotations %s, %s (from the start: %s) and "
                                           "check it with --rotate-x %s --rotate-y %s",
                                           "to check for them too, take a screenshot at rotations %s, %s (from the start: %s) and "
                                           "check it with --rotate-x %s --rotate-y %s",
                                           count),
                                 {x, y, core::keyPresses(*r.reveal), x, y}));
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
        out = core::fill(core::tr("rotations %s, %s (found, not given: any of the rotations that draw this picture; the mistakes "
                                  "that depend on the rotation, normal-matrix, eye-space, radians and rotation-order, cannot "
                                  "be told this way: give --rotate-x and --rotate-y to check them)"),
                         {shortNumber(f.rotateX), shortNumber(f.rotateY)});
    if (f.scale != 1.0f && !f.scaleGiven)
        out.append(out.empty() ? "" : "; ")
            .append(core::fill(core::tr("your object is %s times the size of lightlab's (a cube %s wide where lightlab's is 2; "
                                        "the sheet leaves it to you: --object-scale %s draws it)"),
                               {shortNumber(f.scale), shortNumber(2.0 * f.scale), shortNumber(f.scale)}));
    if (f.shapeFound)
        out.append(out.empty() ? "" : "; ")
            .append(core::fill(core::tr("your ellipsoid has a = %s, b = %s (lightlab's are the sheet's example 1.3, 0.7: "
                                        "--egg-a %s --egg-b %s draws it)"),
                               {shortNumber(f.eggA), shortNumber(f.eggB), shortNumber(f.eggA), shortNumber(f.eggB)}));
    if (f.objectColorGiven || f.objectColor == f.sceneObjectColor) return out;
    return out.append(out.empty() ? "" : "; ")
        .append(core::fill(core::tr("object colour %s (lightlab's %s; the sheet leaves it to you)"),
                           {colourText(f.objectColor), colourText(f.sceneObjectColor)}));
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
        line = core::fill(core::tr("the drawing fills the picture, %s x %s"), {std::to_string(f.width), std::to_string(f.height)});
    else
        line = core::fill(core::tr("the drawing is the %s x %s area at (%s, %s) of the %s x %s picture"),
                          {std::to_string(f.width), std::to_string(f.height), std::to_string(f.x), std::to_string(f.y),
                           std::to_string(pictureWidth), std::to_string(pictureHeight)});
    line.append("; ").append(core::fill(core::tr("background %s"), {colour(f.background)}));
    const std::string fovy = fixed(f.fovy, 2);
    line.append("; ").append(f.fovy == 45.0 ? core::fill(core::tr("field of view %s degrees (lightlab's)"), {fovy})
                             : f.fovy == f.sceneFovy ? core::fill(core::tr("field of view %s degrees (the scene's --zoom)"), {fovy})
                                                     : core::fill(core::tr("field of view %s degrees"), {fovy}));
    if (f.flipped) line.append("; ").append(core::tr("upside down (a glReadPixels without the flip)"));
    if (f.shiftX || f.shiftY)
        line.append("; ").append(core::fill(core::tr("moved by %s, %s pixels"), {std::to_string(f.shiftX), std::to_string(f.shiftY)}));
    if (const std::string c = choicesFound(f); !c.empty()) line.append("; ").append(c);
    if (f.lossy)
        line.append("; ").append(
            core::fill(core::tr("a JPEG (its compression's noise allowed: %s/255, edges left out)"), {std::to_string(f.tolerance)}));
    return line;
}

std::string checkMessage(const core::CheckResult& r) {
    std::string m;
    switch (r.verdict) {
        case core::Verdict::NotTheScene: return core::fill(core::tr("not a picture of this scene: %s"), {r.reason});
        case core::Verdict::Correct: m = core::trc("verdict", "right"); break;
        case core::Verdict::Mistake: {
            const std::vector<core::Mistake> all = candidates(r);
            std::string each;
            for (std::size_t i = 0; i < all.size(); ++i) {
                const core::MistakeText& t = core::mistakeText(all[i]);
                const std::string one =
                    all.size() > 1 ? core::fill(core::tr("%s (%s; change: %s; look at %s)"),
                                                {core::mistakeName(all[i]), core::tr(t.what), core::tr(t.fix), core::tr(t.look)})
                                   : core::fill(core::tr("%s (%s; change: %s)"), {core::mistakeName(all[i]), core::tr(t.what), core::tr(t.fix)});
                each = i == 0 ? one : core::fill(core::tr("%s; or %s"), {each, one});
            }
            m = all.size() == 1 ? core::fill(core::tr("not right: the mistake is %s"), {each})
                                : core::fill(core::tr("not right: one of %s mistakes that draw this same picture here: %s"),
                                             {std::to_string(all.size()), each});
            break;
        }
        case core::Verdict::Unexplained:
            m = r.mistake == core::Mistake::None
                    ? core::tr("not right, and no known mistake explains it: compare your picture with lightlab's where they "
                               "differ (the differences' picture, -o DIFF.png)")
                    : core::fill(core::tr("not right, and no known mistake explains it: compare your picture with lightlab's "
                                          "where they differ (the differences' picture, -o DIFF.png); the closest is %s, "
                                          "which fits %s of the pixels"),
                                 {mistakeLabel(r), percent(r.mistakeFit.within)});
            break;
    }
    if (const std::string c = choicesFound(r.found); !c.empty()) m.append("; ").append(core::fill(core::tr("found: %s"), {c}));
    for (const std::string& h : hiddenSentences(r)) m.append("; ").append(h);
    return m;
}

std::string checkReport(const std::string& file, const core::CheckResult& r, const std::string& diffPath, bool wantedDiff) {
    std::ostringstream out;
    const std::string name = core::escaped(file);
    const std::string within = core::fill(core::tr("%s of the object's %s pixels are within %s/255 of lightlab's picture"),
                                          {percent(r.correct.within), thousands(r.correct.pixels), std::to_string(r.found.tolerance)});
    const std::string mean = core::fill(core::tr("mean difference %s/255"), {fixed(r.correct.meanError, 1)});
    switch (r.verdict) {
        case core::Verdict::NotTheScene:
            out << name << ": " << core::fill(core::tr("not a picture of this scene: %s"), {r.reason}) << "\n";
            if (wantedDiff) out << "  " << core::tr("no differences' picture: there is nothing of the scene to compare") << "\n";
            return out.str();
        case core::Verdict::Correct:
            out << name << ": " << core::fill(core::tr("right. %s."), {within}) << "\n";
            break;
        case core::Verdict::Mistake: {
            out << name << ": " << core::fill(core::tr("not right. %s (%s)."), {within, mean}) << "\n";
            const std::vector<core::Mistake> all = candidates(r);
            const auto explain = [&](core::Mistake m, const std::string& indent) {
                const core::MistakeText& t = core::mistakeText(m);
                out << indent << core::fill(core::tr("where: %s."), {core::tr(t.sheet)}) << "\n"
                    << indent << core::fill(core::tr("change: %s."), {core::tr(t.fix)}) << "\n";
                if (all.size() > 1) out << indent << core::fill(core::tr("look at: %s."), {core::tr(t.look)}) << "\n";
            };
            if (all.size() == 1) {
                out << "  " << core::fill(core::tr("the mistake: %s: %s."), {mistakeLabel(r), core::tr(core::mistakeText(r.mistake).what)})
                    << "\n";
                explain(r.mistake, "  ");
            } else {
                out << "  "
                    << core::fill(core::tr("one of %s mistakes that draw this same picture here; which one it is, the picture "
                                           "cannot tell: look in your program for each."),
                                  {std::to_string(all.size())})
                    << "\n";
                for (std::size_t i = 0; i < all.size(); ++i) {
                    out << "  " << i + 1 << ". " << (i == 0 ? mistakeLabel(r) : std::string(core::mistakeName(all[i]))) << ": "
                        << core::tr(core::mistakeText(all[i]).what) << ".\n";
                    explain(all[i], "     ");
                }
            }
            out << "  "
                << core::fill(core::trn("with that mistake %s of the pixels fit (mean difference %s/255), against %s for the "
                                        "correct picture.",
                                        "with these mistakes %s of the pixels fit (mean difference %s/255), against %s for the "
                                        "correct picture.",
                                        (long long)all.size()),
                              {percent(r.mistakeFit.within), fixed(r.mistakeFit.meanError, 1), percent(r.correct.within)})
                << "\n";
            break;
        }
        case core::Verdict::Unexplained:
            out << name << ": " << core::fill(core::tr("not right. %s (%s)."), {within, mean}) << "\n";
            if (r.mistake != core::Mistake::None)
                out << "  "
                    << core::fill(core::tr("no known mistake explains it well: the closest, %s, fits %s of the pixels."),
                                  {mistakeLabel(r), percent(r.mistakeFit.within)})
                    << "\n";
            else
                out << "  "
                    << (diffPath.empty() ? core::tr("it differs from lightlab's picture, but not as any known mistake would: "
                                                    "look at where it differs (-o DIFF.png draws it).")
                                         : core::tr("it differs from lightlab's picture, but not as any known mistake would: "
                                                    "look at where it differs."))
                    << "\n";
            if (r.found.outline < OUTLINE_OF_THE_SCENE)
                out << "  "
                    << core::fill(core::tr("its outline agrees with the scene's in only %s: are the stage, object and rotation "
                                           "those your program draws?"),
                                  {percent(r.found.outline)})
                    << "\n";
            break;
    }
    for (const std::string& h : hiddenSentences(r)) out << "  " << h << ".\n";
    out << "  " << core::fill(core::tr("found: %s"), {foundText(r)}) << "\n";
    if (!diffPath.empty())
        out << "  "
            << core::fill(r.diff.width == 4 * r.found.width
                              ? core::tr("differences: %s (yours | lightlab's | the mistake's | differences in red)")
                              : core::tr("differences: %s (yours | lightlab's | differences in red)"),
                          {core::escaped(diffPath)})
            << "\n";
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
            << ",\"what\":" << core::jsonString(core::tr(t.what), false) << ",\"where\":" << core::jsonString(core::tr(t.sheet), false)
            << ",\"change\":" << core::jsonString(core::tr(t.fix), false) << ",\"look\":" << core::jsonString(core::tr(t.look), false) << "}";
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
