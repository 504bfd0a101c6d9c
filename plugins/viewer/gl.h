// gl.h: OpenGL 3.3 core declarations. libOpenGL (glvnd) exports every core entry point and
// dispatches to whichever context is current, GLX (GLFW) or EGL, so no loader is needed.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
