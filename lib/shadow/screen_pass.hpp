// The screen pass of a map technique, in the order every technique runs it: begin() picks
// the program for the settings' filter, binds the host frame (ScreenFrame) and says
// whether a map exists; the technique then binds its map and sets its own uniforms;
// finish() sets the uniforms the shared GLSL reads from the settings and draws.
#pragma once

#include "shadow/params.hpp"
#include "plugin/screen_frame.hpp"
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

private:
    ScreenPrograms programs_;
    plugin::ScreenFrame frame_;
};

}  // namespace antumbra::shadow
