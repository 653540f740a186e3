// A snapshot of the GL context state a host relies on, for two uses:
//  - plugins capture it before they touch anything and restore it before they return, so
//    the host's state is as it was (rule 6 of docs/design.md);
//  - the conformance suite captures everything before and after a plugin call and lists
//    the differences by name.
#pragma once

#include <glad/gl.h>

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

    // Puts every captured value back. Order matters (indexed buffer bindings also set the
    // generic binding point, the VAO owns the element buffer) and is handled here.
    void restore(const GladGLContext& gl) const;

    // Human-readable differences, e.g. "GL_DEPTH_FUNC: 0x0201 -> 0x0207"; empty if equal.
    std::vector<std::string> differences(const StateSnapshot& after) const;

    struct Item {
        unsigned kind;      // how it is read and written (state.cpp)
        unsigned e;         // the GL enum it is read with
        int index;          // unit, slot or index; -1 when not indexed
        int count;          // values used in v
        double v[4];
    };

private:
    std::vector<Item> items_;
    const void* debug_callback_ = nullptr;
    const void* debug_user_ = nullptr;
};

// Puts the state a draw depends on at GL's defaults (after a capture): no blending,
// scissor, stencil, culling, polygon offset, depth clamp or rasterizer discard; colour and
// depth writes on; depth test off (func LESS); GL_LOWER_LEFT/NEGATIVE_ONE_TO_ONE clip
// control; fill polygons; no pack/unpack/query buffer; pixel alignment 1; program,
// pipeline and transform feedback unbound. Plugins start from here and set what they need.
void set_default_render_state(const GladGLContext& gl);

}  // namespace antumbra::gl
