// The catalogues (core/Translate): the language chosen as gettext chooses it, messages filled in
// and translated, the Polish plural forms, and numbers that do not change with the locale.
#include "core/EmbeddedCatalogues.h"
#include "core/NumberText.h"
#include "core/Translate.h"

#include <clocale>
#include <cstdio>
#include <gtest/gtest.h>
#include <map>
#include <string>

namespace lightlab::core {
namespace {

// The language for a set of variables, none other set.
std::string languageFor(std::map<std::string, std::string> variables) {
    return languageFromEnvironment([&](const char* name) -> const char* {
        const auto found = variables.find(name);
        return found == variables.end() ? nullptr : found->second.c_str();
    });
}

// Restores English after a test that changes the language.
struct English {
    ~English() { setLanguage("en"); }
};

TEST(Translate, TheEnvironmentChoosesAsGettextDoes) {
    EXPECT_EQ(languageFor({}), "en");
    EXPECT_EQ(languageFor({{"LANG", "pl_PL.UTF-8"}}), "pl");
    EXPECT_EQ(languageFor({{"LANG", "pl_PL.UTF-8"}, {"LC_MESSAGES", "en_US.UTF-8"}}), "en");
    EXPECT_EQ(languageFor({{"LANG", "en_US.UTF-8"}, {"LC_MESSAGES", "pl_PL.UTF-8"}}), "pl");
    EXPECT_EQ(languageFor({{"LC_MESSAGES", "en_US.UTF-8"}, {"LC_ALL", "pl_PL.UTF-8"}}), "pl");
    EXPECT_EQ(languageFor({{"LANG", "pl_PL.UTF-8"}, {"LC_ALL", "C"}}), "en");
    // LANGUAGE's list comes first, its first language that lightlab speaks...
    EXPECT_EQ(languageFor({{"LANG", "en_US.UTF-8"}, {"LANGUAGE", "de:pl:en"}}), "pl");
    EXPECT_EQ(languageFor({{"LANG", "pl_PL.UTF-8"}, {"LANGUAGE", "en_GB:pl"}}), "en");
    // ... except where the locale is C or POSIX, where gettext ignores it.
    EXPECT_EQ(languageFor({{"LANG", "C"}, {"LANGUAGE", "pl"}}), "en");
    EXPECT_EQ(languageFor({{"LANG", "C.UTF-8"}, {"LANGUAGE", "pl"}}), "en");
    EXPECT_EQ(languageFor({{"LANGUAGE", "pl"}}), "en");
    // A language lightlab does not speak is English.
    EXPECT_EQ(languageFor({{"LANG", "de_DE.UTF-8"}}), "en");
    EXPECT_EQ(languageFor({{"LANG", "pl"}}), "pl");
    EXPECT_EQ(languageFor({{"LANG", "pl_PL@euro"}}), "pl");
}

TEST(Translate, ALanguageIsSetOnlyWhereThereIsACatalogue) {
    const English english;
    EXPECT_EQ(languages().front(), "en");
    ASSERT_TRUE(setLanguage("pl_PL.UTF-8"));
    EXPECT_EQ(language(), "pl");
    EXPECT_FALSE(setLanguage("xx"));
    EXPECT_EQ(language(), "pl");
    EXPECT_TRUE(setLanguage("en"));
    EXPECT_EQ(tr("must be %s"), "must be %s");
}

TEST(Translate, PolishMessagesAndTheirPlaceholders) {
    const English english;
    ASSERT_TRUE(setLanguage("pl"));
    EXPECT_EQ(tr("must be %s"), "musi być: %s");
    EXPECT_EQ(fill(tr(", got %s"), {"'11'"}), ", podano '11'");
    // A message with no translation is itself.
    EXPECT_EQ(tr("no such message in any catalogue"), "no such message in any catalogue");
    EXPECT_EQ(trc("no such context", "must be %s"), "must be %s");
}

TEST(Translate, FillPutsTheValuesInTheirPlaces) {
    EXPECT_EQ(fill("%s needs %s", {"--a", "b"}), "--a needs b");
    EXPECT_EQ(fill("%2$s, then %1$s", {"one", "two"}), "two, then one");
    EXPECT_EQ(fill("100%% of %s", {"x"}), "100% of x");
    EXPECT_EQ(fill("%s and %s", {"only"}), "only and %s");  // a missing value is not made up
    EXPECT_EQ(fill("%d %x %", {"v"}), "%d %x %");
    EXPECT_EQ(fill("%s", {"%s"}), "%s");  // a value is never read as a format
}

TEST(Translate, PolishPluralFormsAndTheCatalogueSayTheSame) {
    const int expected[][2] = {{0, 2}, {1, 0}, {2, 1}, {4, 1}, {5, 2}, {11, 2}, {12, 2}, {14, 2}, {21, 2},
                               {22, 1}, {25, 2}, {101, 2}, {102, 1}, {112, 2}, {1000, 2}, {1022, 1}};
    for (const auto& [n, form] : expected) EXPECT_EQ(pluralForm("pl", n), form) << n;
    EXPECT_EQ(pluralForm("en", 1), 0);
    EXPECT_EQ(pluralForm("en", 2), 1);
    // The rule pluralForm implements is the one po/pl.po's header states.
    const char* po = embeddedCatalogue("pl.po");
    ASSERT_NE(po, nullptr);
    EXPECT_NE(std::string(po).find("Plural-Forms: nplurals=3; plural=(n==1 ? 0 : n%10>=2 && n%10<=4 && (n%100<10 || n%100>=20) ? 1 : 2);"),
              std::string::npos);
}

// lightlab never calls setlocale; but were the process's locale Polish (a program it is part of,
// a library), its numbers must still be read and written with a decimal point.
TEST(Translate, NumbersUnderAPolishLocaleKeepTheirPoint) {
    ASSERT_NE(std::setlocale(LC_ALL, "pl_PL.UTF-8"), nullptr)
        << "the locale pl_PL.UTF-8 is not installed (bash scripts/deps.sh generates it)";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", 0.5);
    EXPECT_STREQ(text, "0,5");  // the locale is in force: the C library writes a comma
    EXPECT_EQ(decimalNumber("0.5"), 0.5);
    EXPECT_EQ(decimalNumber("-1.25e-3"), -1.25e-3);
    EXPECT_FALSE(decimalNumber("0,5"));
    EXPECT_EQ(shortestNumber(0.5, true), "0.5");
    EXPECT_EQ(shortestNumber(0.1f, false), "0.1");
    EXPECT_EQ(shortestNumber(1234.5678, true), "1234.5678");
    std::setlocale(LC_ALL, "C");
}

}  // namespace
}  // namespace lightlab::core
