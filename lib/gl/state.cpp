#include "gl/state.hpp"

#include "gl/state_table.hpp"

#include <algorithm>
#include <cstdio>

namespace antumbra::gl {

namespace {

enum Kind : unsigned { Enable, Int, Float, Bool, Buffer, ReadOnly };
enum StartRule : unsigned { Keep, Start };

// Every row of the table, by position: slot_GL_DEPTH_FUNC is where GL_DEPTH_FUNC lives in
// a snapshot, so a writer finds the other members of its group without a search.
enum Slot : int {
#define X(e, kind, count, target, start, s0, s1, s2, s3) slot_##e,
    ANTUMBRA_GL_STATE(X)
#undef X
    kSlotCount
};

struct Row {
    const char* name;
    GLenum e;
    Kind kind;
    int count;
    GLenum target;  // Buffer rows: the binding point
    StartRule start;
    double start_value[4];
};

constexpr Row kRows[kSlotCount] = {
#define X(e, kind, count, target, start, s0, s1, s2, s3) \
    {#e, e, kind, count, target, start, {double(s0), double(s1), double(s2), double(s3)}},
    ANTUMBRA_GL_STATE(X)
#undef X
};

// The rows before the first generic buffer binding are restored before the indexed buffer
// ranges, the rest after them.
constexpr int kFirstGenericBuffer = slot_GL_ARRAY_BUFFER_BINDING;
static_assert(kRows[kSlotCount - 1].kind == Buffer, "generic buffer bindings end the table");

// Indexed state: one row per family, expanded to an item per index the scope covers.
enum class Family : unsigned { BufferRange, BlendEnable, ScissorEnable, Viewport, ScissorBox, DepthRange,
                               ColorMask, SampleMask, Texture, Sampler, ImageUnit };
enum class Extent : unsigned { BufferSlots, DrawBuffers, Viewports, One, TextureUnits, ImageUnits };

struct IndexedRow {
    const char* name;
    GLenum e;         // the query enum (the binding enum for buffers and textures)
    Family family;
    Extent extent;
    int count;
    GLenum target;    // BufferRange / Texture: the binding point
    GLenum start_e, size_e, max_e;  // BufferRange: the range queries and the limit
    bool start;       // set_default_render_state writes start_value for every index in scope
    double start_value[4];
};

// In restore order: the indexed buffer ranges first (they also set the generic points the
// table's last rows then put back), texture units after the scalar state.
constexpr IndexedRow kIndexedRows[] = {
    {"GL_UNIFORM_BUFFER_BINDING", GL_UNIFORM_BUFFER_BINDING, Family::BufferRange, Extent::BufferSlots, 3,
     GL_UNIFORM_BUFFER, GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE, GL_MAX_UNIFORM_BUFFER_BINDINGS, false, {}},
    {"GL_SHADER_STORAGE_BUFFER_BINDING", GL_SHADER_STORAGE_BUFFER_BINDING, Family::BufferRange, Extent::BufferSlots,
     3, GL_SHADER_STORAGE_BUFFER, GL_SHADER_STORAGE_BUFFER_START, GL_SHADER_STORAGE_BUFFER_SIZE,
     GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, false, {}},
    {"GL_ATOMIC_COUNTER_BUFFER_BINDING", GL_ATOMIC_COUNTER_BUFFER_BINDING, Family::BufferRange, Extent::BufferSlots,
     3, GL_ATOMIC_COUNTER_BUFFER, GL_ATOMIC_COUNTER_BUFFER_START, GL_ATOMIC_COUNTER_BUFFER_SIZE,
     GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS, false, {}},
    {"GL_TRANSFORM_FEEDBACK_BUFFER_BINDING", GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, Family::BufferRange,
     Extent::BufferSlots, 3, GL_TRANSFORM_FEEDBACK_BUFFER, GL_TRANSFORM_FEEDBACK_BUFFER_START,
     GL_TRANSFORM_FEEDBACK_BUFFER_SIZE, GL_MAX_TRANSFORM_FEEDBACK_BUFFERS, false, {}},
    {"GL_BLEND", GL_BLEND, Family::BlendEnable, Extent::DrawBuffers, 1, 0, 0, 0, 0, true, {0}},
    {"GL_SCISSOR_TEST", GL_SCISSOR_TEST, Family::ScissorEnable, Extent::Viewports, 1, 0, 0, 0, 0, true, {0}},
    {"GL_VIEWPORT", GL_VIEWPORT, Family::Viewport, Extent::Viewports, 4, 0, 0, 0, 0, false, {}},
    {"GL_SCISSOR_BOX", GL_SCISSOR_BOX, Family::ScissorBox, Extent::Viewports, 4, 0, 0, 0, 0, false, {}},
    {"GL_DEPTH_RANGE", GL_DEPTH_RANGE, Family::DepthRange, Extent::Viewports, 2, 0, 0, 0, 0, true, {0, 1}},
    {"GL_COLOR_WRITEMASK", GL_COLOR_WRITEMASK, Family::ColorMask, Extent::DrawBuffers, 4, 0, 0, 0, 0, true,
     {1, 1, 1, 1}},
    {"GL_SAMPLE_MASK_VALUE", GL_SAMPLE_MASK_VALUE, Family::SampleMask, Extent::One, 1, 0, 0, 0, 0, false, {}},
#define TEXTURE(target, binding) \
    {#binding, binding, Family::Texture, Extent::TextureUnits, 1, target, 0, 0, 0, false, {}},
    TEXTURE(GL_TEXTURE_1D, GL_TEXTURE_BINDING_1D)
    TEXTURE(GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D)
    TEXTURE(GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D)
    TEXTURE(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_BINDING_1D_ARRAY)
    TEXTURE(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BINDING_2D_ARRAY)
    TEXTURE(GL_TEXTURE_RECTANGLE, GL_TEXTURE_BINDING_RECTANGLE)
    TEXTURE(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BINDING_CUBE_MAP)
    TEXTURE(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_BINDING_CUBE_MAP_ARRAY)
    TEXTURE(GL_TEXTURE_BUFFER, GL_TEXTURE_BINDING_BUFFER)
    TEXTURE(GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_BINDING_2D_MULTISAMPLE)
    TEXTURE(GL_TEXTURE_2D_MULTISAMPLE_ARRAY, GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY)
#undef TEXTURE
    {"GL_SAMPLER_BINDING", GL_SAMPLER_BINDING, Family::Sampler, Extent::TextureUnits, 1, 0, 0, 0, 0, false, {}},
    {"GL_IMAGE_BINDING_NAME", GL_IMAGE_BINDING_NAME, Family::ImageUnit, Extent::ImageUnits, 4, 0, 0, 0, 0, false,
     {}},
};
constexpr int kIndexedRowCount = int(sizeof kIndexedRows / sizeof kIndexedRows[0]);
constexpr int kFirstTextureRow = 11;
static_assert(kIndexedRows[kFirstTextureRow].family == Family::Texture, "texture rows follow the scalar ones");
constexpr int kTextureRowCount = 11;

int extent_of(Extent x, const StateScope& s) {
    switch (x) {
    case Extent::BufferSlots: return s.buffer_slots;
    case Extent::DrawBuffers: return s.draw_buffers;
    case Extent::Viewports: return s.viewports;
    case Extent::One: return 1;
    case Extent::TextureUnits: return s.texture_units;
    case Extent::ImageUnits: return s.image_units;
    }
    return 0;
}

GLenum as_enum(double v) { return static_cast<GLenum>(static_cast<long long>(v)); }
GLint as_int(double v) { return static_cast<GLint>(static_cast<long long>(v)); }
GLuint as_uint(double v) { return static_cast<GLuint>(static_cast<long long>(v)); }
GLfloat as_float(double v) { return static_cast<GLfloat>(v); }

using Values = StateSnapshot::Values;

// Writes row `slot` from `v` (the values of every row, so a group writer reads its
// siblings by slot). Rows written by their group's first row do nothing here.
void write_row(const GladGLContext& gl, int slot, const Values& v) {
    const Row& r = kRows[slot];
    const double* x = v[slot].data();
    switch (r.kind) {
    case Enable:
        if (x[0] != 0.0) gl.Enable(r.e); else gl.Disable(r.e);
        return;
    case Buffer: gl.BindBuffer(r.target, as_uint(x[0])); return;
    case ReadOnly: return;
    default: break;
    }
    auto at = [&v](int s, int k = 0) { return v[s][k]; };
    switch (slot) {
    case slot_GL_VERTEX_ARRAY_BINDING: gl.BindVertexArray(as_uint(x[0])); break;
    case slot_GL_DRAW_FRAMEBUFFER_BINDING: gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, as_uint(x[0])); break;
    case slot_GL_READ_FRAMEBUFFER_BINDING: gl.BindFramebuffer(GL_READ_FRAMEBUFFER, as_uint(x[0])); break;
    case slot_GL_RENDERBUFFER_BINDING: gl.BindRenderbuffer(GL_RENDERBUFFER, as_uint(x[0])); break;
    case slot_GL_CURRENT_PROGRAM: gl.UseProgram(as_uint(x[0])); break;
    case slot_GL_PROGRAM_PIPELINE_BINDING: gl.BindProgramPipeline(as_uint(x[0])); break;
    case slot_GL_TRANSFORM_FEEDBACK_BINDING: gl.BindTransformFeedback(GL_TRANSFORM_FEEDBACK, as_uint(x[0])); break;
    case slot_GL_DEPTH_FUNC: gl.DepthFunc(as_enum(x[0])); break;
    case slot_GL_DEPTH_WRITEMASK: gl.DepthMask(x[0] != 0.0 ? GL_TRUE : GL_FALSE); break;
    case slot_GL_DEPTH_CLEAR_VALUE: gl.ClearDepth(x[0]); break;
    case slot_GL_STENCIL_FUNC:
        gl.StencilFuncSeparate(GL_FRONT, as_enum(x[0]), as_int(at(slot_GL_STENCIL_REF)),
                               as_uint(at(slot_GL_STENCIL_VALUE_MASK)));
        break;
    case slot_GL_STENCIL_FAIL:
        gl.StencilOpSeparate(GL_FRONT, as_enum(x[0]), as_enum(at(slot_GL_STENCIL_PASS_DEPTH_FAIL)),
                             as_enum(at(slot_GL_STENCIL_PASS_DEPTH_PASS)));
        break;
    case slot_GL_STENCIL_WRITEMASK: gl.StencilMaskSeparate(GL_FRONT, as_uint(x[0])); break;
    case slot_GL_STENCIL_BACK_FUNC:
        gl.StencilFuncSeparate(GL_BACK, as_enum(x[0]), as_int(at(slot_GL_STENCIL_BACK_REF)),
                               as_uint(at(slot_GL_STENCIL_BACK_VALUE_MASK)));
        break;
    case slot_GL_STENCIL_BACK_FAIL:
        gl.StencilOpSeparate(GL_BACK, as_enum(x[0]), as_enum(at(slot_GL_STENCIL_BACK_PASS_DEPTH_FAIL)),
                             as_enum(at(slot_GL_STENCIL_BACK_PASS_DEPTH_PASS)));
        break;
    case slot_GL_STENCIL_BACK_WRITEMASK: gl.StencilMaskSeparate(GL_BACK, as_uint(x[0])); break;
    case slot_GL_STENCIL_CLEAR_VALUE: gl.ClearStencil(as_int(x[0])); break;
    case slot_GL_BLEND_SRC_RGB:
        gl.BlendFuncSeparate(as_enum(x[0]), as_enum(at(slot_GL_BLEND_DST_RGB)), as_enum(at(slot_GL_BLEND_SRC_ALPHA)),
                             as_enum(at(slot_GL_BLEND_DST_ALPHA)));
        break;
    case slot_GL_BLEND_EQUATION_RGB:
        gl.BlendEquationSeparate(as_enum(x[0]), as_enum(at(slot_GL_BLEND_EQUATION_ALPHA)));
        break;
    case slot_GL_BLEND_COLOR: gl.BlendColor(as_float(x[0]), as_float(x[1]), as_float(x[2]), as_float(x[3])); break;
    case slot_GL_COLOR_CLEAR_VALUE:
        gl.ClearColor(as_float(x[0]), as_float(x[1]), as_float(x[2]), as_float(x[3]));
        break;
    case slot_GL_LOGIC_OP_MODE: gl.LogicOp(as_enum(x[0])); break;
    case slot_GL_CULL_FACE_MODE: gl.CullFace(as_enum(x[0])); break;
    case slot_GL_FRONT_FACE: gl.FrontFace(as_enum(x[0])); break;
    case slot_GL_POLYGON_MODE: gl.PolygonMode(GL_FRONT_AND_BACK, as_enum(x[0])); break;
    case slot_GL_POLYGON_OFFSET_FACTOR:
        if (gl.ARB_polygon_offset_clamp)
            gl.PolygonOffsetClamp(as_float(x[0]), as_float(at(slot_GL_POLYGON_OFFSET_UNITS)),
                                  as_float(at(slot_GL_POLYGON_OFFSET_CLAMP)));
        else
            gl.PolygonOffset(as_float(x[0]), as_float(at(slot_GL_POLYGON_OFFSET_UNITS)));
        break;
    case slot_GL_CLIP_ORIGIN: gl.ClipControl(as_enum(x[0]), as_enum(at(slot_GL_CLIP_DEPTH_MODE))); break;
    case slot_GL_PROVOKING_VERTEX: gl.ProvokingVertex(as_enum(x[0])); break;
    case slot_GL_PATCH_VERTICES: gl.PatchParameteri(GL_PATCH_VERTICES, as_int(x[0])); break;
    case slot_GL_LINE_WIDTH: gl.LineWidth(as_float(x[0])); break;
    case slot_GL_POINT_SIZE: gl.PointSize(as_float(x[0])); break;
    case slot_GL_PRIMITIVE_RESTART_INDEX: gl.PrimitiveRestartIndex(as_uint(x[0])); break;
    case slot_GL_SAMPLE_COVERAGE_VALUE:
        gl.SampleCoverage(as_float(x[0]), at(slot_GL_SAMPLE_COVERAGE_INVERT) != 0.0 ? GL_TRUE : GL_FALSE);
        break;
    case slot_GL_MIN_SAMPLE_SHADING_VALUE: gl.MinSampleShading(as_float(x[0])); break;
    case slot_GL_PACK_ALIGNMENT: case slot_GL_PACK_ROW_LENGTH: case slot_GL_PACK_IMAGE_HEIGHT:
    case slot_GL_PACK_SKIP_ROWS: case slot_GL_PACK_SKIP_PIXELS: case slot_GL_PACK_SKIP_IMAGES:
    case slot_GL_PACK_SWAP_BYTES: case slot_GL_PACK_LSB_FIRST: case slot_GL_UNPACK_ALIGNMENT:
    case slot_GL_UNPACK_ROW_LENGTH: case slot_GL_UNPACK_IMAGE_HEIGHT: case slot_GL_UNPACK_SKIP_ROWS:
    case slot_GL_UNPACK_SKIP_PIXELS: case slot_GL_UNPACK_SKIP_IMAGES: case slot_GL_UNPACK_SWAP_BYTES:
    case slot_GL_UNPACK_LSB_FIRST:
        gl.PixelStorei(r.e, as_int(x[0]));
        break;
    default: break;  // written with its group's first row
    }
}

void read_row(const GladGLContext& gl, int slot, Values& v) {
    const Row& r = kRows[slot];
    double* x = v[slot].data();
    switch (r.kind) {
    case Enable: x[0] = gl.IsEnabled(r.e) ? 1 : 0; return;
    case Float: {
        // GL 4.5 has no polygon offset clamp without the extension; asking would raise an error.
        if (slot == slot_GL_POLYGON_OFFSET_CLAMP && !gl.ARB_polygon_offset_clamp) return;
        GLfloat f[4] = {0, 0, 0, 0};
        gl.GetFloatv(r.e, f);
        for (int k = 0; k < r.count; ++k) x[k] = f[k];
        return;
    }
    case Bool: {
        GLboolean b[4] = {0, 0, 0, 0};
        gl.GetBooleanv(r.e, b);
        for (int k = 0; k < r.count; ++k) x[k] = b[k];
        return;
    }
    default: {
        GLint n[4] = {0, 0, 0, 0};
        gl.GetIntegerv(r.e, n);
        for (int k = 0; k < r.count; ++k) x[k] = n[k];
        return;
    }
    }
}

void read_indexed(const GladGLContext& gl, const IndexedRow& r, GLuint i, double* x) {
    switch (r.family) {
    case Family::BufferRange: {
        GLint name = 0;
        gl.GetIntegeri_v(r.e, i, &name);
        x[0] = name;
        if (name == 0) return;  // an empty binding has no range (GL reports 0, 0)
        GLint64 start = 0, size = 0;
        gl.GetInteger64i_v(r.start_e, i, &start);
        gl.GetInteger64i_v(r.size_e, i, &size);
        x[1] = double(start);
        x[2] = double(size);
        return;
    }
    case Family::BlendEnable:
    case Family::ScissorEnable: x[0] = gl.IsEnabledi(r.e, i) ? 1 : 0; return;
    case Family::Viewport: {
        GLfloat f[4];
        gl.GetFloati_v(r.e, i, f);
        for (int k = 0; k < 4; ++k) x[k] = f[k];
        return;
    }
    case Family::ScissorBox: {
        GLint n[4];
        gl.GetIntegeri_v(r.e, i, n);
        for (int k = 0; k < 4; ++k) x[k] = n[k];
        return;
    }
    case Family::DepthRange: {
        GLdouble d[2];
        gl.GetDoublei_v(r.e, i, d);
        x[0] = d[0];
        x[1] = d[1];
        return;
    }
    case Family::ColorMask: {
        GLboolean b[4];
        gl.GetBooleani_v(r.e, i, b);
        for (int k = 0; k < 4; ++k) x[k] = b[k];
        return;
    }
    case Family::SampleMask: {
        GLint mask = 0;
        gl.GetIntegeri_v(r.e, i, &mask);
        x[0] = double(GLuint(mask));
        return;
    }
    case Family::Texture:
    case Family::Sampler: {
        GLint name = 0;
        gl.GetIntegerv(r.e, &name);  // for the active unit (capture walks the units)
        x[0] = name;
        return;
    }
    case Family::ImageUnit: {
        GLint name = 0;
        gl.GetIntegeri_v(GL_IMAGE_BINDING_NAME, i, &name);
        x[0] = name;
        // An empty unit's level, layer, access and format mean nothing; restore writes the
        // defaults for them, so reading them would only cost five queries per unit.
        if (name == 0) return;
        GLint level = 0, layered = 0, layer = 0, access = 0, format = 0;
        gl.GetIntegeri_v(GL_IMAGE_BINDING_LEVEL, i, &level);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_LAYERED, i, &layered);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_LAYER, i, &layer);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_ACCESS, i, &access);
        gl.GetIntegeri_v(GL_IMAGE_BINDING_FORMAT, i, &format);
        x[1] = level;
        x[2] = layered ? -1.0 - layer : layer;  // sign carries "layered"
        x[3] = double(access) * 65536.0 + double(format);
        return;
    }
    }
}

