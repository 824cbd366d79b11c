// The GL header of the renderer: libepoxy on the desktop (GL 3.3 core or
// GLES 3 through EGL), emscripten's GLES 3.0 (WebGL 2) in a browser build.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
// Desktop-only enums the passes name behind a GlApi::Desktop33 check.
#ifndef GL_PROGRAM_POINT_SIZE
#define GL_PROGRAM_POINT_SIZE 0x8642
#endif
#else
#include <epoxy/gl.h>
#endif
