#include "gl/state.hpp"

#include <algorithm>
#include <cstdio>

namespace antumbra::gl {

namespace {

enum Kind : unsigned {
    kEnable,            // glIsEnabled / glEnable
    kEnableIndexed,     // glIsEnabledi / glEnablei
    kInt,               // glGetIntegerv, `count` values, written by set_value()
    kFloat,             // glGetFloatv, `count` values, written by set_value()
    kBoolean,           // glGetBooleanv
    kIntIndexed,        // glGetIntegeri_v
    kFloatIndexed,      // glGetFloati_v
    kBooleanIndexed,    // glGetBooleani_v
    kTextureBinding,    // per texture unit: glGetIntegerv(binding) after glActiveTexture
    kSamplerBinding,    // per texture unit
    kBufferRange,       // indexed buffer binding: name, start, size
    kImageUnit,         // image unit: name, level, layered/layer, access/format (packed)
    kReadOnly           // compared by the conformance suite, never written (FBO-owned)
};

// Texture targets and the enum that reads their binding.
struct TextureTarget {
    GLenum target;
    GLenum binding;
};
constexpr TextureTarget kTextureTargets[] = {
    {GL_TEXTURE_1D, GL_TEXTURE_BINDING_1D},
    {GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D},
    {GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D},
    {GL_TEXTURE_1D_ARRAY, GL_TEXTURE_BINDING_1D_ARRAY},
    {GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BINDING_2D_ARRAY},
    {GL_TEXTURE_RECTANGLE, GL_TEXTURE_BINDING_RECTANGLE},
    {GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BINDING_CUBE_MAP},
    {GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_BINDING_CUBE_MAP_ARRAY},
    {GL_TEXTURE_BUFFER, GL_TEXTURE_BINDING_BUFFER},
    {GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_BINDING_2D_MULTISAMPLE},
    {GL_TEXTURE_2D_MULTISAMPLE_ARRAY, GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY},
};

struct BufferTarget {
    GLenum target;
    GLenum binding;
};
// Generic (non-indexed) buffer binding points, restored after the indexed ones.
constexpr BufferTarget kGenericBuffers[] = {
    {GL_ARRAY_BUFFER, GL_ARRAY_BUFFER_BINDING},
    {GL_COPY_READ_BUFFER, GL_COPY_READ_BUFFER_BINDING},
    {GL_COPY_WRITE_BUFFER, GL_COPY_WRITE_BUFFER_BINDING},
    {GL_PIXEL_PACK_BUFFER, GL_PIXEL_PACK_BUFFER_BINDING},
    {GL_PIXEL_UNPACK_BUFFER, GL_PIXEL_UNPACK_BUFFER_BINDING},
    {GL_DRAW_INDIRECT_BUFFER, GL_DRAW_INDIRECT_BUFFER_BINDING},
    {GL_DISPATCH_INDIRECT_BUFFER, GL_DISPATCH_INDIRECT_BUFFER_BINDING},
    {GL_TEXTURE_BUFFER, GL_TEXTURE_BUFFER_BINDING},
    {GL_QUERY_BUFFER, GL_QUERY_BUFFER_BINDING},
    {GL_UNIFORM_BUFFER, GL_UNIFORM_BUFFER_BINDING},
    {GL_SHADER_STORAGE_BUFFER, GL_SHADER_STORAGE_BUFFER_BINDING},
    {GL_ATOMIC_COUNTER_BUFFER, GL_ATOMIC_COUNTER_BUFFER_BINDING},
    {GL_TRANSFORM_FEEDBACK_BUFFER, GL_TRANSFORM_FEEDBACK_BUFFER_BINDING},
};

struct IndexedBuffer {
    GLenum target;
    GLenum binding;
    GLenum start;
    GLenum size;
    GLenum max;
};
constexpr IndexedBuffer kIndexedBuffers[] = {
    {GL_UNIFORM_BUFFER, GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START,
     GL_UNIFORM_BUFFER_SIZE, GL_MAX_UNIFORM_BUFFER_BINDINGS},
    {GL_SHADER_STORAGE_BUFFER, GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_START,
     GL_SHADER_STORAGE_BUFFER_SIZE, GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS},
    {GL_ATOMIC_COUNTER_BUFFER, GL_ATOMIC_COUNTER_BUFFER_BINDING, GL_ATOMIC_COUNTER_BUFFER_START,
     GL_ATOMIC_COUNTER_BUFFER_SIZE, GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS},
    {GL_TRANSFORM_FEEDBACK_BUFFER, GL_TRANSFORM_FEEDBACK_BUFFER_BINDING,
     GL_TRANSFORM_FEEDBACK_BUFFER_START, GL_TRANSFORM_FEEDBACK_BUFFER_SIZE,
     GL_MAX_TRANSFORM_FEEDBACK_BUFFERS},
};

constexpr GLenum kEnables[] = {
    GL_DEPTH_TEST, GL_STENCIL_TEST, GL_CULL_FACE, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_DEPTH_CLAMP, GL_RASTERIZER_DISCARD,
    GL_PRIMITIVE_RESTART, GL_PRIMITIVE_RESTART_FIXED_INDEX, GL_PROGRAM_POINT_SIZE,
    GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
    GL_SAMPLE_SHADING, GL_SAMPLE_MASK, GL_TEXTURE_CUBE_MAP_SEAMLESS, GL_FRAMEBUFFER_SRGB,
    GL_DITHER, GL_COLOR_LOGIC_OP, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH, GL_CLIP_DISTANCE0,
    GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2, GL_CLIP_DISTANCE3, GL_CLIP_DISTANCE4,
    GL_CLIP_DISTANCE5, GL_CLIP_DISTANCE6, GL_CLIP_DISTANCE7, GL_DEBUG_OUTPUT,
    GL_DEBUG_OUTPUT_SYNCHRONOUS,
};

// Scalar and vector state read with one glGet and written by set_value().
struct Plain {
    unsigned kind;
    GLenum e;
    int count;
};
constexpr Plain kPlain[] = {
    // Bindings. The VAO comes before the array buffer so restore() can rely on the order.
    {kInt, GL_VERTEX_ARRAY_BINDING, 1},
    {kInt, GL_DRAW_FRAMEBUFFER_BINDING, 1},
    {kInt, GL_READ_FRAMEBUFFER_BINDING, 1},
    {kInt, GL_RENDERBUFFER_BINDING, 1},
    {kInt, GL_CURRENT_PROGRAM, 1},
    {kInt, GL_PROGRAM_PIPELINE_BINDING, 1},
    {kInt, GL_TRANSFORM_FEEDBACK_BINDING, 1},
    // Depth.
    {kInt, GL_DEPTH_FUNC, 1},
    {kBoolean, GL_DEPTH_WRITEMASK, 1},
    {kFloat, GL_DEPTH_CLEAR_VALUE, 1},
    // Stencil: func/ref/mask and the ops, per face; written as groups by set_value().
    {kInt, GL_STENCIL_FUNC, 1},
    {kInt, GL_STENCIL_REF, 1},
    {kInt, GL_STENCIL_VALUE_MASK, 1},
    {kInt, GL_STENCIL_FAIL, 1},
    {kInt, GL_STENCIL_PASS_DEPTH_FAIL, 1},
    {kInt, GL_STENCIL_PASS_DEPTH_PASS, 1},
    {kInt, GL_STENCIL_WRITEMASK, 1},
    {kInt, GL_STENCIL_BACK_FUNC, 1},
    {kInt, GL_STENCIL_BACK_REF, 1},
    {kInt, GL_STENCIL_BACK_VALUE_MASK, 1},
    {kInt, GL_STENCIL_BACK_FAIL, 1},
    {kInt, GL_STENCIL_BACK_PASS_DEPTH_FAIL, 1},
    {kInt, GL_STENCIL_BACK_PASS_DEPTH_PASS, 1},
    {kInt, GL_STENCIL_BACK_WRITEMASK, 1},
    {kInt, GL_STENCIL_CLEAR_VALUE, 1},
    // Blending (indexed enables and colour masks are captured separately).
    {kInt, GL_BLEND_SRC_RGB, 1},
    {kInt, GL_BLEND_DST_RGB, 1},
    {kInt, GL_BLEND_SRC_ALPHA, 1},
    {kInt, GL_BLEND_DST_ALPHA, 1},
    {kInt, GL_BLEND_EQUATION_RGB, 1},
    {kInt, GL_BLEND_EQUATION_ALPHA, 1},
    {kFloat, GL_BLEND_COLOR, 4},
    {kFloat, GL_COLOR_CLEAR_VALUE, 4},
    {kInt, GL_LOGIC_OP_MODE, 1},
    // Rasterization.
    {kInt, GL_CULL_FACE_MODE, 1},
    {kInt, GL_FRONT_FACE, 1},
    {kInt, GL_POLYGON_MODE, 2},
    {kFloat, GL_POLYGON_OFFSET_FACTOR, 1},
    {kFloat, GL_POLYGON_OFFSET_UNITS, 1},
    {kFloat, GL_POLYGON_OFFSET_CLAMP, 1},
    {kInt, GL_CLIP_ORIGIN, 1},
    {kInt, GL_CLIP_DEPTH_MODE, 1},
    {kInt, GL_PROVOKING_VERTEX, 1},
    {kInt, GL_PATCH_VERTICES, 1},
    {kFloat, GL_LINE_WIDTH, 1},
    {kFloat, GL_POINT_SIZE, 1},
    {kInt, GL_PRIMITIVE_RESTART_INDEX, 1},
    {kFloat, GL_SAMPLE_COVERAGE_VALUE, 1},
    {kBoolean, GL_SAMPLE_COVERAGE_INVERT, 1},
    {kFloat, GL_MIN_SAMPLE_SHADING_VALUE, 1},
    // Pixel store.
    {kInt, GL_PACK_ALIGNMENT, 1},
    {kInt, GL_PACK_ROW_LENGTH, 1},
    {kInt, GL_PACK_IMAGE_HEIGHT, 1},
    {kInt, GL_PACK_SKIP_ROWS, 1},
    {kInt, GL_PACK_SKIP_PIXELS, 1},
    {kInt, GL_PACK_SKIP_IMAGES, 1},
    {kBoolean, GL_PACK_SWAP_BYTES, 1},
    {kBoolean, GL_PACK_LSB_FIRST, 1},
    {kInt, GL_UNPACK_ALIGNMENT, 1},
    {kInt, GL_UNPACK_ROW_LENGTH, 1},
    {kInt, GL_UNPACK_IMAGE_HEIGHT, 1},
    {kInt, GL_UNPACK_SKIP_ROWS, 1},
    {kInt, GL_UNPACK_SKIP_PIXELS, 1},
    {kInt, GL_UNPACK_SKIP_IMAGES, 1},
    {kBoolean, GL_UNPACK_SWAP_BYTES, 1},
    {kBoolean, GL_UNPACK_LSB_FIRST, 1},
    // Owned by whichever framebuffer is bound: compared, never written (a plugin renders
    // into framebuffers of its own and must not change the host's).
    {kReadOnly, GL_READ_BUFFER, 1},
    {kReadOnly, GL_DRAW_BUFFER0, 1},
    {kReadOnly, GL_DRAW_BUFFER1, 1},
    {kReadOnly, GL_DRAW_BUFFER2, 1},
    {kReadOnly, GL_DRAW_BUFFER3, 1},
    {kReadOnly, GL_ACTIVE_TEXTURE, 1},  // restored last, explicitly
};

double get_by_index(const std::vector<StateSnapshot::Item>& items, GLenum e) {
    for (const auto& it : items)
        if (it.e == e && it.index < 0) return it.v[0];
    return 0.0;
}

GLenum as_enum(double v) { return static_cast<GLenum>(static_cast<long long>(v)); }
GLint as_int(double v) { return static_cast<GLint>(static_cast<long long>(v)); }
GLuint as_uint(double v) { return static_cast<GLuint>(static_cast<long long>(v)); }

void set_value(const GladGLContext& gl, const StateSnapshot::Item& it,
               const std::vector<StateSnapshot::Item>& all) {
    const double* v = it.v;
    switch (it.e) {
    case GL_VERTEX_ARRAY_BINDING: gl.BindVertexArray(as_uint(v[0])); break;
    case GL_DRAW_FRAMEBUFFER_BINDING: gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, as_uint(v[0])); break;
    case GL_READ_FRAMEBUFFER_BINDING: gl.BindFramebuffer(GL_READ_FRAMEBUFFER, as_uint(v[0])); break;
    case GL_RENDERBUFFER_BINDING: gl.BindRenderbuffer(GL_RENDERBUFFER, as_uint(v[0])); break;
    case GL_CURRENT_PROGRAM: gl.UseProgram(as_uint(v[0])); break;
    case GL_PROGRAM_PIPELINE_BINDING: gl.BindProgramPipeline(as_uint(v[0])); break;
    case GL_TRANSFORM_FEEDBACK_BINDING:
        gl.BindTransformFeedback(GL_TRANSFORM_FEEDBACK, as_uint(v[0]));
        break;
    case GL_DEPTH_FUNC: gl.DepthFunc(as_enum(v[0])); break;
    case GL_DEPTH_WRITEMASK: gl.DepthMask(v[0] != 0.0 ? GL_TRUE : GL_FALSE); break;
    case GL_DEPTH_CLEAR_VALUE: gl.ClearDepth(v[0]); break;
    // Stencil state is written per face, once, at the item that starts each group.
    case GL_STENCIL_FUNC:
        gl.StencilFuncSeparate(GL_FRONT, as_enum(v[0]), as_int(get_by_index(all, GL_STENCIL_REF)),
                               as_uint(get_by_index(all, GL_STENCIL_VALUE_MASK)));
        break;
    case GL_STENCIL_FAIL:
        gl.StencilOpSeparate(GL_FRONT, as_enum(v[0]),
                             as_enum(get_by_index(all, GL_STENCIL_PASS_DEPTH_FAIL)),
                             as_enum(get_by_index(all, GL_STENCIL_PASS_DEPTH_PASS)));
        break;
    case GL_STENCIL_WRITEMASK: gl.StencilMaskSeparate(GL_FRONT, as_uint(v[0])); break;
    case GL_STENCIL_BACK_FUNC:
        gl.StencilFuncSeparate(GL_BACK, as_enum(v[0]),
                               as_int(get_by_index(all, GL_STENCIL_BACK_REF)),
                               as_uint(get_by_index(all, GL_STENCIL_BACK_VALUE_MASK)));
        break;
    case GL_STENCIL_BACK_FAIL:
        gl.StencilOpSeparate(GL_BACK, as_enum(v[0]),
                             as_enum(get_by_index(all, GL_STENCIL_BACK_PASS_DEPTH_FAIL)),
                             as_enum(get_by_index(all, GL_STENCIL_BACK_PASS_DEPTH_PASS)));
        break;
    case GL_STENCIL_BACK_WRITEMASK: gl.StencilMaskSeparate(GL_BACK, as_uint(v[0])); break;
    case GL_STENCIL_CLEAR_VALUE: gl.ClearStencil(as_int(v[0])); break;
    case GL_BLEND_SRC_RGB:
        gl.BlendFuncSeparate(as_enum(v[0]), as_enum(get_by_index(all, GL_BLEND_DST_RGB)),
                             as_enum(get_by_index(all, GL_BLEND_SRC_ALPHA)),
                             as_enum(get_by_index(all, GL_BLEND_DST_ALPHA)));
        break;
    case GL_BLEND_EQUATION_RGB:
        gl.BlendEquationSeparate(as_enum(v[0]), as_enum(get_by_index(all, GL_BLEND_EQUATION_ALPHA)));
        break;
    case GL_BLEND_COLOR:
        gl.BlendColor(static_cast<GLfloat>(v[0]), static_cast<GLfloat>(v[1]),
                      static_cast<GLfloat>(v[2]), static_cast<GLfloat>(v[3]));
        break;
    case GL_COLOR_CLEAR_VALUE:
        gl.ClearColor(static_cast<GLfloat>(v[0]), static_cast<GLfloat>(v[1]),
                      static_cast<GLfloat>(v[2]), static_cast<GLfloat>(v[3]));
        break;
    case GL_LOGIC_OP_MODE: gl.LogicOp(as_enum(v[0])); break;
    case GL_CULL_FACE_MODE: gl.CullFace(as_enum(v[0])); break;
    case GL_FRONT_FACE: gl.FrontFace(as_enum(v[0])); break;
    case GL_POLYGON_MODE: gl.PolygonMode(GL_FRONT_AND_BACK, as_enum(v[0])); break;
    case GL_POLYGON_OFFSET_FACTOR:
        if (gl.ARB_polygon_offset_clamp)
            gl.PolygonOffsetClamp(static_cast<GLfloat>(v[0]),
                                  static_cast<GLfloat>(get_by_index(all, GL_POLYGON_OFFSET_UNITS)),
                                  static_cast<GLfloat>(get_by_index(all, GL_POLYGON_OFFSET_CLAMP)));
        else
            gl.PolygonOffset(static_cast<GLfloat>(v[0]),
                             static_cast<GLfloat>(get_by_index(all, GL_POLYGON_OFFSET_UNITS)));
        break;
    case GL_CLIP_ORIGIN:
        gl.ClipControl(as_enum(v[0]), as_enum(get_by_index(all, GL_CLIP_DEPTH_MODE)));
        break;
    case GL_PROVOKING_VERTEX: gl.ProvokingVertex(as_enum(v[0])); break;
    case GL_PATCH_VERTICES: gl.PatchParameteri(GL_PATCH_VERTICES, as_int(v[0])); break;
    case GL_LINE_WIDTH: gl.LineWidth(static_cast<GLfloat>(v[0])); break;
    case GL_POINT_SIZE: gl.PointSize(static_cast<GLfloat>(v[0])); break;
    case GL_PRIMITIVE_RESTART_INDEX: gl.PrimitiveRestartIndex(as_uint(v[0])); break;
    case GL_SAMPLE_COVERAGE_VALUE:
        gl.SampleCoverage(static_cast<GLfloat>(v[0]),
                          get_by_index(all, GL_SAMPLE_COVERAGE_INVERT) != 0.0 ? GL_TRUE : GL_FALSE);
        break;
    case GL_MIN_SAMPLE_SHADING_VALUE: gl.MinSampleShading(static_cast<GLfloat>(v[0])); break;
    case GL_PACK_ALIGNMENT: case GL_PACK_ROW_LENGTH: case GL_PACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS: case GL_PACK_SKIP_IMAGES:
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_UNPACK_ALIGNMENT:
    case GL_UNPACK_ROW_LENGTH: case GL_UNPACK_IMAGE_HEIGHT: case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS: case GL_UNPACK_SKIP_IMAGES: case GL_UNPACK_SWAP_BYTES:
    case GL_UNPACK_LSB_FIRST:
        gl.PixelStorei(it.e, as_int(v[0]));
        break;
    default: break;  // written as part of a group above, or read-only
    }
}

const char* enum_name(GLenum e) {
    switch (e) {
#define N(x) case x: return #x;
    N(GL_DEPTH_TEST) N(GL_STENCIL_TEST) N(GL_CULL_FACE) N(GL_POLYGON_OFFSET_FILL)
    N(GL_POLYGON_OFFSET_LINE) N(GL_POLYGON_OFFSET_POINT) N(GL_DEPTH_CLAMP)
    N(GL_RASTERIZER_DISCARD) N(GL_PRIMITIVE_RESTART) N(GL_PRIMITIVE_RESTART_FIXED_INDEX)
    N(GL_PROGRAM_POINT_SIZE) N(GL_MULTISAMPLE) N(GL_SAMPLE_ALPHA_TO_COVERAGE)
    N(GL_SAMPLE_ALPHA_TO_ONE) N(GL_SAMPLE_COVERAGE) N(GL_SAMPLE_SHADING) N(GL_SAMPLE_MASK)
    N(GL_TEXTURE_CUBE_MAP_SEAMLESS) N(GL_FRAMEBUFFER_SRGB) N(GL_DITHER) N(GL_COLOR_LOGIC_OP)
    N(GL_LINE_SMOOTH) N(GL_POLYGON_SMOOTH) N(GL_CLIP_DISTANCE0) N(GL_CLIP_DISTANCE1)
    N(GL_CLIP_DISTANCE2) N(GL_CLIP_DISTANCE3) N(GL_CLIP_DISTANCE4) N(GL_CLIP_DISTANCE5)
    N(GL_CLIP_DISTANCE6) N(GL_CLIP_DISTANCE7) N(GL_DEBUG_OUTPUT) N(GL_DEBUG_OUTPUT_SYNCHRONOUS)
    N(GL_BLEND) N(GL_SCISSOR_TEST) N(GL_VERTEX_ARRAY_BINDING) N(GL_DRAW_FRAMEBUFFER_BINDING)
    N(GL_READ_FRAMEBUFFER_BINDING) N(GL_RENDERBUFFER_BINDING) N(GL_CURRENT_PROGRAM)
    N(GL_PROGRAM_PIPELINE_BINDING) N(GL_TRANSFORM_FEEDBACK_BINDING) N(GL_DEPTH_FUNC)
    N(GL_DEPTH_WRITEMASK) N(GL_DEPTH_CLEAR_VALUE) N(GL_STENCIL_FUNC) N(GL_STENCIL_REF)
    N(GL_STENCIL_VALUE_MASK) N(GL_STENCIL_FAIL) N(GL_STENCIL_PASS_DEPTH_FAIL)
    N(GL_STENCIL_PASS_DEPTH_PASS) N(GL_STENCIL_WRITEMASK) N(GL_STENCIL_BACK_FUNC)
    N(GL_STENCIL_BACK_REF) N(GL_STENCIL_BACK_VALUE_MASK) N(GL_STENCIL_BACK_FAIL)
    N(GL_STENCIL_BACK_PASS_DEPTH_FAIL) N(GL_STENCIL_BACK_PASS_DEPTH_PASS)
    N(GL_STENCIL_BACK_WRITEMASK) N(GL_STENCIL_CLEAR_VALUE) N(GL_BLEND_SRC_RGB)
    N(GL_BLEND_DST_RGB) N(GL_BLEND_SRC_ALPHA) N(GL_BLEND_DST_ALPHA) N(GL_BLEND_EQUATION_RGB)
    N(GL_BLEND_EQUATION_ALPHA) N(GL_BLEND_COLOR) N(GL_COLOR_CLEAR_VALUE) N(GL_LOGIC_OP_MODE)
    N(GL_CULL_FACE_MODE) N(GL_FRONT_FACE) N(GL_POLYGON_MODE) N(GL_POLYGON_OFFSET_FACTOR)
    N(GL_POLYGON_OFFSET_UNITS) N(GL_POLYGON_OFFSET_CLAMP) N(GL_CLIP_ORIGIN)
    N(GL_CLIP_DEPTH_MODE) N(GL_PROVOKING_VERTEX) N(GL_PATCH_VERTICES) N(GL_LINE_WIDTH)
    N(GL_POINT_SIZE) N(GL_PRIMITIVE_RESTART_INDEX) N(GL_SAMPLE_COVERAGE_VALUE)
    N(GL_SAMPLE_COVERAGE_INVERT) N(GL_MIN_SAMPLE_SHADING_VALUE) N(GL_PACK_ALIGNMENT)
    N(GL_PACK_ROW_LENGTH) N(GL_PACK_IMAGE_HEIGHT) N(GL_PACK_SKIP_ROWS) N(GL_PACK_SKIP_PIXELS)
    N(GL_PACK_SKIP_IMAGES) N(GL_PACK_SWAP_BYTES) N(GL_PACK_LSB_FIRST) N(GL_UNPACK_ALIGNMENT)
    N(GL_UNPACK_ROW_LENGTH) N(GL_UNPACK_IMAGE_HEIGHT) N(GL_UNPACK_SKIP_ROWS)
    N(GL_UNPACK_SKIP_PIXELS) N(GL_UNPACK_SKIP_IMAGES) N(GL_UNPACK_SWAP_BYTES)
    N(GL_UNPACK_LSB_FIRST) N(GL_READ_BUFFER) N(GL_DRAW_BUFFER0) N(GL_DRAW_BUFFER1)
    N(GL_DRAW_BUFFER2) N(GL_DRAW_BUFFER3) N(GL_ACTIVE_TEXTURE) N(GL_VIEWPORT)
    N(GL_SCISSOR_BOX) N(GL_DEPTH_RANGE) N(GL_COLOR_WRITEMASK) N(GL_SAMPLE_MASK_VALUE)
    N(GL_ARRAY_BUFFER_BINDING) N(GL_COPY_READ_BUFFER_BINDING) N(GL_COPY_WRITE_BUFFER_BINDING)
    N(GL_PIXEL_PACK_BUFFER_BINDING) N(GL_PIXEL_UNPACK_BUFFER_BINDING)
    N(GL_DRAW_INDIRECT_BUFFER_BINDING) N(GL_DISPATCH_INDIRECT_BUFFER_BINDING)
    N(GL_TEXTURE_BUFFER_BINDING) N(GL_QUERY_BUFFER_BINDING) N(GL_UNIFORM_BUFFER_BINDING)
    N(GL_SHADER_STORAGE_BUFFER_BINDING) N(GL_ATOMIC_COUNTER_BUFFER_BINDING)
    N(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING) N(GL_TEXTURE_BINDING_1D) N(GL_TEXTURE_BINDING_2D)
    N(GL_TEXTURE_BINDING_3D) N(GL_TEXTURE_BINDING_1D_ARRAY) N(GL_TEXTURE_BINDING_2D_ARRAY)
    N(GL_TEXTURE_BINDING_RECTANGLE) N(GL_TEXTURE_BINDING_CUBE_MAP)
    N(GL_TEXTURE_BINDING_CUBE_MAP_ARRAY) N(GL_TEXTURE_BINDING_BUFFER)
    N(GL_TEXTURE_BINDING_2D_MULTISAMPLE) N(GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY)
    N(GL_SAMPLER_BINDING) N(GL_IMAGE_BINDING_NAME)
#undef N
    default: return nullptr;
    }
}

}  // namespace

