// A snapshot of the GL context state a host relies on, for two uses:
//  - plugins capture it before they touch anything and restore it before they return, so
//    the host's state is as it was (rule 6 of docs/design.md);
//  - the conformance suite captures everything before and after a plugin call and lists
//    the differences by name.
#pragma once

#include "gl/state_table.hpp"

#include <glad/gl.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace antumbra::gl {

// How much of the indexed state to capture. Plugins capture the units and slots they
// use; the conformance suite captures every one the context has (limits() below).
struct StateScope {
    int texture_units = 8;     // texture and sampler bindings of units 0 .. n-1
    int image_units = 8;       // image unit bindings
    int buffer_slots = 8;      // indexed UBO / SSBO / atomic / transform feedback bindings
    int viewports = 1;         // viewport, scissor and depth range indices
    int draw_buffers = 8;      // indexed blend enables and colour masks

    // Every index the context has.
    static StateScope everything(const GladGLContext& gl);
};

class StateSnapshot {
public:
    static StateSnapshot capture(const GladGLContext& gl, const StateScope& scope = {});

    // Puts every captured value back in one pass over the table. Order matters (indexed
    // buffer bindings also set the generic binding point, a transform feedback object owns
    // its indexed buffers) and is the table's.
    void restore(const GladGLContext& gl) const;

    // Human-readable differences, e.g. "GL_DEPTH_FUNC: 0x0201 -> 0x0207"; empty if equal.
    std::vector<std::string> differences(const StateSnapshot& after) const;

    // The rows of ANTUMBRA_GL_STATE (state_table.hpp), by position.
    static constexpr int kRowCount = 0
#define ANTUMBRA_GL_STATE_COUNT(e, kind, count, target, start, s0, s1, s2, s3) +1
        ANTUMBRA_GL_STATE(ANTUMBRA_GL_STATE_COUNT)
#undef ANTUMBRA_GL_STATE_COUNT
        ;
    using Values = std::array<std::array<double, 4>, kRowCount>;

private:
    // One value of indexed state: row of state.cpp's indexed table, and the index.
    struct Indexed {
        uint16_t row;
        uint16_t index;
        double v[4];
    };
    Values values_{};
    std::vector<Indexed> indexed_;
    const void* debug_callback_ = nullptr;
    const void* debug_user_ = nullptr;
};

// Puts the state a draw depends on at the table's start values (after a capture): no
// blending, scissor, stencil, culling, polygon offset, depth clamp, clip distances (all
// eight) or rasterizer discard; colour and depth writes on; depth test off (func LESS);
// GL_LOWER_LEFT/NEGATIVE_ONE_TO_ONE clip control; fill polygons; no pack/unpack/query/
// indirect buffer; pixel alignment 1; pipeline and transform feedback unbound. Plugins
// start from here and set what they need.
void set_default_render_state(const GladGLContext& gl);

}  // namespace antumbra::gl
