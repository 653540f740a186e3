#include "host/gbuffer.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cstring>
#include <stdexcept>

namespace antumbra::host {

namespace {

const char* kGBufferVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model_view;       // camera-relative, formed in double on the CPU
uniform mat4 u_projection;
uniform mat3 u_normal_to_world;
out vec3 v_normal;
void main() {
    v_normal = u_normal_to_world * a_normal;
    gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0));
}
)";

const char* kGBufferFragment = R"(
in vec3 v_normal;
uniform uint u_instance;
uniform vec3 u_albedo;
layout(location = 0) out vec4 o_normal;
layout(location = 1) out uvec2 o_ids;
layout(location = 2) out vec4 o_albedo;
void main() {
    vec3 n = normalize(v_normal);
    // Two-sided surfaces: the normal faces the viewer.
    if (!gl_FrontFacing) n = -n;
    o_normal = vec4(n, 1.0);
    o_ids = uvec2(u_instance + 1u, uint(gl_PrimitiveID));
    o_albedo = vec4(u_albedo, 1.0);
}
)";

gl::Texture make_2d(const GladGLContext& gl, GLenum format, int w, int h) {
    gl::Texture t = gl::make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(t.get(), 1, format, w, h);
    const bool integer = format == GL_RG32UI || format == GL_R32UI;
    const GLint filter = integer || format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8 ? GL_NEAREST : GL_LINEAR;
    gl.TextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, filter);
    gl.TextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, filter);
    gl.TextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

glm::mat4 to_float(const glm::dmat4& m) { return glm::mat4(m); }

}  // namespace