StateScope StateScope::everything(const GladGLContext& gl) {
    StateScope s;
    GLint v = 0;
    gl.GetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &v);
    s.texture_units = v;
    gl.GetIntegerv(GL_MAX_IMAGE_UNITS, &v);
    s.image_units = v;
    GLint slots = 0;
    for (const auto& b : kIndexedBuffers) {
        gl.GetIntegerv(b.max, &v);
        slots = std::max(slots, v);
    }
    s.buffer_slots = slots;  // clamped per target at capture
    gl.GetIntegerv(GL_MAX_VIEWPORTS, &v);
    s.viewports = v;
    gl.GetIntegerv(GL_MAX_DRAW_BUFFERS, &v);
    s.draw_buffers = v;
    return s;
}

StateSnapshot StateSnapshot::capture(const GladGLContext& gl, const StateScope& scope) {
    StateSnapshot s;
    auto& items = s.items_;
    items.reserve(256);
    auto push = [&](unsigned kind, GLenum e, int index, int count) -> Item& {
        items.push_back(Item{kind, e, index, count, {0, 0, 0, 0}});
        return items.back();
    };

    for (GLenum e : kEnables) push(kEnable, e, -1, 1).v[0] = gl.IsEnabled(e) ? 1 : 0;
    for (int i = 0; i < scope.draw_buffers; ++i)
        push(kEnableIndexed, GL_BLEND, i, 1).v[0] = gl.IsEnabledi(GL_BLEND, GLuint(i)) ? 1 : 0;
    for (int i = 0; i < scope.viewports; ++i)
        push(kEnableIndexed, GL_SCISSOR_TEST, i, 1).v[0] =
            gl.IsEnabledi(GL_SCISSOR_TEST, GLuint(i)) ? 1 : 0;

    for (const Plain& p : kPlain) {
        // GL 4.5 has no polygon offset clamp without the extension; asking would raise an error.
        if (p.e == GL_POLYGON_OFFSET_CLAMP && !gl.ARB_polygon_offset_clamp) continue;
        Item& it = push(p.kind, p.e, -1, p.count);
        if (p.kind == kFloat) {
            GLfloat f[4] = {0, 0, 0, 0};
            gl.GetFloatv(p.e, f);
            for (int k = 0; k < p.count; ++k) it.v[k] = f[k];
        } else if (p.kind == kBoolean) {
            GLboolean b[4] = {0, 0, 0, 0};
            gl.GetBooleanv(p.e, b);
            for (int k = 0; k < p.count; ++k) it.v[k] = b[k];
        } else {
            GLint n[4] = {0, 0, 0, 0};
            gl.GetIntegerv(p.e, n);
            for (int k = 0; k < p.count; ++k) it.v[k] = n[k];
        }
    }
    {
        GLint mask = 0;
        gl.GetIntegeri_v(GL_SAMPLE_MASK_VALUE, 0, &mask);
        push(kIntIndexed, GL_SAMPLE_MASK_VALUE, 0, 1).v[0] = static_cast<GLuint>(mask);
    }

    for (int i = 0; i < scope.viewports; ++i) {
        GLfloat f[4];
        gl.GetFloati_v(GL_VIEWPORT, GLuint(i), f);
        Item& vp = push(kFloatIndexed, GL_VIEWPORT, i, 4);
        for (int k = 0; k < 4; ++k) vp.v[k] = f[k];
        GLint n[4];
        gl.GetIntegeri_v(GL_SCISSOR_BOX, GLuint(i), n);
        Item& sc = push(kIntIndexed, GL_SCISSOR_BOX, i, 4);
        for (int k = 0; k < 4; ++k) sc.v[k] = n[k];
        GLdouble d[2];
        gl.GetDoublei_v(GL_DEPTH_RANGE, GLuint(i), d);
        Item& dr = push(kFloatIndexed, GL_DEPTH_RANGE, i, 2);
        dr.v[0] = d[0];
        dr.v[1] = d[1];
    }
    for (int i = 0; i < scope.draw_buffers; ++i) {
        GLboolean b[4];
        gl.GetBooleani_v(GL_COLOR_WRITEMASK, GLuint(i), b);
        Item& it = push(kBooleanIndexed, GL_COLOR_WRITEMASK, i, 4);
        for (int k = 0; k < 4; ++k) it.v[k] = b[k];
    }

    // Indexed buffer bindings (before the generic ones: binding a range also sets the
    // generic point, so restore() replays them in this order).
    for (const auto& b : kIndexedBuffers) {
        GLint max = 0;
        gl.GetIntegerv(b.max, &max);
        const int n = std::min(max, scope.buffer_slots);
        for (int i = 0; i < n; ++i) {
            GLint name = 0;
            GLint64 start = 0, size = 0;
            gl.GetIntegeri_v(b.binding, GLuint(i), &name);
            gl.GetInteger64i_v(b.start, GLuint(i), &start);
            gl.GetInteger64i_v(b.size, GLuint(i), &size);
            Item& it = push(kBufferRange, b.binding, i, 3);
            it.v[0] = name;
            it.v[1] = static_cast<double>(start);
            it.v[2] = static_cast<double>(size);
        }
    }
    for (const auto& b : kGenericBuffers) {
        GLint name = 0;
        gl.GetIntegerv(b.binding, &name);
        push(kInt, b.binding, -1, 1).v[0] = name;
    }

    GLint active = GL_TEXTURE0;
    gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (int unit = 0; unit < scope.texture_units; ++unit) {
        gl.ActiveTexture(GL_TEXTURE0 + GLenum(unit));
        for (const auto& t : kTextureTargets) {
            GLint name = 0;
            gl.GetIntegerv(t.binding, &name);
            push(kTextureBinding, t.binding, unit, 1).v[0] = name;
        }
        GLint sampler = 0;
        gl.GetIntegerv(GL_SAMPLER_BINDING, &sampler);
        push(kSamplerBinding, GL_SAMPLER_BINDING, unit, 1).v[0] = sampler;
    }
    gl.ActiveTexture(GLenum(active));

    for (int i = 0; i < scope.image_units; ++i) {
        GLint name = 0, level = 0, layered = 0, layer = 0, access = 0, format = 0;
        gl.GetIntegeri_v(GL_IMAGE_BINDING_NAME, GLuint(i), &name);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_LEVEL, GLuint(i), &level);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_LAYERED, GLuint(i), &layered);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_LAYER, GLuint(i), &layer);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_ACCESS, GLuint(i), &access);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_FORMAT, GLuint(i), &format);
        Item& it = push(kImageUnit, GL_IMAGE_BINDING_NAME, i, 4);
        it.v[0] = name;
        it.v[1] = level;
        it.v[2] = layered ? -1.0 - layer : layer;  // sign carries "layered"
        it.v[3] = double(access) * 65536.0 + double(format);
    }

    if (gl.KHR_debug || gl.VERSION_4_3) {
        void* fn = nullptr;
        void* user = nullptr;
        gl.GetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &fn);
        gl.GetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &user);
        s.debug_callback_ = fn;
        s.debug_user_ = user;
    }
    return s;
}

