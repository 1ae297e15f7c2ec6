#pragma once
// The messages in the reader's language, as GNU gettext gives them: English is the source and the
// default; each other language is a catalogue po/LANG.po, compiled into the program (and the page)
// at build time and read here. xgettext (scripts/update-po.sh) finds the messages by the names
// below: tr("..."), trc("context", "..."), trn("one", "many", n), and N_("...") / NC_("context",
// "...") for text in a table that is translated where it is shown (tr(row.help)).
//
// Only the messages change with the language. Numbers are read and written with a decimal point
// whatever the locale: nothing in lightlab calls setlocale, and the language is chosen from the
// environment's variables themselves (languageFromEnvironment), not from the C library's locale.
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::core {

// Marks a message in a table for xgettext, translated where it is shown.
constexpr const char* N_(const char* message) { return message; }
constexpr const char* NC_(const char*, const char* message) { return message; }

// The languages lightlab speaks: "en", then one per catalogue, e.g. {"en", "pl"}.
const std::vector<std::string>& languages();
// Makes `code` ("en", "pl", or a locale name such as "pl_PL.UTF-8") the language of every message;
// false (and nothing changed) where there is no catalogue for it.
bool setLanguage(std::string_view code);
// The language of the messages now: "en" unless setLanguage chose another.
const std::string& language();
// The language the environment asks for, as gettext reads it: the locale from LC_ALL, else
// LC_MESSAGES, else LANG; none or "C"/"POSIX" is English (LANGUAGE is then ignored, as gettext
// ignores it); otherwise the first of LANGUAGE's colon-separated list that lightlab speaks, else
// the locale's language, else English. `variable` reads one variable (std::getenv by default).
std::string languageFromEnvironment(const std::function<const char*(const char*)>& variable = {});

// The message in the current language (itself where the catalogue has none).
std::string tr(std::string_view message);
// The same message where one English word needs two translations: the context tells them apart.
std::string trc(std::string_view context, std::string_view message);
// The singular or plural form for n, in the current language's rule (Polish has three forms),
// with "%d" in it replaced by n.
std::string trn(std::string_view singular, std::string_view plural, long long n);

// `format` with its "%s" replaced by `args` in order, or "%1$s", "%2$s", ... by the one numbered
// (a translation may change their order); "%%" is "%".
std::string fill(std::string_view format, std::initializer_list<std::string_view> args);

// Which plural form of a catalogue for `language` n takes (0 the singular): the languages'
// Plural-Forms rules, as their catalogues' headers state them.
int pluralForm(std::string_view language, long long n);

}  // namespace lightlab::core
