// Text laid out for the panel: the equation and the probe's lines wrapped to a width, between
// terms, never inside a number.
#include "core/Presentation.h"
#include "core/Text.h"

#include <gtest/gtest.h>

using namespace lightlab::core;

namespace {
float chars(std::string_view s) { return float(s.size()); }  // a monospaced measure: one unit a character

// Every number of `text` (a run of digits, points and minus signs) is whole on one of `lines`.
void expectNumbersWhole(const std::string& text, const std::vector<std::string>& lines) {
    std::string joined;
    for (const std::string& l : lines) joined += l + "\n";
    for (std::size_t i = 0; i < text.size();) {
        if (!std::isdigit(static_cast<unsigned char>(text[i]))) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.' || text[j] == 'e'))
            ++j;
        const std::string number = text.substr(i, j - i);
        bool found = false;
        for (const std::string& l : lines) found = found || l.find(number) != std::string::npos;
        EXPECT_TRUE(found) << "the number " << number << " is broken across lines:\n" << joined;
        i = j;
    }
}
}  // namespace

TEST(WrapText, BreaksBetweenTermsBeforeInsideBracketsAndNeverInsideANumber) {
    const std::string text = "C_m = (0.950, 0.750, 0.300), C_l = (1.000, 1.000, 1.000), A_l = 0.5, l = -L = (0.000, 1.000, 0.000)";
    const std::vector<std::string> lines = wrapText(text, 40.0f, chars);
    EXPECT_EQ(lines, (std::vector<std::string>{"C_m = (0.950, 0.750, 0.300),", "  C_l = (1.000, 1.000, 1.000),",
                                                "  A_l = 0.5,", "  l = -L = (0.000, 1.000, 0.000)"}));
    for (const std::string& l : lines) EXPECT_LE(l.size(), 40u) << l;
    // Narrower than a triple: inside the brackets, at a space, still never inside a number.
    const std::vector<std::string> narrow = wrapText(text, 14.0f, chars);
    for (const std::string& l : narrow) EXPECT_LE(l.size(), 14u) << l;
    expectNumbersWhole(text, narrow);
}

TEST(WrapText, KeepsTheTextsLinesAndIndentsAContinuedLineUnderItsOwn) {
    const std::vector<std::string> lines = wrapText("first line\n    d_0             max(0, dot(n, l)) = 0.195847\nlast", 30.0f, chars);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0], "first line");
    EXPECT_EQ(lines[1], "    d_0             max(0,");
    EXPECT_EQ(lines[2], "      dot(n, l)) = 0.195847");
    EXPECT_EQ(lines[3], "last");
    // A piece wider than the line stays whole; an empty text is no line; a short one is itself.
    EXPECT_EQ(wrapText("0.123456789 x", 5.0f, chars), (std::vector<std::string>{"0.123456789", "  x"}));
    EXPECT_TRUE(wrapText("", 10.0f, chars).empty());
    EXPECT_EQ(wrapText("short", 10.0f, chars), std::vector<std::string>{"short"});
}

// The panel's equation, for every stage, at the widths of a narrow and a wide panel.
TEST(WrapText, TheEquationOfEveryStageWrapsWhole) {
    for (int i = 0; i < STAGES; ++i) {
        const Stage stage = Stage(i);
        SceneState s;
        applyStage(s, stage);
        const std::string text = equationText(s);
        for (float width : {24.0f, 40.0f, 60.0f}) {
            const std::vector<std::string> lines = wrapText(text, width, chars);
            expectNumbersWhole(text, lines);
            for (const std::string& l : lines) EXPECT_LE(chars(l), width) << stageName(stage) << ": " << l;
        }
    }
}
