// Loading a private set of GL entry points through the host's get_proc_address.
#pragma once

#include <antumbra/antumbra.h>
#include <glad/gl.h>

#include <string>

namespace antumbra::gl {

// Loads the GL 4.5 core entry points (and the extensions glad was generated with) for the
// context current on this thread into `gl`. Returns false with a message when no context is
// current or it is older than OpenGL 4.5.
bool load(GladGLContext& gl, antumbra_get_proc_address_fn get_proc_address, void* user,
          std::string& error);

}  // namespace antumbra::gl
