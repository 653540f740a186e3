// The screen pass of a map technique, in the order every technique runs it: begin() picks
// the program for the settings' filter, binds the host frame (ScreenFrame) and says
// whether a map exists; the technique then binds its map and sets its own uniforms;
// finish() sets the uniforms the shared GLSL reads from the settings and draws. A
// technique whose surface GLSL defines surface_in_reach() can instead split the pass
// (screen_split.hpp): begin_sort() gives the sort program, the technique sets its uniforms
// on it too, and finish_split() draws both passes.
#pragma once

#include "shadow/params.hpp"
#include "plugin/screen_frame.hpp"
#include "plugin/screen_split.hpp"
#include "shadow/screen_programs.hpp"

#include <antumbra/plugin.h>

#include <string>

namespace antumbra::shadow {

class ScreenPass {
public:
    // As ScreenPrograms: `lookup` is kGlslLookup2D or kGlslLookupCube, `surface` the
    // technique's surface_visibility() (glsl.hpp); both strings are static.
    ScreenPass(const char* lookup, const char* surface) : programs_(lookup, surface) {}

    // The program (of `variant`: ScreenPrograms::get) with the frame bound and u_has_map
    // set; 0 with `error` set when it does not build.
    GLuint begin(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                 bool has_map, std::string& error, const char* variant = "");
    // The settings' uniforms, then the full-screen draw with `program`.
    void finish(const GladGLContext& gl, GLuint program, const MapSettings& settings);
    // The sort program of the same variant (ScreenPrograms::get_sort), bound as begin()
    // binds its program; 0 with `error` set when it does not build.
    GLuint begin_sort(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                      bool has_map, std::string& error, const char* variant = "");
    // The split pass: `sort` (from begin_sort, technique uniforms set) over the bound
    // scissor box, then `program` (from begin) only where it marked. False, with nothing
    // drawn, when the output cannot take the split: the caller then finish()es unsplit.
    // Two draws.
    bool finish_split(const GladGLContext& gl, const antumbra_plugin_frame& frame, GLuint sort, GLuint program,
                      const MapSettings& settings);
    // GPU memory of the split's depth buffer (0 until a split pass ran).
    uint64_t bytes() const { return split_.bytes(); }

private:
    ScreenPrograms programs_;
    plugin::ScreenFrame frame_;
    plugin::ScreenSplit split_;
};

}  // namespace antumbra::shadow
