#pragma once
// What the fuzz targets hold every outcome to: a message is one printable line of at most
// MAX_MESSAGE bytes; an ornament that was accepted is one the program can draw. A broken rule
// prints what broke it (escaped) and aborts, which libFuzzer records as a crash.
#include "core/LightSpec.h"
#include "core/Ornament.h"
#include "core/Parameters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace lightlab::fuzz {

constexpr std::size_t MAX_MESSAGE = 1000;

// `text` with every byte outside printable ASCII written as \n, \t, \\ or \xNN, cut after `limit`
// bytes: safe to print whatever it holds.
inline std::string escaped(std::string_view text, std::size_t limit = 300) {
    static const char HEX[] = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c == '\\') out += "\\\\";
        else if (c < 0x20 || c >= 0x7f) out += {'\\', 'x', HEX[c >> 4], HEX[c & 15]};
        else out += char(c);
    }
    if (text.size() > limit) out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

[[noreturn]] inline void fail(std::string_view rule, std::string_view detail) {
    std::fprintf(stderr, "\nlightlab fuzz: %.*s: '%s'\n", int(rule.size()), rule.data(), escaped(detail).c_str());
    std::fflush(stderr);
    std::abort();
}

// Why `message` is not one printable line, or nullptr. Beyond bytes below 0x20 and 0x7f it must
// be valid UTF-8 without C1 controls (U+0080..U+009F: U+009B is an 8-bit terminal escape).
inline const char* messageProblem(std::string_view message) {
    if (message.empty()) return "an empty message";
    if (message.size() > MAX_MESSAGE) return "a message longer than 1000 bytes";
    for (std::size_t i = 0; i < message.size();) {
        const auto c = static_cast<unsigned char>(message[i]);
        if (c < 0x20 || c == 0x7f) return "a message with a control byte (below 0x20 or 0x7f)";
        if (c < 0x80) {
            ++i;
            continue;
        }
        const std::size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
        if (n == 0 || i + n > message.size()) return "a message that is not UTF-8";
        unsigned code = c & (0x7f >> n);
        for (std::size_t k = 1; k < n; ++k) {
            const auto d = static_cast<unsigned char>(message[i + k]);
            if ((d & 0xc0) != 0x80) return "a message that is not UTF-8";
            code = (code << 6) | (d & 0x3f);
        }
        const unsigned least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < least[n] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff))
            return "a message that is not UTF-8";
        if (code <= 0x9f) return "a message with a C1 control character (U+0080..U+009F)";
        i += n;
    }
    return nullptr;
}

inline void checkMessage(std::string_view what, std::string_view message) {
    if (const char* problem = messageProblem(message)) fail(std::string(what) + ": " + problem, message);
}

inline bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }
inline bool unitColor(const glm::vec3& c) {
    return finite(c) && c.x >= 0 && c.x <= 1 && c.y >= 0 && c.y <= 1 && c.z >= 0 && c.z <= 1;
}

// An accepted ornament: at most MAX_MOTIFS motifs of known kinds, every number finite, colours in
// [0, 1]; and drawn on the CPU on a grid over a default-sized egg (2.6 long, 1.9 across, the
// poles included) it gives colours in [0, 1], layers that exist and finite ranges, with UBSan
// watching every conversion on the way.
// Every value an accepted state holds passes its own row's check, from the tables: each
// parameter the state gives (core::parameters()) and each field of each light
// (core::lightFields()), so that a range changed in its row is the range the fuzzers hold to.
inline void checkRows(const core::SceneState& s) {
    for (const core::Parameter& p : core::parameters()) {
        if (!p.get || p.type == core::ParameterType::Path || p.type == core::ParameterType::Name) continue;
        std::optional<core::ParameterValue> value = p.get(s);
        if (!value) continue;
        try {
            core::checkParameter(p, *value);
        } catch (const core::ParameterError& e) {
            fail("an accepted state whose value breaks its row", std::string(p.name) + " " + e.what());
        }
    }
    for (const core::LightSource& light : s.lights)
        for (const core::LightField& f : core::lightFields()) {
            if (!(f.kinds & (1u << unsigned(light.kind)))) continue;
            core::ParameterValue value = f.get(light);
            try {
                core::checkLightField(f, value);
            } catch (const core::ParameterError& e) {
                fail("an accepted light whose field breaks its row", std::string(f.name) + " " + e.what());
            }
        }
}

inline void checkOrnament(const core::Ornament& o, std::string_view where) {
    const std::string w(where);
    if (o.layers.size() > std::size_t(core::MAX_MOTIFS)) fail(w + ": more motifs than MAX_MOTIFS", std::to_string(o.layers.size()));
    if (!unitColor(o.background)) fail(w + ": a background colour outside [0, 1] or not finite", "");
    for (std::size_t i = 0; i < o.layers.size(); ++i) {
        const core::Motif& m = o.layers[i];
        const std::string motif = w + ": motif " + std::to_string(i + 1);
        if (int(m.kind) < int(core::MotifKind::Band) || int(m.kind) > int(core::MotifKind::Scatter))
            fail(motif + ": an unknown kind", std::to_string(int(m.kind)));
        if (!finite(m.params) || !finite(m.extra))
            fail(motif + ": a number that is not finite as a float (params, extra)", "");
        if (!unitColor(m.color)) fail(motif + ": a colour outside [0, 1] or not finite", "");
        const glm::vec2 range = core::motifRange(m, 2.6f);
        if (std::isnan(range.x) || std::isnan(range.y)) fail(motif + ": motifRange is NaN", "");
    }
    constexpr int S = 9, T = 8;
    for (int i = 0; i < S; ++i) {
        const float s = float(i) / float(S - 1);
        const float rho = 0.95f * std::sqrt(std::max(0.0f, 1.0f - (2.0f * s - 1.0f) * (2.0f * s - 1.0f)));
        for (int j = 0; j < T; ++j) {
            const float t = (float(j) + 0.37f) / float(T);
            const glm::vec3 c = core::ornamentColor(o, s, t, rho, 2.6f);
            if (!unitColor(c)) fail(w + ": ornamentColor outside [0, 1] or not finite", "");
            const int layer = core::coveringLayer(o, s, t, rho, 2.6f);
            if (layer < -1 || layer >= int(o.layers.size())) fail(w + ": coveringLayer out of range", std::to_string(layer));
        }
    }
}

}  // namespace lightlab::fuzz