GBuffer::GBuffer(const GladGLContext& gl, int width, int height, GBufferOptions options)
    : gl_(gl), width_(width), height_(height) {
    GLint max_size = 0;
    gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size)
        throw std::runtime_error("a " + std::to_string(width) + "x" + std::to_string(height) +
                                 " G-buffer does not fit this GL's texture size limit (1 to " +
                                 std::to_string(max_size) + " per side)");
    depth_stencil_ = make_2d(gl, options.depth_format, width, height);
    normals_ = make_2d(gl, GL_RGBA16F, width, height);
    ids_ = make_2d(gl, GL_RG32UI, width, height);
    albedo_ = make_2d(gl, GL_RGBA8, width, height);
    visibility_ = make_2d(gl, options.output_format, width, height);
    color_ = make_2d(gl, GL_RGBA8, width, height);
    fbo_ = gl::make_framebuffer(gl);
    // A depth-only format (GL_DEPTH_COMPONENT32F, 16, 24) has no stencil to attach.
    GLint stencil_bits = 0;
    gl.GetTextureLevelParameteriv(depth_stencil_.get(), 0, GL_TEXTURE_STENCIL_SIZE, &stencil_bits);
    gl.NamedFramebufferTexture(fbo_.get(), stencil_bits > 0 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                               depth_stencil_.get(), 0);
    gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, normals_.get(), 0);
    gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT1, ids_.get(), 0);
    gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT2, albedo_.get(), 0);
    const GLenum draw[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    gl.NamedFramebufferDrawBuffers(fbo_.get(), 3, draw);
    if (gl.CheckNamedFramebufferStatus(fbo_.get(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("G-buffer framebuffer incomplete");
}

antumbra_frame_desc GBuffer::frame(const Camera& camera, uint32_t stencil_mask, const int viewport[4]) const {
    antumbra_frame_desc f{};
    f.struct_size = sizeof f;
    f.depth_range = camera.depth_range;
    std::memcpy(f.view, glm::value_ptr(camera.view), sizeof f.view);
    std::memcpy(f.projection, glm::value_ptr(camera.projection), sizeof f.projection);
    f.viewport[0] = viewport ? viewport[0] : 0;
    f.viewport[1] = viewport ? viewport[1] : 0;
    f.viewport[2] = viewport ? viewport[2] : width_;
    f.viewport[3] = viewport ? viewport[3] : height_;
    f.depth_texture = depth_stencil_.get();
    f.normal_texture = normals_.get();
    f.normal_encoding = ANTUMBRA_NORMALS_SIGNED;
    f.depth_stencil.name = depth_stencil_.get();
    f.depth_stencil.target = ANTUMBRA_GL_TEXTURE_2D;
    f.stencil_mask = stencil_mask;
    f.output_texture = visibility_.get();
    return f;
}

SceneRenderer::SceneRenderer(const GladGLContext& gl, const Scene& scene) : gl_(gl), scene_(scene) {
    std::string error;
    program_ = gl::build_program(gl, {{GL_VERTEX_SHADER, kGBufferVertex}, {GL_FRAGMENT_SHADER, kGBufferFragment}}, "",
                                 error);
    if (!program_) throw std::runtime_error("G-buffer shader: " + error);
    for (const Mesh& m : scene.meshes) meshes_.push_back(upload_mesh(gl, m));
    triangles_ = scene.triangle_count();
}

MeshBuffers upload_mesh(const GladGLContext& gl, const Mesh& m) {
    MeshBuffers g;
    g.positions = gl::make_buffer(gl);
    gl.NamedBufferStorage(g.positions.get(), GLsizeiptr(m.positions.size() * 4), m.positions.data(), 0);
    g.normals = gl::make_buffer(gl);
    gl.NamedBufferStorage(g.normals.get(), GLsizeiptr(m.normals.size() * 4), m.normals.data(), 0);
    g.indices = gl::make_buffer(gl);
    gl.NamedBufferStorage(g.indices.get(), GLsizeiptr(std::max<size_t>(m.indices.size(), 1) * 4),
                          m.indices.empty() ? nullptr : m.indices.data(), 0);
    g.vao = gl::make_vertex_array(gl);
    const GLuint vao = g.vao.get();
    gl.VertexArrayVertexBuffer(vao, 0, g.positions.get(), 0, 12);
    gl.VertexArrayVertexBuffer(vao, 1, g.normals.get(), 0, 12);
    gl.VertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
    gl.VertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, 0);
    gl.VertexArrayAttribBinding(vao, 0, 0);
    gl.VertexArrayAttribBinding(vao, 1, 1);
    gl.EnableVertexArrayAttrib(vao, 0);
    gl.EnableVertexArrayAttrib(vao, 1);
    gl.VertexArrayElementBuffer(vao, g.indices.get());
    g.index_count = GLsizei(m.indices.size());
    return g;
}

void begin_gbuffer_pass(const GladGLContext& gl, GLuint framebuffer, const Camera& camera, int colour_attachments) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);  // open meshes are seen from both sides
    gl.Disable(GL_STENCIL_TEST);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.StencilMask(0xFF);
    const bool reversed = camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE;
    gl.ClipControl(GL_LOWER_LEFT, reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    gl.DepthFunc(reversed ? GL_GREATER : GL_LESS);
    const GLfloat zero[4] = {0, 0, 0, 0};
    const GLuint zero_ids[4] = {0, 0, 0, 0};
    for (int i = 0; i < colour_attachments; ++i) {
        if (i == 1) gl.ClearBufferuiv(GL_COLOR, i, zero_ids);
        else gl.ClearBufferfv(GL_COLOR, i, zero);
    }
    gl.ClearBufferfi(GL_DEPTH_STENCIL, 0, reversed ? 0.0f : 1.0f, 0);
}

void end_gbuffer_pass(const GladGLContext& gl) {
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    gl.DepthFunc(GL_LESS);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void SceneRenderer::draw_gbuffer(const GBuffer& target, const Camera& camera, const int viewport[4]) const {
    const GladGLContext& gl = gl_;
    begin_gbuffer_pass(gl, target.framebuffer(), camera, 3);
    if (viewport)
        gl.Viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    else
        gl.Viewport(0, 0, target.width(), target.height());

    gl.UseProgram(program_.get());
    const GLint u_mv = gl.GetUniformLocation(program_.get(), "u_model_view");
    const GLint u_p = gl.GetUniformLocation(program_.get(), "u_projection");
    const GLint u_n = gl.GetUniformLocation(program_.get(), "u_normal_to_world");
    const GLint u_id = gl.GetUniformLocation(program_.get(), "u_instance");
    const GLint u_albedo = gl.GetUniformLocation(program_.get(), "u_albedo");
    const glm::mat4 proj = to_float(camera.projection);
    gl.UniformMatrix4fv(u_p, 1, GL_FALSE, glm::value_ptr(proj));
    for (size_t i = 0; i < scene_.instances.size(); ++i) {
        const Instance& inst = scene_.instances[i];
        if (inst.flags & ANTUMBRA_INSTANCE_HIDDEN) continue;
        const glm::mat4 mv = to_float(camera.view * inst.model);
        const glm::mat3 nm = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(inst.model))));
        gl.UniformMatrix4fv(u_mv, 1, GL_FALSE, glm::value_ptr(mv));
        gl.UniformMatrix3fv(u_n, 1, GL_FALSE, glm::value_ptr(nm));
        gl.Uniform1ui(u_id, GLuint(i));
        gl.Uniform3fv(u_albedo, 1, glm::value_ptr(inst.color));
        const MeshBuffers& g = meshes_[inst.mesh];
        gl.BindVertexArray(g.vao.get());
        gl.DrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
    }
    end_gbuffer_pass(gl);
}

}  // namespace antumbra::host
