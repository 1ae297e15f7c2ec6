// Pattern files: every preset loads; every error names its line and column and what was expected.
#include "io/PatternFile.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace lightlab;

namespace {

std::string errorOf(const std::string& text) {
    try {
        io::parsePattern(text, "p.toml");
    } catch (const io::PatternError& e) {
        return e.what();
    }
    return "";
}

const char* const HEADER = "name = \"t\"\nbackground = \"#102030\"\n[[layer]]\ncolor = [1, 1, 1]\n";

}  // namespace

TEST(PatternFile, EveryPresetLoads) {
    const auto names = io::patternPresetNames();
    EXPECT_GE(names.size(), 7u);  // classic and at least six regional styles
    for (const std::string& name : names) {
        const io::Pattern p = io::loadPattern(name);
        EXPECT_EQ(p.name, name);
        EXPECT_FALSE(p.ornament.layers.empty()) << name;
        EXPECT_LE(p.ornament.layers.size(), std::size_t(core::MAX_MOTIFS)) << name;
        EXPECT_FALSE(p.description.empty()) << name;
        EXPECT_TRUE(p.notes.empty()) << name << ": " << (p.notes.empty() ? "" : p.notes[0]);  // lightest first
    }
}

TEST(PatternFile, EveryPresetMotifStaysInsideItsRange) {
    // The shader skips a motif outside core::motifRange: the range must hold every point the
    // motif covers, for every motif the presets use (radii on the default egg: up to 0.95).
    for (const std::string& name : io::patternPresetNames())
        for (const core::Motif& m : io::loadPattern(name).ornament.layers) {
            const glm::vec2 range = core::motifRange(m, 2.6f);
            for (int i = 0; i <= 500; ++i)
                for (int j = 0; j < 120; ++j)
                    for (float rho : {0.3f, 0.95f}) {
                        const float s = i / 500.0f, t = j / 120.0f;
                        if (core::motifCovers(m, s, t, rho, 2.6f)) {
                            ASSERT_TRUE(s >= range.x && s <= range.y) << name << ", kind " << int(m.kind) << ", s " << s;
                        }
                    }
        }
}

TEST(PatternFile, ParsesLayersInOrderWithTheirColours) {
    const io::Pattern p = io::parsePattern(std::string(HEADER) +
                                               "motifs = [ { kind = \"band\", s = 0.5, width = 0.02 },\n"
                                               "           { kind = \"dots\", s = 0.3, count = 8, radius = 0.1 } ]\n"
                                               "[[layer]]\ncolor = \"#ff8000\"\n"
                                               "motifs = [ { kind = \"star\", s = 0.7, count = 4, radius = 0.2, points = 8 } ]\n",
                                           "p.toml");
    ASSERT_EQ(p.ornament.layers.size(), 3u);
    EXPECT_EQ(p.ornament.background, glm::vec3(0x10, 0x20, 0x30) / 255.0f);
    EXPECT_EQ(p.ornament.layers[0].kind, core::MotifKind::Band);
    EXPECT_EQ(p.ornament.layers[0].params, glm::vec4(0.5f, 0.01f, 0, 0));  // width is stored as a half width
    EXPECT_EQ(p.ornament.layers[1].params, glm::vec4(0.3f, 8, 0.1f, 0));   // phase defaults to 0
    EXPECT_EQ(p.ornament.layers[1].color, glm::vec3(1));
    EXPECT_EQ(p.ornament.layers[2].color, glm::vec3(1.0f, 128 / 255.0f, 0.0f));
    EXPECT_EQ(p.ornament.layers[2].extra, glm::vec4(0.4f, 0, 0, 0));       // inner defaults to 0.4
}

TEST(PatternFile, SyntaxErrorsGiveLineAndColumn) {
    EXPECT_EQ(errorOf("name = \"t\"\nbackground = \n").rfind("p.toml:2:", 0), 0u) << errorOf("name = \"t\"\nbackground = \n");
}

