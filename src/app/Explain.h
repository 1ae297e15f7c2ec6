#pragma once
// The words the program says about a state, GL-free: the window's title and what `lightlab
// probe` prints for a pixel (the native window, the web page and the probe command share them).
#include "core/Mesh.h"
#include "core/SceneState.h"

#include <glm/vec3.hpp>
#include <ostream>
#include <string>

namespace lightlab::app {

// The window's title: "lightlab | STAGE | ambient A | rotate X, Y | OBJECT, NORMALS normals", then
// an egg's parameters and a pattern where there are any, then only where they differ from the
// sheet's: "| specular K_S MODEL, shininess ALPHA" (k_s > 0), "| fragment shading" or "| vertex
// shading" (vertex, or a light past the sheet's), "| gamma G" (G != 1), "| terms ambient,specular"
// (not all three).
std::string windowTitle(const core::SceneState& s);

// What `lightlab probe --at X,Y` prints for the pixel (x, y) of the state's picture, which holds
// `rendered` there, with the mesh the state draws.
void writeProbe(std::ostream& out, const core::SceneState& s, const core::Mesh& mesh, int x, int y, glm::vec3 rendered);

}  // namespace lightlab::app
