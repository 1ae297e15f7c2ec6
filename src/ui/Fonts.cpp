#include "ui/Fonts.h"

#include <cmath>

namespace lightlab::ui {

const ImWchar* mergedRanges() {
    static const ImWchar ranges[] = {
        0x0100, 0x017F,  // Latin Extended-A
        0x0391, 0x03C9,  // Greek
        0x2010, 0x2027,  // dashes, quotes, bullets, the ellipsis
        0x2030, 0x2033,  // per mille, primes
        0x2190, 0x2193,  // arrows
        0x2212, 0x2212,  // minus
        0x2248, 0x2248, 0x2260, 0x2260, 0x2264, 0x2265,
        0xFFFD, 0xFFFD,  // the replacement character, drawn for a character no font has
        0,
    };
    return ranges;
}

ImFont* addFont(ImFontAtlas& atlas, float pixels, bool wholePixels) {
    ImFontConfig proggy;
    proggy.SizePixels = pixels;
    if (wholePixels) proggy.OversampleH = proggy.OversampleV = 1, proggy.PixelSnapH = true;
    // ProggyClean's own ellipsis (U+0085) where a clipped text ends, as before DejaVu's U+2026 came.
    proggy.EllipsisChar = 0x0085;
    ImFont* font = atlas.AddFontDefault(&proggy);
    ImFontConfig merged;
    merged.MergeMode = true;
    merged.FontDataOwnedByAtlas = false;  // the embedded bytes stay where they are
    merged.PixelSnapH = true;
    merged.OversampleH = 1;
    // DejaVu's letters on ProggyClean's base line (11 pixels down of its 13, DejaVu's 10), each as
    // wide as ProggyClean's (7 of 13 pixels, a monospaced font), centred in it.
    merged.GlyphOffset.y = std::round(pixels / 13.0f);
    merged.GlyphMinAdvanceX = merged.GlyphMaxAdvanceX = std::round(7.0f * pixels / 13.0f);
    const std::span<const unsigned char> ttf = embeddedFont();
    atlas.AddFontFromMemoryTTF(const_cast<unsigned char*>(ttf.data()), int(ttf.size()), std::round(pixels), &merged, mergedRanges());
    return font;
}

}  // namespace lightlab::ui