void StateSnapshot::restore(const GladGLContext& gl) const {
    GLint active = GL_TEXTURE0;
    for (const Item& it : items_) {
        switch (it.kind) {
        case kEnable:
            if (it.v[0] != 0.0) gl.Enable(it.e); else gl.Disable(it.e);
            break;
        case kEnableIndexed:
            if (it.v[0] != 0.0) gl.Enablei(it.e, GLuint(it.index));
            else gl.Disablei(it.e, GLuint(it.index));
            break;
        case kInt:
        case kFloat:
        case kBoolean:
            if (it.index < 0) {
                bool generic_buffer = false;
                for (const auto& b : kGenericBuffers) {
                    if (b.binding == it.e) {
                        gl.BindBuffer(b.target, as_uint(it.v[0]));
                        generic_buffer = true;
                        break;
                    }
                }
                if (!generic_buffer) set_value(gl, it, items_);
            }
            break;
        case kIntIndexed:
            if (it.e == GL_SCISSOR_BOX)
                gl.ScissorIndexed(GLuint(it.index), as_int(it.v[0]), as_int(it.v[1]),
                                  as_int(it.v[2]), as_int(it.v[3]));
            else if (it.e == GL_SAMPLE_MASK_VALUE)
                gl.SampleMaski(GLuint(it.index), as_uint(it.v[0]));
            break;
        case kFloatIndexed:
            if (it.e == GL_VIEWPORT)
                gl.ViewportIndexedf(GLuint(it.index), GLfloat(it.v[0]), GLfloat(it.v[1]),
                                    GLfloat(it.v[2]), GLfloat(it.v[3]));
            else if (it.e == GL_DEPTH_RANGE)
                gl.DepthRangeIndexed(GLuint(it.index), it.v[0], it.v[1]);
            break;
        case kBooleanIndexed:
            gl.ColorMaski(GLuint(it.index), it.v[0] != 0.0, it.v[1] != 0.0, it.v[2] != 0.0,
                          it.v[3] != 0.0);
            break;
        case kBufferRange: {
            GLenum target = 0;
            for (const auto& b : kIndexedBuffers)
                if (b.binding == it.e) target = b.target;
            const GLuint name = as_uint(it.v[0]);
            if (name != 0 && it.v[2] > 0.0)
                gl.BindBufferRange(target, GLuint(it.index), name,
                                   static_cast<GLintptr>(it.v[1]),
                                   static_cast<GLsizeiptr>(it.v[2]));
            else
                gl.BindBufferBase(target, GLuint(it.index), name);
            break;
        }
        case kTextureBinding: {
            GLenum target = 0;
            for (const auto& t : kTextureTargets)
                if (t.binding == it.e) target = t.target;
            gl.ActiveTexture(GL_TEXTURE0 + GLenum(it.index));
            gl.BindTexture(target, as_uint(it.v[0]));
            break;
        }
        case kSamplerBinding:
            gl.BindSampler(GLuint(it.index), as_uint(it.v[0]));
            break;
        case kImageUnit: {
            const bool layered = it.v[2] < 0.0;
            const GLint layer = layered ? as_int(-1.0 - it.v[2]) : as_int(it.v[2]);
            const auto packed = static_cast<long long>(it.v[3]);
            GLenum format = GLenum(packed % 65536);
            if (format == 0) format = GL_R8;  // an unbound unit reports 0; any valid format
            gl.BindImageTexture(GLuint(it.index), as_uint(it.v[0]), as_int(it.v[1]),
                                layered ? GL_TRUE : GL_FALSE, layer,
                                GLenum(packed / 65536), format);
            break;
        }
        case kReadOnly:
            if (it.e == GL_ACTIVE_TEXTURE) active = as_int(it.v[0]);
            break;
        default: break;
        }
    }
    gl.ActiveTexture(GLenum(active));
    if (gl.KHR_debug || gl.VERSION_4_3)
        gl.DebugMessageCallback(reinterpret_cast<GLDEBUGPROC>(const_cast<void*>(debug_callback_)),
                                debug_user_);
}

