// OpenGL 3.3 core for the viewer: the core profile's prototypes from Mesa/libglvnd's
// <GL/glcorearb.h>, called directly (libGL exports them; no loader). Include this before GLFW
// (which is told to include no GL header).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