TEST(PatternFile, TheClassicFileIsTheDefaultOrnament) {
    // patterns/classic.toml, the file a user copies, is exactly the pisanka stage's default.
    const io::Pattern classic = io::loadPattern("classic");
    EXPECT_EQ(classic.ornament, core::defaultOrnament());
    const std::vector<std::string> names = io::patternPresetNames();
    EXPECT_EQ(names.front(), "classic");
    EXPECT_EQ(std::count(names.begin(), names.end(), "classic"), 1);
}

TEST(PatternFile, CharactersBeyondAsciiInStringsAreKeptAndPlacesStayTheFiles) {
    // toml++ gets ASCII only (its 3.3 reaches undefined behaviour on some other characters): in a
    // basic string each becomes its \u escape, which parses back to the same text.
    const std::string name = "pisanka \xc5\x82\xc3\xb3" "d\xc5\xba \xf0\x9f\xa5\x9a";  // "pisanka łódź" and an egg
    const io::Pattern p = io::parsePattern("name = \"" + name + "\"  # \xc3\xb3\n" + std::string(HEADER).substr(11) +
                                               "motifs = [ { kind = \"band\", s = 0.5, width = 0.1 } ]\n",
                                           "p.toml");
    EXPECT_EQ(p.name, name);
    // An error after such a character on its line names the file's column, not the escaped text's.
    EXPECT_EQ(errorOf("x = \"\xc3\xb3\xc3\xb3\" y = 1\n").rfind("p.toml:1:10: ", 0), 0u) << errorOf("x = \"\xc3\xb3\xc3\xb3\" y = 1\n");
    EXPECT_NE(errorOf("x = '\xc3\xb3'\n").find("p.toml:1:6: a character beyond ASCII in a 'literal' string"), std::string::npos);
    EXPECT_NE(errorOf("x = \"\xff\"\n").find("p.toml:1:6: a byte that is not UTF-8"), std::string::npos);
    // After a time value toml++ tests the next character for whitespace: never one beyond ASCII.
    EXPECT_NE(errorOf("e = 07:32:15\"\xef\xbb\xa7\"\n").find("p.toml:1:"), std::string::npos);
}

TEST(PatternFile, TheDyeOrderNoteNumbersLayersAsTheFileDoes) {
    // Two layers of the same grey, then a white one: it is layer 3 that is lighter than layer 2.
    const io::Pattern p = io::parsePattern(
        "background = \"#000000\"\n"
        "[[layer]]\ncolor = \"#404040\"\nmotifs = [{kind = \"band\", s = 0.5, width = 0.1}]\n"
        "[[layer]]\ncolor = \"#404040\"\nmotifs = [{kind = \"band\", s = 0.3, width = 0.1}]\n"
        "[[layer]]\ncolor = \"#ffffff\"\nmotifs = [{kind = \"band\", s = 0.7, width = 0.1}]\n",
        "p.toml");
    ASSERT_EQ(p.notes.size(), 1u);
    EXPECT_EQ(p.notes[0].rfind("layer 3 is lighter than layer 2", 0), 0u) << p.notes[0];
}

TEST(PatternFile, ValueErrorsGiveLineColumnAndWhatIsExpected) {
    const std::string e = errorOf(std::string(HEADER) + "motifs = [ { kind = \"dots\", s = 0.5, count = 8, radius = -1 } ]\n");
    EXPECT_EQ(e, "p.toml:5:58: layer 1, motif 1 (dots): 'radius' must be a number > 0 and at most 100, got -1");
}

