// OpenGL 3.3 core entry points, linked directly from glvnd's libOpenGL (GL_GLEXT_PROTOTYPES).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
