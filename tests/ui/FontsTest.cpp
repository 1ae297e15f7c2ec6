// The panel's and the labels' font has a glyph of its own for every character of every catalogue
// (no fallback box where a Polish letter stands), draws English exactly as ProggyClean alone did,
// and the figures' labels read UTF-8.
#include "core/EmbeddedCatalogues.h"
#include "core/Image.h"
#include "core/Text.h"
#include "ui/Fonts.h"
#include "ui/Label.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <set>
#include <string>

using namespace lightlab;

namespace {

struct Atlas {
    ImFontAtlas atlas;
    ImFont* font;
    // The labels' (whole pixels) or the panel's at scale 2 (26 pixels), merged or ProggyClean alone.
    Atlas(bool merged, bool labels) {
        ImFontConfig config;
        config.SizePixels = 26.0f;
        font = merged ? ui::addFont(atlas, labels ? 13.0f : 26.0f, labels) : labels ? atlas.AddFontDefault() : atlas.AddFontDefault(&config);
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        atlas.GetTexDataAsAlpha8(&pixels, &w, &h);
    }
};

TEST(Fonts, EveryCharacterOfEveryCatalogueHasItsOwnGlyph) {
    const Atlas a(true, true);
    const auto names = core::embeddedCatalogueNames();
    ASSERT_FALSE(names.empty());
    for (std::string_view name : names) {
        const std::string_view po = core::embeddedCatalogue(name);
        std::set<char32_t> missing;
        std::size_t letters = 0;
        for (std::size_t i = 0; i < po.size();) {
            char32_t code = 0;
            const std::size_t length = core::utf8Character(po, i, code);
            ASSERT_GT(length, 0u) << name << " is not UTF-8 at byte " << i;
            i += length;
            if (code < 32) continue;
            letters += code > 127;
            if (code > 0xFFFF || !a.font->FindGlyphNoFallback(ImWchar(code))) missing.insert(code);
        }
        EXPECT_TRUE(missing.empty()) << name << ": " << missing.size() << " characters without a glyph, the first U+"
                                     << std::hex << int(*missing.begin());
        EXPECT_GT(letters, 100u) << name << " has hardly any letter beyond ASCII: is it translated?";
    }
    for (char32_t c : std::u32string(U"ąćęłńóśźżĄĆĘŁŃÓŚŹŻ–„”…"))
        EXPECT_NE(a.font->FindGlyphNoFallback(ImWchar(c)), nullptr) << int(c);
}

TEST(Fonts, EnglishIsDrawnAsProggyCleanAloneDrawsIt) {
  for (bool labels : {true, false}) {
    SCOPED_TRACE(labels ? "labels" : "panel");
    const Atlas merged(true, labels), proggy(false, labels);
    EXPECT_EQ(merged.font->FontSize, proggy.font->FontSize);
    for (ImWchar c = 32; c < 256; ++c) {
        const ImFontGlyph* m = merged.font->FindGlyphNoFallback(c);
        const ImFontGlyph* p = proggy.font->FindGlyphNoFallback(c);
        ASSERT_EQ(m == nullptr, p == nullptr) << int(c);
        if (!m) continue;
        EXPECT_EQ(m->AdvanceX, p->AdvanceX) << int(c);
        EXPECT_EQ(m->X0, p->X0) << int(c);
        EXPECT_EQ(m->Y1, p->Y1) << int(c);
        EXPECT_EQ(m->U1 - m->U0 > 0, p->U1 - p->U0 > 0) << int(c);
    }
    // A clipped text still ends in ProggyClean's own ellipsis.
    EXPECT_EQ(merged.font->EllipsisChar, proggy.font->EllipsisChar);
  }
}

TEST(Fonts, LabelsDrawPolishLetters) {
    // Each letter draws something, and not the fallback's mark: ą and a differ, and ł is no '?'.
    const auto draw = [](std::string_view text) {
        core::Image image;
        image.width = 64, image.height = 24;
        image.pixels.assign(std::size_t(image.width * image.height * 4), 0);
        ui::drawLabel(image, 2, 2, text, 1, 0, image.width, {255, 255, 255});
        return image.pixels;
    };
    const auto blank = draw("");
    for (std::string_view letter : {"ą", "ć", "ę", "ł", "ń", "ó", "ś", "ź", "ż", "Ż", "Ł"}) {
        EXPECT_NE(draw(letter), blank) << letter;
        EXPECT_NE(draw(letter), draw("?")) << letter;
        EXPECT_NE(draw(letter), draw("\xEF\xBF\xBD")) << letter;  // U+FFFD, the font's fallback
    }
    EXPECT_NE(draw("ą"), draw("a"));
    EXPECT_GT(ui::labelWidth("ł", 1), 0);
    EXPECT_EQ(ui::labelWidth("ą", 1), ui::labelWidth("\xC4\x85", 1));
}

}  // namespace
