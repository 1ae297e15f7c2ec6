#pragma once
// The subcommands. Each returns the exit status; runtime failures throw std::runtime_error
// (main prints them and exits 1).
#include "app/Options.h"

#include <string>

namespace lightlab::app {

int runView(const CommandLine& c);
int runRender(const CommandLine& c);
int runExport(const CommandLine& c);
int runProbe(const CommandLine& c);

// The window's title: "lightlab | STAGE | ambient A | rotate X, Y | OBJECT, NORMALS normals", then
// an egg's parameters and a pattern where there are any, then only where they differ from the
// sheet's: "| specular K_S MODEL, shininess ALPHA" (k_s > 0), "| fragment shading" or "| vertex
// shading" (vertex, or a light past the sheet's), "| gamma G" (G != 1), "| terms ambient,specular"
// (not all three).
std::string windowTitle(const core::SceneState& s);

}  // namespace lightlab::app