std::vector<std::string> StateSnapshot::differences(const StateSnapshot& after) const {
    std::vector<std::string> out;
    const size_t n = std::min(items_.size(), after.items_.size());
    for (size_t i = 0; i < n; ++i) {
        const Item& a = items_[i];
        const Item& b = after.items_[i];
        bool same = a.e == b.e && a.index == b.index;
        for (int k = 0; same && k < a.count; ++k) same = a.v[k] == b.v[k];
        if (same) continue;
        char name[96];
        const char* en = enum_name(a.e);
        if (en)
            std::snprintf(name, sizeof name, "%s", en);
        else
            std::snprintf(name, sizeof name, "GL enum 0x%04X", a.e);
        std::string line = name;
        if (a.index >= 0) {
            const char* what = (a.kind == kTextureBinding || a.kind == kSamplerBinding) ? " unit "
                                                                                        : " index ";
            line += what + std::to_string(a.index);
        }
        line += ":";
        auto fmt = [&](const Item& it) {
            std::string s;
            for (int k = 0; k < it.count; ++k) {
                char buf[48];
                std::snprintf(buf, sizeof buf, "%s%g", k ? "," : " ", it.v[k]);
                s += buf;
            }
            return s;
        };
        line += fmt(a) + " ->" + fmt(b);
        out.push_back(line);
    }
    if (items_.size() != after.items_.size()) out.push_back("snapshots of different scope");
    if (debug_callback_ != after.debug_callback_ || debug_user_ != after.debug_user_)
        out.push_back("GL_DEBUG_CALLBACK_FUNCTION/USER_PARAM changed");
    return out;
}

