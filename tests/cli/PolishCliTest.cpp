// The messages the English tests check exactly, in Polish: the notes, check's verdicts (words,
// JSON, the class report), --help, and the language taken from the environment as gettext takes
// it. (The bad inputs in Polish: CliTest's CliBadInput.InPolishToo.)
#include "support/BinaryTest.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

using lightlab::test::Result;

class PolishCli : public lightlab::test::BinaryTest {
protected:
    // Runs with these environment variables (LANGUAGE, LC_ALL, LC_MESSAGES and LANG otherwise unset).
    Result withEnvironment(std::initializer_list<std::pair<const char*, const char*>> variables, const std::vector<std::string>& args) {
        for (const char* name : {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"}) unsetenv(name);
        for (const auto& [name, value] : variables) setenv(name, value, 1);
        const Result r = lightlab(args);
        for (const auto& [name, value] : variables) unsetenv(name);
        return r;
    }
    bool render(std::vector<std::string> args, const std::string& out) {
        args.insert(args.begin(), "render");
        args.insert(args.end(), {"-o", out});
        return lightlab(args).status == 0;
    }
};

TEST_F(PolishCli, TheNotes) {
    const Result r = lightlab({"--lang", "pl", "render", "--zoom", "2", "--zoom", "3", "--width", "64", "--height", "48", "-o", "x.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("lightlab: uwaga: --zoom podano 2 razy: liczy się ostatnia wartość, '3'"), std::string::npos) << r.err;
    const Result stl = lightlab({"export", "--lang", "pl", "--object", "pisanka", "--pattern", "hutsul", "--stacks", "8",
                                 "--slices", "8", "-o", "x.stl"});
    ASSERT_EQ(stl.status, 0) << stl.err;
    EXPECT_NE(stl.err.find("uwaga: --pattern nic tu nie zmienia: plik STL przechowuje sam kształt, bez kolorów"), std::string::npos)
        << stl.err;
    EXPECT_NE(stl.err.find("slicer odczyta jako 2.6 mm"), std::string::npos) << stl.err;  // the number as in English
}

TEST_F(PolishCli, CheckSaysItsVerdictsInPolish) {
    ASSERT_TRUE(render({"--rotate-x", "20", "--rotate-y", "30"}, "right.png"));
    ASSERT_TRUE(render({"--rotate-x", "20", "--rotate-y", "30", "--mistake", "rotation-order"}, "wrong.png"));
    Result r = lightlab({"--lang", "pl", "check", "right.png", "--rotate-x", "20", "--rotate-y", "30"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("right.png: poprawnie. 100.0% z 45 500 pikseli obiektu"), std::string::npos) << r.out;
    r = lightlab({"--lang", "pl", "check", "wrong.png", "--rotate-x", "20", "--rotate-y", "30", "-o", "diff.png"});
    EXPECT_EQ(r.status, 1) << r.err;
    for (const char* words : {"wrong.png: niepoprawnie.", "błąd: rotation-order: obie rotacje są mnożone w odwrotnej kolejności",
                              "gdzie: instrukcja 1.1", "poprawka: napisz rotate(rotate(I, rot_x, X), rot_y, Y)",
                              "różnice: diff.png (twój | lightlab | z błędem | różnice na czerwono)"})
        EXPECT_NE(r.out.find(words), std::string::npos) << words << "\n" << r.out;
    // JSON: the keys and the codes as in English, the words in Polish.
    r = lightlab({"--lang", "pl", "check", "--json", "wrong.png", "--rotate-x", "20", "--rotate-y", "30"});
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["verdict"], "mistake");
    EXPECT_EQ(j["mistake"], "rotation-order");
    EXPECT_NE(j["message"].get<std::string>().find("niepoprawnie"), std::string::npos) << j.dump();
    // The class report: a Polish page, its verdict codes English for scripts.
    std::filesystem::create_directories(mDir / "class" / "ania");
    std::filesystem::copy_file(mDir / "wrong.png", mDir / "class" / "ania" / "mine.png");
    r = lightlab({"--lang", "pl", "check", "class", "--rotate-x", "20", "--rotate-y", "30", "--report", "class.html", "--csv", "class.csv"});
    std::ifstream html(mDir / "class.html");
    std::stringstream page;
    page << html.rdbuf();
    EXPECT_NE(page.str().find("<html lang=\"pl\">"), std::string::npos);
    EXPECT_NE(page.str().find("data-verdict=\"mistake\""), std::string::npos);
    std::ifstream csv(mDir / "class.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("student,", 0), 0u) << header;  // the columns as in English
}

TEST_F(PolishCli, HelpInPolish) {
    const Result r = lightlab({"--lang", "pl", "help", "render"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* words : {"Użycie: render [OPCJE]", "Opcje:", "-h,--help                   wypisuje tę pomoc i kończy",
                              "--ambient A                 A_l, intensywność światła otaczającego źródła światła 0",
                              "liczba z przedziału [-10, 10] (domyślnie 0.5)"})
        EXPECT_NE(r.out.find(words), std::string::npos) << words << "\n" << r.out.substr(0, 600);
    EXPECT_EQ(r.out.find("Options:"), std::string::npos) << "a heading left in English";
}

TEST_F(PolishCli, TheLanguageFromTheEnvironmentAsGettextReadsIt) {
    const std::vector<std::string> bad{"render", "--ambient", "11", "-o", "x.png"};
    const std::string polish = "lightlab: --ambient musi być: liczba z przedziału [-10, 10], podano '11'\n";
    const std::string english = "lightlab: --ambient must be a number in [-10, 10], got '11'\n";
    EXPECT_EQ(withEnvironment({{"LANG", "pl_PL.UTF-8"}}, bad).err, polish);
    EXPECT_EQ(withEnvironment({{"LC_ALL", "pl_PL.UTF-8"}, {"LANG", "en_US.UTF-8"}}, bad).err, polish);
    EXPECT_EQ(withEnvironment({{"LC_MESSAGES", "pl_PL.UTF-8"}}, bad).err, polish);
    EXPECT_EQ(withEnvironment({{"LANGUAGE", "pl"}, {"LANG", "en_US.UTF-8"}}, bad).err, polish);
    EXPECT_EQ(withEnvironment({{"LANGUAGE", "pl"}, {"LANG", "C"}}, bad).err, english);  // C: LANGUAGE ignored
    EXPECT_EQ(withEnvironment({{"LANG", "pl_PL.UTF-8"}, {"LC_ALL", "C"}}, bad).err, english);
    EXPECT_EQ(withEnvironment({}, bad).err, english);
    // --lang over the environment, before or after the command; a language lightlab lacks refused.
    std::vector<std::string> chosen = bad;
    chosen.insert(chosen.begin() + 1, {"--lang", "en"});
    EXPECT_EQ(withEnvironment({{"LANG", "pl_PL.UTF-8"}}, chosen).err, english);
    chosen = bad;
    chosen.push_back("--lang=pl");
    EXPECT_EQ(lightlab(chosen).err, polish);
    const Result unknown = lightlab({"--lang", "de", "render", "-o", "x.png"});
    EXPECT_EQ(unknown.status, 2);
    EXPECT_EQ(unknown.err, "lightlab: --lang must be one of en, pl or auto, got 'de'\n");
    EXPECT_EQ(filesLeft(), 0u);
}

}  // namespace
