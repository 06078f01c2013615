#pragma once
// OpenGL 3.3 core declarations (docs/architecture.md section 9: prototypes from glcorearb.h,
// resolved by GLVND's libOpenGL for both EGL and GLX contexts; no loader).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