void write_indexed(const GladGLContext& gl, const IndexedRow& r, GLuint i, const double* x) {
    switch (r.family) {
    case Family::BufferRange: {
        const GLuint name = as_uint(x[0]);
        if (name != 0 && x[2] > 0.0)
            gl.BindBufferRange(r.target, i, name, static_cast<GLintptr>(x[1]), static_cast<GLsizeiptr>(x[2]));
        else
            gl.BindBufferBase(r.target, i, name);
        return;
    }
    case Family::BlendEnable:
    case Family::ScissorEnable:
        if (x[0] != 0.0) gl.Enablei(r.e, i); else gl.Disablei(r.e, i);
        return;
    case Family::Viewport: gl.ViewportIndexedf(i, as_float(x[0]), as_float(x[1]), as_float(x[2]), as_float(x[3])); return;
    case Family::ScissorBox: gl.ScissorIndexed(i, as_int(x[0]), as_int(x[1]), as_int(x[2]), as_int(x[3])); return;
    case Family::DepthRange: gl.DepthRangeIndexed(i, x[0], x[1]); return;
    case Family::ColorMask: gl.ColorMaski(i, x[0] != 0.0, x[1] != 0.0, x[2] != 0.0, x[3] != 0.0); return;
    case Family::SampleMask: gl.SampleMaski(i, as_uint(x[0])); return;
    case Family::Texture: gl.BindTexture(r.target, as_uint(x[0])); return;  // the unit is active
    case Family::Sampler: gl.BindSampler(i, as_uint(x[0])); return;
    case Family::ImageUnit: {
        const bool layered = x[2] < 0.0;
        const GLint layer = layered ? as_int(-1.0 - x[2]) : as_int(x[2]);
        const auto packed = static_cast<long long>(x[3]);
        GLenum access = GLenum(packed / 65536);
        GLenum format = GLenum(packed % 65536);
        if (access == 0) access = GL_READ_ONLY;  // an empty unit: GL's defaults
        if (format == 0) format = GL_R8;
        gl.BindImageTexture(i, as_uint(x[0]), as_int(x[1]), layered ? GL_TRUE : GL_FALSE, layer, access, format);
        return;
    }
    }
}

