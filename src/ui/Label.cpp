#include "ui/Label.h"

#include "core/Text.h"
#include "ui/Fonts.h"

#include <algorithm>
#include <cmath>
#include <imgui.h>
#include <vector>

namespace lightlab::ui {
namespace {

// The embedded font, built once for the process (no ImGui context needed).
struct Font {
    ImFontAtlas atlas;
    ImFont* font = nullptr;
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    Font() {
        font = addFont(atlas, 13.0f, true);
        atlas.GetTexDataAsAlpha8(&pixels, &width, &height);
    }
};
const Font& font() {
    static const Font f;
    return f;
}

// The glyphs of a UTF-8 text, one a character; '?' for a byte that is no UTF-8 or a control
// character, the font's fallback (U+FFFD) for a character it lacks.
std::vector<const ImFontGlyph*> glyphs(std::string_view text) {
    std::vector<const ImFontGlyph*> out;
    for (std::size_t i = 0; i < text.size();) {
        char32_t code = 0;
        const std::size_t length = core::utf8Character(text, i, code);
        if (length == 0 || code < 32 || (code >= 127 && code < 160) || code > 0xFFFF) code = '?';
        out.push_back(font().font->FindGlyph(ImWchar(code)));
        i += length == 0 ? 1 : length;
    }
    return out;
}

}  // namespace

int labelHeight(int scale) { return int(std::ceil(font().font->FontSize)) * scale; }

int labelWidth(std::string_view text, int scale) {
    float width = 0.0f;
    for (const ImFontGlyph* g : glyphs(text)) width += g->AdvanceX;
    return int(std::ceil(width)) * scale;
}

void drawLabel(core::Image& image, int x, int y, std::string_view text, int scale, int clipLeft, int clipRight,
               std::array<std::uint8_t, 3> color) {
    clipLeft = std::max(clipLeft, 0);
    clipRight = std::min(clipRight, image.width);
    const Font& f = font();
    float pen = 0.0f;
    for (const ImFontGlyph* g : glyphs(text)) {
        // The glyph's texels in the atlas, and where they go (font pixels, from the pen).
        const int u0 = int(std::lround(g->U0 * f.width)), v0 = int(std::lround(g->V0 * f.height));
        const int u1 = int(std::lround(g->U1 * f.width)), v1 = int(std::lround(g->V1 * f.height));
        const int gx = int(std::lround(pen + g->X0)), gy = int(std::lround(g->Y0));
        for (int v = v0; v < v1; ++v)
            for (int u = u0; u < u1; ++u) {
                const int alpha = f.pixels[std::size_t(v) * std::size_t(f.width) + std::size_t(u)];
                if (alpha == 0) continue;
                for (int sy = 0; sy < scale; ++sy)
                    for (int sx = 0; sx < scale; ++sx) {
                        const int px = x + (gx + u - u0) * scale + sx, py = y + (gy + v - v0) * scale + sy;
                        if (px < clipLeft || py < 0 || px >= clipRight || py >= image.height) continue;
                        std::uint8_t* p = image.pixels.data() + (std::size_t(py) * std::size_t(image.width) + std::size_t(px)) * 4;
                        for (int k = 0; k < 4; ++k)
                            p[k] = std::uint8_t((p[k] * (255 - alpha) + (k < 3 ? color[std::size_t(k)] : 255) * alpha + 127) / 255);
                    }
            }
        pen += g->AdvanceX;
    }
}

}  // namespace lightlab::ui
