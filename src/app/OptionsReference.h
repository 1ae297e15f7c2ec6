#pragma once
// The options reference in Markdown, generated from the tables: the scene's parameters
// (core::parameters()), the keys of a light (core::lightFields()) and the commands' own options
// (CommandTable). `lightlab help options` prints it; docs/options.md is its output, and a test
// fails when the file is stale.
#include <string>

namespace lightlab::app {

std::string optionsReference();

}  // namespace lightlab::app
