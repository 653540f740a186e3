// The GL objects every shadow map is made of besides its texture: a depth-only
// framebuffer over it, and the comparison sampler lookups read it with.
#pragma once

#include "gl/objects.hpp"

namespace antumbra::shadow {

// Attaches `texture` (level 0; every face of a cube map, i.e. layered) as the only
// attachment of `fbo`. False when the framebuffer is incomplete.
bool attach_depth_only(const GladGLContext& gl, GLuint fbo, GLuint texture);

// Binds `fbo` for drawing depth over a resolution^2 map (every layer of a layered one):
// viewport 0, GL_ZERO_TO_ONE clip depth, depth test and writes for the convention, scissor
// index 0 off (a host's scissor would clip the clear), and, unless `clear` is false (the
// caller clears only the layers it draws), clears it to "nothing there". The caller's
// state guard restores all of it.
void begin_depth_pass(const GladGLContext& gl, GLuint fbo, int resolution, bool reversed_depth, bool clear = true);

// Nearest, non-comparing: for lookups that read a map's stored values and compare them
// themselves (the cube's per-texel references, the horizon band).
gl::Sampler make_nearest_sampler(const GladGLContext& gl);

// Bilinear depth comparison (GL_COMPARE_REF_TO_TEXTURE with `func`); `wrap` for S and T,
// `border` the depth read outside the map when wrap is GL_CLAMP_TO_BORDER.
gl::Sampler make_compare_sampler(const GladGLContext& gl, GLenum func, GLenum wrap, float border = 1.0f);

}  // namespace antumbra::shadow
