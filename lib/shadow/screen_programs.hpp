// The screen-pass programs of a map technique: one per filter variant (PCF kernel size,
// Poisson sample count), built on first use from the shared GLSL (kGlslScreenFrame,
// kGlslReceiverOffset, the technique's lookup, kGlslFilterKernels, kGlslVisibilityMain) and
// the technique's surface_visibility(), and the full-screen draw.
#pragma once

#include "shadow/params.hpp"

#include "gl/objects.hpp"

#include <map>
#include <string>
#include <tuple>
#include <utility>

namespace antumbra::shadow {

class ScreenPrograms {
public:
    // `lookup` is kGlslLookup2D or kGlslLookupCube, `surface` the technique's
    // surface_visibility() (glsl.hpp); both strings are static.
    ScreenPrograms(const char* lookup, const char* surface) : lookup_(lookup), surface_(surface) {}

    // The program for the settings' filter, with `variant` (static #define lines a technique
    // adds for a kind of map: "" for none) before the sources; 0 with `error` set when it
    // does not build.
    GLuint get(const GladGLContext& gl, const MapSettings& settings, std::string& error, const char* variant = "");
    // The same program's sort pass (kGlslVisibilitySortMain in place of kGlslVisibilityMain,
    // screen_split.hpp): the technique's surface GLSL must define surface_in_reach().
    GLuint get_sort(const GladGLContext& gl, const MapSettings& settings, std::string& error, const char* variant = "");
    // Sets the uniforms the shared GLSL reads from the settings (receiver offset, disc radius).
    static void set_settings(const GladGLContext& gl, GLuint program, const MapSettings& settings);
    // Builds a screen-pass program from its fragment source and defines (filter_defines and
    // more), with the Poisson disc of `poisson_samples` (0: none) uploaded. `vertex` is the
    // vertex stage (static; nullptr: the full-screen triangle).
    static gl::Program build(const GladGLContext& gl, const std::string& fragment, const std::string& defines,
                             int poisson_samples, std::string& error, const char* vertex = nullptr);
    // The full-screen triangle with `program`.
    void draw(const GladGLContext& gl, GLuint program);

private:
    const char* lookup_;
    const char* surface_;
    using Key = std::tuple<int, int, std::string>;  // filter, Poisson samples, variant
    GLuint get_with(std::map<Key, gl::Program>& programs, const std::string& main, const GladGLContext& gl,
                    const MapSettings& settings, std::string& error, const char* variant);
    std::map<Key, gl::Program> programs_;
    std::map<Key, gl::Program> sort_programs_;
    gl::VertexArray empty_vao_;
};

}  // namespace antumbra::shadow
