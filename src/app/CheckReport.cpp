#include "app/CheckReport.h"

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

// What was found beside lightlab's conventions, in one line.
std::string foundLine(const core::CheckResult& r) {
    const core::Found& f = r.found;
    const int pictureWidth = f.pictureWidth, pictureHeight = f.pictureHeight;
    std::string line = "  found: ";
    if (f.x == 0 && f.y == 0 && f.width == pictureWidth && f.height == pictureHeight)
        line += "the drawing fills the picture, " + std::to_string(f.width) + " x " + std::to_string(f.height);
    else
        line += "the drawing is the " + std::to_string(f.width) + " x " + std::to_string(f.height) + " area at (" +
                std::to_string(f.x) + ", " + std::to_string(f.y) + ") of the " + std::to_string(pictureWidth) + " x " +
                std::to_string(pictureHeight) + " picture";
    line += "; background " + colour(f.background) + "; field of view " + fixed(f.fovy, 2) + " degrees" +
            (f.fovy == 45.0 ? " (lightlab's)" : f.fovy == f.sceneFovy ? " (the scene's --zoom)" : "") + (f.flipped ? "; upside down (a glReadPixels without the flip)" : "");
    if (f.shiftX || f.shiftY) line += "; moved by " + std::to_string(f.shiftX) + ", " + std::to_string(f.shiftY) + " pixels";
    return line + "\n";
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

std::string checkReport(const std::string& file, const core::CheckResult& r, int tolerance, const std::string& diffPath,
                        bool wantedDiff) {
    std::ostringstream out;
    const std::string name = core::escaped(file);
    const std::string within = percent(r.correct.within) + " of the object's " + thousands(r.correct.pixels) +
                               " pixels are within " + std::to_string(tolerance) + "/255 of lightlab's picture";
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
            const core::MistakeText& t = core::mistakeText(r.mistake);
            out << name << ": not right. " << within << " (" << mean << ").\n"
                << "  the mistake: " << mistakeLabel(r) << ": " << t.what << ".\n"
                << "  where: " << t.sheet << ".\n"
                << "  change: " << t.fix << ".\n"
                << "  with that mistake " << percent(r.mistakeFit.within) << " of the pixels fit (mean difference "
                << fixed(r.mistakeFit.meanError, 1) << "/255), against " << percent(r.correct.within)
                << " for the correct picture.\n";
            if (!r.alsoFits.empty()) {
                out << "  these give the same picture here, so it may be one of them instead:";
                for (core::Mistake m : r.alsoFits) out << " " << core::mistakeName(m) << (m == r.alsoFits.back() ? "" : ",");
                out << "\n";
            }
            break;
        }
        case core::Verdict::Unexplained:
            out << name << ": not right. " << within << " (" << mean << ").\n";
            if (r.mistake != core::Mistake::None)
                out << "  no known mistake explains it well: the closest, " << mistakeLabel(r) << ", fits "
                    << percent(r.mistakeFit.within) << " of the pixels.\n";
            else
                out << "  no known mistake explains it better than the correct picture: see where it differs"
                    << (diffPath.empty() ? " with -o DIFF.png" : "") << ".\n";
            if (r.found.outline < OUTLINE_OF_THE_SCENE)
                out << "  its outline agrees with the scene's in only " << percent(r.found.outline)
                    << ": are the stage, object and rotation those your program draws?\n";
            break;
    }
    out << foundLine(r);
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
    out << ",\"scene\":" << (scene ? "true" : "false") << ",\"message\":" << core::jsonString(r.reason, false)
        << ",\"diff\":" << (diffPath.empty() ? "null" : core::jsonString(diffPath, true)) << "}";
    return out.str();
}

std::string checkErrorJson(const std::string& file, const std::string& error) {
    // The keys of every other line, each null (so that a script reads every line the same way).
    return "{\"file\":" + core::jsonString(file, true) +
           ",\"correct\":false,\"verdict\":\"error\",\"mistake\":null,\"variant\":null,\"also_fits\":[],"
           "\"within\":null,\"mean_error\":null,\"closest\":null,\"mistake_within\":null,\"mistake_mean_error\":null,"
           "\"pixels\":0,\"background\":null,\"size\":null,\"area\":null,\"fovy\":null,\"flipped\":null,\"shift\":null,"
           "\"outline\":null,\"scene\":false,\"message\":" +
           core::jsonString(error, false) + ",\"diff\":null}";
}

}  // namespace lightlab::app
