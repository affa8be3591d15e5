#pragma once
// OpenGL through OSMesa: libOSMesa exports the whole GL API, so prototypes are enough.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
