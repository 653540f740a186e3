// What a map technique's resolve writes outside a light's reach (reach_rect.hpp), without
// its map: 0 on a surface (out of the light's reach: unlit), 1 on the background, as the
// resolve's own surface_visibility() and main write there. One full-screen draw writes up
// to kMaxReachFillOutputs outputs at once (the draw buffers the caller bound), so a batch
// fills all its lights' outside in one pass.
//
// Context rule: draw() runs inside a plugin call, with the caller's framebuffer, viewport,
// scissor and colour masks bound (the state scope restores what draw() binds: program,
// VAO, texture units 0-1 and their samplers). The GL objects live as long as the ReachFill.
#pragma once

#include "gl/objects.hpp"
#include "plugin/screen_frame.hpp"
#include "shadow/reach_rect.hpp"

#include <antumbra/plugin.h>

#include <string>

namespace antumbra::shadow {

constexpr int kMaxReachFillOutputs = 8;

class ReachFill {
public:
    // Draws a full-screen triangle writing the value to fragment outputs 0 .. 7 (what is
    // not bound to a draw buffer is dropped). False with `error` when the program does not
    // build.
    bool draw(const GladGLContext& gl, const antumbra_plugin_frame& frame, std::string& error);
    // The same over the frame's viewport outside `rect` (inside it): up to four scissored
    // draws, counted in `draws`. Leaves the scissor box at the last band drawn.
    bool draw_outside(const GladGLContext& gl, const antumbra_plugin_frame& frame, const PixelRect& rect, int& draws,
                      std::string& error);

private:
    gl::Program program_;
    plugin::ScreenFrame frame_;
    gl::VertexArray empty_vao_;
};

}  // namespace antumbra::shadow
