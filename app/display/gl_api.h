#pragma once
// The OpenGL 3.3 core functions the display code calls, as plain prototypes.
// The display library picks no GL provider: the viewer links libGL (GLFW makes
// its context current), the headless test links OSMesa, and every call goes
// to whichever the program brings. Never link both into one program.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
