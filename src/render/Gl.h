#pragma once
// The OpenGL functions: natively OpenGL 3.3 core through libepoxy; in the browser (Emscripten)
// WebGL 2, which is OpenGL ES 3.0. The renderer uses only what both have.
#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <epoxy/gl.h>
#endif
