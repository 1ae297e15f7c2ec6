#pragma once
// The files a command writes, held against the files it reads: no output may be one of the
// inputs (the same name, another spelling, a hard or symbolic link to it, or a name that check's
// folder of differences would make), refused before any work is done.
#include "app/Options.h"

#include <string>
#include <vector>

namespace lightlab::app {

// check's differences' pictures, one a screenshot (empty names where no -o is given): the file
// -o names for one screenshot; for several, or an -o that is a folder, NAME-check.png in it,
// NAME-check-2.png for a name already taken.
std::vector<std::string> differencePaths(const std::vector<std::string>& screenshots, const std::string& output);

// Throws UsageError when a file the command line writes is a file it reads.
void refuseOutputsOverInputs(const CommandLine& c);

}  // namespace lightlab::app
