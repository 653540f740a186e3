// The one table of GL state the guard knows (state.cpp reads it for capture, restore,
// names, comparison and the plugins' start state), so no list of state exists twice.
//
// ANTUMBRA_GL_STATE(X) lists the state read with one glGet*/glIsEnabled each, in restore
// order. Each row is X(enum, kind, count, target, start, s0, s1, s2, s3):
//   kind    Enable (glIsEnabled / glEnable), Int, Float, Bool (glGet*v, written by the
//           writer in state.cpp), Buffer (a generic buffer binding of `target`), ReadOnly
//           (compared, never written: framebuffer-owned, or restored explicitly);
//   count   values the query returns (1..4);
//   start   Start: set_default_render_state() writes s0..s3 before a plugin runs; Keep: not.
// The object bindings come first (binding a transform feedback object swaps its indexed
// buffers, so it precedes them); the generic buffer bindings come last, after the indexed
// ranges, because binding a range also sets the generic point.
#pragma once

// clang-format off
#define ANTUMBRA_GL_STATE(X)                                                                     \
    /* Object bindings. */                                                                        \
    X(GL_VERTEX_ARRAY_BINDING,          Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_DRAW_FRAMEBUFFER_BINDING,      Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_READ_FRAMEBUFFER_BINDING,      Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_RENDERBUFFER_BINDING,          Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_CURRENT_PROGRAM,               Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_PROGRAM_PIPELINE_BINDING,      Int,      1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_TRANSFORM_FEEDBACK_BINDING,    Int,      1, 0, Start, 0, 0, 0, 0)                        \
    /* Enables. */                                                                                \
    X(GL_DEPTH_TEST,                    Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_STENCIL_TEST,                  Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CULL_FACE,                     Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_POLYGON_OFFSET_FILL,           Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_POLYGON_OFFSET_LINE,           Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_POLYGON_OFFSET_POINT,          Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_DEPTH_CLAMP,                   Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_RASTERIZER_DISCARD,            Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_PRIMITIVE_RESTART,             Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_PRIMITIVE_RESTART_FIXED_INDEX, Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_PROGRAM_POINT_SIZE,            Enable,   1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_MULTISAMPLE,                   Enable,   1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_SAMPLE_ALPHA_TO_COVERAGE,      Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_SAMPLE_ALPHA_TO_ONE,           Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_SAMPLE_COVERAGE,               Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_SAMPLE_SHADING,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_SAMPLE_MASK,                   Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_TEXTURE_CUBE_MAP_SEAMLESS,     Enable,   1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_FRAMEBUFFER_SRGB,              Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_DITHER,                        Enable,   1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_COLOR_LOGIC_OP,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_LINE_SMOOTH,                   Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_POLYGON_SMOOTH,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE0,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE1,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE2,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE3,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE4,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE5,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE6,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_CLIP_DISTANCE7,                Enable,   1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_DEBUG_OUTPUT,                  Enable,   1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_DEBUG_OUTPUT_SYNCHRONOUS,      Enable,   1, 0, Keep,  0, 0, 0, 0)                        \
    /* Depth. */                                                                                  \
    X(GL_DEPTH_FUNC,                    Int,      1, 0, Start, GL_LESS, 0, 0, 0)                  \
    X(GL_DEPTH_WRITEMASK,               Bool,     1, 0, Start, 1, 0, 0, 0)                        \
    X(GL_DEPTH_CLEAR_VALUE,             Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    /* Stencil, per face: the writer at FUNC / FAIL writes the whole group. */                    \
    X(GL_STENCIL_FUNC,                  Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_REF,                   Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_VALUE_MASK,            Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_FAIL,                  Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_PASS_DEPTH_FAIL,       Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_PASS_DEPTH_PASS,       Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_WRITEMASK,             Int,      1, 0, Start, 0xFFFFFFFFu, 0, 0, 0)              \
    X(GL_STENCIL_BACK_FUNC,             Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_BACK_REF,              Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_BACK_VALUE_MASK,       Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_BACK_FAIL,             Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_BACK_PASS_DEPTH_FAIL,  Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_BACK_PASS_DEPTH_PASS,  Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_STENCIL_BACK_WRITEMASK,        Int,      1, 0, Start, 0xFFFFFFFFu, 0, 0, 0)              \
    X(GL_STENCIL_CLEAR_VALUE,           Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    /* Blending (the per-draw-buffer enables and colour masks are indexed). */                    \
    X(GL_BLEND_SRC_RGB,                 Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_BLEND_DST_RGB,                 Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_BLEND_SRC_ALPHA,               Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_BLEND_DST_ALPHA,               Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_BLEND_EQUATION_RGB,            Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_BLEND_EQUATION_ALPHA,          Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_BLEND_COLOR,                   Float,    4, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_COLOR_CLEAR_VALUE,             Float,    4, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_LOGIC_OP_MODE,                 Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    /* Rasterization. */                                                                          \
    X(GL_CULL_FACE_MODE,                Int,      1, 0, Start, GL_BACK, 0, 0, 0)                  \
    X(GL_FRONT_FACE,                    Int,      1, 0, Start, GL_CCW, 0, 0, 0)                   \
    X(GL_POLYGON_MODE,                  Int,      2, 0, Start, GL_FILL, GL_FILL, 0, 0)            \
    X(GL_POLYGON_OFFSET_FACTOR,         Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_POLYGON_OFFSET_UNITS,          Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_POLYGON_OFFSET_CLAMP,          Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_CLIP_ORIGIN,                   Int,      1, 0, Start, GL_LOWER_LEFT, 0, 0, 0)            \
    X(GL_CLIP_DEPTH_MODE,               Int,      1, 0, Start, GL_NEGATIVE_ONE_TO_ONE, 0, 0, 0)   \
    X(GL_PROVOKING_VERTEX,              Int,      1, 0, Start, GL_LAST_VERTEX_CONVENTION, 0, 0, 0) \
    X(GL_PATCH_VERTICES,                Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_LINE_WIDTH,                    Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_POINT_SIZE,                    Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_PRIMITIVE_RESTART_INDEX,       Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_SAMPLE_COVERAGE_VALUE,         Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_SAMPLE_COVERAGE_INVERT,        Bool,     1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_MIN_SAMPLE_SHADING_VALUE,      Float,    1, 0, Keep,  0, 0, 0, 0)                        \
    /* Pixel store (plugins start tightly packed). */                                             \
    X(GL_PACK_ALIGNMENT,                Int,      1, 0, Start, 1, 0, 0, 0)                        \
    X(GL_PACK_ROW_LENGTH,               Int,      1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_PACK_IMAGE_HEIGHT,             Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_PACK_SKIP_ROWS,                Int,      1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_PACK_SKIP_PIXELS,              Int,      1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_PACK_SKIP_IMAGES,              Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_PACK_SWAP_BYTES,               Bool,     1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_PACK_LSB_FIRST,                Bool,     1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_UNPACK_ALIGNMENT,              Int,      1, 0, Start, 1, 0, 0, 0)                        \
    X(GL_UNPACK_ROW_LENGTH,             Int,      1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_UNPACK_IMAGE_HEIGHT,           Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_UNPACK_SKIP_ROWS,              Int,      1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_UNPACK_SKIP_PIXELS,            Int,      1, 0, Start, 0, 0, 0, 0)                        \
    X(GL_UNPACK_SKIP_IMAGES,            Int,      1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_UNPACK_SWAP_BYTES,             Bool,     1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_UNPACK_LSB_FIRST,              Bool,     1, 0, Keep,  0, 0, 0, 0)                        \
    /* Owned by the bound framebuffer: compared, never written. ACTIVE_TEXTURE is restored    \
       last, explicitly (capture and restore switch units). */                                   \
    X(GL_READ_BUFFER,                   ReadOnly, 1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_DRAW_BUFFER0,                  ReadOnly, 1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_DRAW_BUFFER1,                  ReadOnly, 1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_DRAW_BUFFER2,                  ReadOnly, 1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_DRAW_BUFFER3,                  ReadOnly, 1, 0, Keep,  0, 0, 0, 0)                        \
    X(GL_ACTIVE_TEXTURE,                ReadOnly, 1, 0, Keep,  0, 0, 0, 0)                        \
    /* Generic buffer bindings: restored after the indexed ranges (see above). */                \
    X(GL_ARRAY_BUFFER_BINDING,          Buffer,   1, GL_ARRAY_BUFFER, Keep, 0, 0, 0, 0)           \
    X(GL_COPY_READ_BUFFER_BINDING,      Buffer,   1, GL_COPY_READ_BUFFER, Keep, 0, 0, 0, 0)       \
    X(GL_COPY_WRITE_BUFFER_BINDING,     Buffer,   1, GL_COPY_WRITE_BUFFER, Keep, 0, 0, 0, 0)      \
    X(GL_PIXEL_PACK_BUFFER_BINDING,     Buffer,   1, GL_PIXEL_PACK_BUFFER, Start, 0, 0, 0, 0)     \
    X(GL_PIXEL_UNPACK_BUFFER_BINDING,   Buffer,   1, GL_PIXEL_UNPACK_BUFFER, Start, 0, 0, 0, 0)   \
    X(GL_DRAW_INDIRECT_BUFFER_BINDING,  Buffer,   1, GL_DRAW_INDIRECT_BUFFER, Start, 0, 0, 0, 0)  \
    X(GL_DISPATCH_INDIRECT_BUFFER_BINDING, Buffer, 1, GL_DISPATCH_INDIRECT_BUFFER, Start, 0, 0, 0, 0) \
    X(GL_TEXTURE_BUFFER_BINDING,        Buffer,   1, GL_TEXTURE_BUFFER, Keep, 0, 0, 0, 0)         \
    X(GL_QUERY_BUFFER_BINDING,          Buffer,   1, GL_QUERY_BUFFER, Start, 0, 0, 0, 0)          \
    X(GL_UNIFORM_BUFFER_BINDING,        Buffer,   1, GL_UNIFORM_BUFFER, Keep, 0, 0, 0, 0)         \
    X(GL_SHADER_STORAGE_BUFFER_BINDING, Buffer,   1, GL_SHADER_STORAGE_BUFFER, Keep, 0, 0, 0, 0)  \
    X(GL_ATOMIC_COUNTER_BUFFER_BINDING, Buffer,   1, GL_ATOMIC_COUNTER_BUFFER, Keep, 0, 0, 0, 0)  \
    X(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, Buffer, 1, GL_TRANSFORM_FEEDBACK_BUFFER, Keep, 0, 0, 0, 0)
// clang-format on
