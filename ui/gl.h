// The one way ui/ reaches OpenGL: core-profile prototypes, resolved by linking libGL (glvnd
// exports every core entry point, so no loader library is needed).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/glcorearb.h>
