#pragma once
// The one font of the panel and the figures' labels: Dear ImGui's own ProggyClean for ASCII and
// Latin-1 (so that English text is drawn as it always was), with the letters of the other
// languages (Polish: ą ć ę ł ń ś ź ż, Latin Extended-A), Greek, dashes, quotes and arrows merged
// in from DejaVu Sans, embedded (data/fonts/SOURCE.md): no system font is needed.
#include <imgui.h>
#include <span>

namespace lightlab::ui {

// data/fonts/DejaVuSans-lightlab.ttf's bytes (cmake/EmbedBinary.cmake).
std::span<const unsigned char> embeddedFont();

// Adds the font to `atlas` at `pixels` (ProggyClean's are 13) and returns it. `wholePixels`:
// ProggyClean as AddFontDefault() makes it (no oversampling, glyphs on whole pixels: the labels);
// otherwise as AddFontDefault(&config) does (the panel, at any scale).
ImFont* addFont(ImFontAtlas& atlas, float pixels, bool wholePixels);

// The code points the font has beyond ProggyClean's, as Dear ImGui's ranges (pairs, 0-ended).
const ImWchar* mergedRanges();

}  // namespace lightlab::ui