void set_default_render_state(const GladGLContext& gl) {
    // Blending and the scissor test are per draw buffer / viewport: switch them off for the
    // indices a plugin uses, leaving the host's others (which restore() does not cover) alone.
    for (GLuint i = 0; i < 8; ++i) gl.Disablei(GL_BLEND, i);
    gl.Disablei(GL_SCISSOR_TEST, 0);
    const GLenum off[] = {GL_STENCIL_TEST, GL_CULL_FACE,
                          GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT,
                          GL_DEPTH_CLAMP, GL_RASTERIZER_DISCARD, GL_DEPTH_TEST,
                          GL_PRIMITIVE_RESTART, GL_PRIMITIVE_RESTART_FIXED_INDEX,
                          GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
                          GL_SAMPLE_SHADING, GL_SAMPLE_MASK, GL_COLOR_LOGIC_OP, GL_FRAMEBUFFER_SRGB,
                          GL_CLIP_DISTANCE0, GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2,
                          GL_CLIP_DISTANCE3, GL_POLYGON_SMOOTH, GL_LINE_SMOOTH};
    for (GLenum e : off) gl.Disable(e);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
    gl.StencilMask(0xFFFFFFFFu);
    gl.FrontFace(GL_CCW);
    gl.CullFace(GL_BACK);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    gl.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    gl.DepthRangeIndexed(0, 0.0, 1.0);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    gl.BindBuffer(GL_QUERY_BUFFER, 0);
    gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    gl.BindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
    gl.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    gl.BindProgramPipeline(0);
    gl.BindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
    gl.ProvokingVertex(GL_LAST_VERTEX_CONVENTION);
}

}  // namespace antumbra::gl