TEST(PatternFile, ReportsEveryKindOfMistake) {
    const std::string motif = std::string(HEADER) + "motifs = [ ";
    struct Case { std::string text, expected; };
    for (const Case& c : std::vector<Case>{
             {motif + "{ kind = \"spiral\" } ]\n", "p.toml:5:21: layer 1, motif 1: 'kind' must be one of band, meridians"},
             {motif + "{ kind = \"band\", s = 0.5 } ]\n", "p.toml:5:12: layer 1, motif 1 (band): 'width' is missing"},
             {motif + "{ kind = \"band\", s = 0.5, width = 0.1, colour = 1 } ]\n",
              "p.toml:5:51: layer 1, motif 1 (band): unknown key 'colour', expected kind, s, width"},
             {motif + "{ kind = \"dots\", s = 0.5, count = 2.5, radius = 0.1 } ]\n",
              "p.toml:5:46: layer 1, motif 1 (dots): 'count' must be a whole number in [1, 1000000], got 2.5"},
             {motif + "{ kind = \"band\", s = 2, width = 0.1 } ]\n", "'s' must be a number in [0, 1]"},
             {motif + "{ kind = \"band\", s = \"half\", width = 0.1 } ]\n", "'s' must be a number in [0, 1]"},
             {motif + "{ kind = \"pine\", from = 0.6, to = 0.2, count = 4, width = 0.01, needle = 0.1, spacing = 0.05 } ]\n",
              "'from' must be less than 'to'"},
             {motif + "1 ]\n", "layer 1, motif 1 must be an inline table"},
             {"name = \"t\"\n[[layer]]\ncolor = \"white\"\nmotifs = []\n", "'background' is missing"},
             {"background = \"#000000\"\n", "no [[layer]] tables"},
             {"background = \"#00000\"\n[[layer]]\ncolor = \"#ffffff\"\n", "p.toml:1:14: 'background' must be \"#rrggbb\""},
             {"background = \"#000000\"\n[[layer]]\ncolor = [1, 2, 0]\nmotifs = [{kind=\"band\", s=0.5, width=0.1}]\n",
              "p.toml:3:13: layer 1: 'color': component 2 (green) must be a number in [0, 1], got 2"},
             {"background = \"#000000\"\n[[layer]]\ncolor = \"#ffffff\"\n", "layer 1: 'motifs' must be a non-empty array"},
             {"background = \"#000000\"\nlayers = 3\n", "unknown key 'layers'"},
         }) {
        const std::string e = errorOf(c.text);
        EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e << "\nfor:\n" << c.text;
    }
}

TEST(PatternFile, NotesADyeLighterThanTheOneBefore) {
    const io::Pattern p = io::parsePattern("background = \"#ffffff\"\n[[layer]]\ncolor = \"#202020\"\n"
                                           "motifs = [ { kind = \"band\", s = 0.5, width = 0.1 } ]\n",
                                           "p.toml");
    ASSERT_EQ(p.notes.size(), 1u);
    EXPECT_NE(p.notes[0].find("the background is lighter than layer 1"), std::string::npos) << p.notes[0];
}

TEST(PatternFile, AtMostTheShadersMotifs) {
    std::string text = std::string(HEADER) + "motifs = [\n";
    for (int i = 0; i <= core::MAX_MOTIFS; ++i) text += "{ kind = \"band\", s = 0.5, width = 0.01 },\n";
    text += "]\n";
    EXPECT_NE(errorOf(text).find("too many motifs: at most 32"), std::string::npos) << errorOf(text);
}

TEST(PatternFile, LoadsAFileAndRejectsUnknownNames) {
    const auto path = std::filesystem::temp_directory_path() / ("lightlab-pattern-" + std::to_string(getpid()) + ".toml");
    std::ofstream(path) << HEADER << "motifs = [ { kind = \"wave\", s = 0.5, amplitude = 0.1, count = 3, width = 0.02 } ]\n";
    const io::Pattern p = io::loadPattern(path.string());
    EXPECT_EQ(p.name, "t");
    EXPECT_EQ(p.ornament.layers.at(0).kind, core::MotifKind::Wave);
    std::filesystem::remove(path);
    EXPECT_THROW(io::loadPattern("no-such-preset"), io::PatternError);
    EXPECT_THROW(io::loadPattern(path.string()), io::PatternError);  // gone now: cannot read
}
