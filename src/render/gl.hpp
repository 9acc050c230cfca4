// OpenGL through OSMesa only: libOSMesa exports every gl* entry point, so the prototypes are
// declared directly and no loader (and never libGL) is linked: two GL libraries in one process clash.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
