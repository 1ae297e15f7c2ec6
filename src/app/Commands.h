#pragma once
// The subcommands. Each returns the exit status; runtime failures throw std::runtime_error
// (main prints them and exits 1).
#include "app/Explain.h"
#include "app/Options.h"

#include <string>

namespace lightlab::app {

int runView(const CommandLine& c);
int runRender(const CommandLine& c);
int runExport(const CommandLine& c);
int runProbe(const CommandLine& c);
// check: 0 every screenshot right, 1 one is not, 2 one is not a PNG.
int runCheck(const CommandLine& c);
int runEggs(const CommandLine& c);


}  // namespace lightlab::app
