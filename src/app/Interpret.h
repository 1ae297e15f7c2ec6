#pragma once
// The command line's rules: what was given (Given), checked and read into a CommandLine: the
// scene (a scene file, then the options, in the table's order), each command's own options, the
// files it reads and writes, and the notes for what changes nothing. No CLI11 here: Options.cpp
// wires it and hands over what it split.
#include "app/Given.h"
#include "app/Options.h"

#include <string>
#include <vector>

namespace lightlab::app {

// ", got 'TEXT'", for messages.
std::string got(const std::string& text);
// A command's options read into its CommandLine; throws UsageError.
CommandLine interpret(Command command, const Given& o);
// check's screenshots (at least one; each that is no picture is said when it is read, and the
// others still checked) and its -o: a .png for one screenshot, a folder (that exists) for several.
void checkFiles(CommandLine& c, const std::vector<std::string>& files);
// `lightlab eggs`'s options (empty: not given) read into its CommandLine.
CommandLine interpretEggs(const std::string& search, const std::string& sort, const std::string& format,
                          const std::string& plot);

}  // namespace lightlab::app