// How many indices of row `r` this context and scope have.
int index_count(const GladGLContext& gl, const IndexedRow& r, const StateScope& scope) {
    int n = extent_of(r.extent, scope);
    if (r.family == Family::BufferRange) {
        GLint max = 0;
        gl.GetIntegerv(r.max_e, &max);
        n = std::min(n, int(max));
    }
    return std::max(n, 0);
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
    for (const IndexedRow& r : kIndexedRows) {
        if (r.family != Family::BufferRange) continue;
        gl.GetIntegerv(r.max_e, &v);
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
    for (int slot = 0; slot < kSlotCount; ++slot) read_row(gl, slot, s.values_);

    // Indexed rows: items in row order, each row's indices in a run.
    size_t total = 0;
    int counts[kIndexedRowCount];
    for (int r = 0; r < kIndexedRowCount; ++r) {
        counts[r] = index_count(gl, kIndexedRows[r], scope);
        total += size_t(counts[r]);
    }
    s.indexed_.reserve(total);
    for (int r = 0; r < kIndexedRowCount; ++r) {
        if (kIndexedRows[r].family == Family::Texture || kIndexedRows[r].family == Family::Sampler) continue;
        for (int i = 0; i < counts[r]; ++i) {
            Indexed it{uint16_t(r), uint16_t(i), {0, 0, 0, 0}};
            read_indexed(gl, kIndexedRows[r], GLuint(i), it.v);
            s.indexed_.push_back(it);
        }
    }
    // Texture units: one glActiveTexture per unit, every target and the sampler under it.
    const GLenum active = as_enum(s.values_[slot_GL_ACTIVE_TEXTURE][0]);
    for (int unit = 0; unit < scope.texture_units; ++unit) {
        gl.ActiveTexture(GL_TEXTURE0 + GLenum(unit));
        for (int r = kFirstTextureRow; r <= kFirstTextureRow + kTextureRowCount; ++r) {
            Indexed it{uint16_t(r), uint16_t(unit), {0, 0, 0, 0}};
            read_indexed(gl, kIndexedRows[r], GLuint(unit), it.v);
            s.indexed_.push_back(it);
        }
    }
    if (scope.texture_units > 0) gl.ActiveTexture(active);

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
    // One pass over the table, split where the indexed ranges must be replayed.
    int slot = 0;
    for (; slot < kFirstGenericBuffer; ++slot) write_row(gl, slot, values_);
    size_t k = 0;
    for (; k < indexed_.size() && kIndexedRows[indexed_[k].row].family == Family::BufferRange; ++k)
        write_indexed(gl, kIndexedRows[indexed_[k].row], indexed_[k].index, indexed_[k].v);
    for (; slot < kSlotCount; ++slot) write_row(gl, slot, values_);
    int unit = -1;
    for (; k < indexed_.size(); ++k) {
        const Indexed& it = indexed_[k];
        const IndexedRow& r = kIndexedRows[it.row];
        if (r.family == Family::Texture && it.index != unit) {
            unit = it.index;
            gl.ActiveTexture(GL_TEXTURE0 + GLenum(unit));
        }
        write_indexed(gl, r, it.index, it.v);
    }
    gl.ActiveTexture(as_enum(values_[slot_GL_ACTIVE_TEXTURE][0]));
    if (gl.KHR_debug || gl.VERSION_4_3)
        gl.DebugMessageCallback(reinterpret_cast<GLDEBUGPROC>(const_cast<void*>(debug_callback_)), debug_user_);
}

std::vector<std::string> StateSnapshot::differences(const StateSnapshot& after) const {
    std::vector<std::string> out;
    auto fmt = [](const double* v, int count) {
        std::string s;
        for (int k = 0; k < count; ++k) {
            char buf[48];
            std::snprintf(buf, sizeof buf, "%s%g", k ? "," : " ", v[k]);
            s += buf;
        }
        return s;
    };
    for (int slot = 0; slot < kSlotCount; ++slot) {
        const Row& r = kRows[slot];
        if (std::equal(values_[slot].begin(), values_[slot].begin() + r.count, after.values_[slot].begin())) continue;
        out.push_back(std::string(r.name) + ":" + fmt(values_[slot].data(), r.count) + " ->" +
                      fmt(after.values_[slot].data(), r.count));
    }
    if (indexed_.size() != after.indexed_.size()) {
        out.push_back("snapshots of different scope");
    } else {
        for (size_t k = 0; k < indexed_.size(); ++k) {
            const Indexed& a = indexed_[k];
            const Indexed& b = after.indexed_[k];
            const IndexedRow& r = kIndexedRows[a.row];
            if (a.row == b.row && a.index == b.index && std::equal(a.v, a.v + r.count, b.v)) continue;
            const bool unit = r.family == Family::Texture || r.family == Family::Sampler;
            out.push_back(std::string(r.name) + (unit ? " unit " : " index ") + std::to_string(a.index) + ":" +
                          fmt(a.v, r.count) + " ->" + fmt(b.v, r.count));
        }
    }
    if (debug_callback_ != after.debug_callback_ || debug_user_ != after.debug_user_)
        out.push_back("GL_DEBUG_CALLBACK_FUNCTION/USER_PARAM changed");
    return out;
}

void set_default_render_state(const GladGLContext& gl) {
    // The table's start values, written by the same writers restore uses.
    static const Values start = [] {
        Values v{};
        for (int slot = 0; slot < kSlotCount; ++slot)
            for (int k = 0; k < 4; ++k) v[slot][k] = kRows[slot].start_value[k];
        return v;
    }();
    for (int slot = 0; slot < kSlotCount; ++slot)
        if (kRows[slot].start == Start) write_row(gl, slot, start);
    // Indexed state of the indices a plugin uses (StateScope{}); the host's others, which
    // restore() does not cover, are left alone.
    const StateScope scope;
    for (const IndexedRow& r : kIndexedRows) {
        if (!r.start) continue;
        const int n = extent_of(r.extent, scope);
        for (int i = 0; i < n; ++i) write_indexed(gl, r, GLuint(i), r.start_value);
    }
}

}  // namespace antumbra::gl
