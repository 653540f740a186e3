#include "material_renderer.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace viewer {

namespace host = antumbra::host;
namespace agl = antumbra::gl;

namespace {

const char* kVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_model_view;       // camera-relative, formed in double on the CPU
uniform mat4 u_projection;
uniform mat3 u_normal_to_world;
out vec3 v_normal;
out vec2 v_uv;
void main() {
    v_normal = u_normal_to_world * a_normal;
    v_uv = a_uv;
    gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0));
}
)";

const char* kFragment = R"(
in vec3 v_normal;
in vec2 v_uv;
uniform uint u_instance;
uniform vec4 u_base_color;
uniform bool u_textured;
uniform sampler2D u_base_texture;
uniform vec2 u_metallic_roughness;
layout(location = 0) out vec4 o_normal;
layout(location = 1) out uvec2 o_ids;
layout(location = 2) out vec4 o_albedo;
layout(location = 3) out vec2 o_material;
void main() {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;  // two-sided: open meshes are seen from both sides
    vec4 base = u_base_color;
    if (u_textured) base *= texture(u_base_texture, v_uv);
    o_normal = vec4(n, 1.0);
    o_ids = uvec2(u_instance + 1u, uint(gl_PrimitiveID));
    o_albedo = vec4(base.rgb, 1.0);
    o_material = u_metallic_roughness;
}
)";

}  // namespace

MaterialRenderer::MaterialRenderer(const GladGLContext& gl, const host::Scene& scene) : gl_(gl), scene_(scene) {
    std::string error;
    program_ = agl::build_program(gl, {{GL_VERTEX_SHADER, kVertex}, {GL_FRAGMENT_SHADER, kFragment}}, "", error);
    if (!program_) throw std::runtime_error("material G-buffer shader: " + error);
    for (const host::Mesh& m : scene.meshes) {
        GpuMesh g;
        g.buffers = host::upload_mesh(gl, m);
        g.has_uvs = m.uvs.size() == m.positions.size() / 3 * 2;
        if (g.has_uvs) {
            const GLuint vao = g.buffers.vao.get();
            g.uvs = agl::make_buffer(gl);
            gl.NamedBufferStorage(g.uvs.get(), GLsizeiptr(m.uvs.size() * 4), m.uvs.data(), 0);
            gl.VertexArrayVertexBuffer(vao, 2, g.uvs.get(), 0, 8);
            gl.VertexArrayAttribFormat(vao, 2, 2, GL_FLOAT, GL_FALSE, 0);
            gl.VertexArrayAttribBinding(vao, 2, 2);
            gl.EnableVertexArrayAttrib(vao, 2);
        }
        meshes_.push_back(std::move(g));
    }
    for (const host::TextureImage& img : scene.textures) {
        agl::Texture t = agl::make_texture(gl, GL_TEXTURE_2D);
        const int levels = 1 + int(std::floor(std::log2(double(std::max(img.width, img.height)))));
        gl.TextureStorage2D(t.get(), levels, GL_SRGB8_ALPHA8, img.width, img.height);
        // glTF images are stored top row first with v = 0 at the top: upload as is and
        // sample with the file's uv, the two flips cancel.
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TextureSubImage2D(t.get(), 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
        gl.GenerateTextureMipmap(t.get());
        gl.TextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        gl.TextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        textures_.push_back(std::move(t));
    }
    fbo_ = agl::make_framebuffer(gl);
}

void MaterialRenderer::attach(const host::GBuffer& g) {
    const GladGLContext& gl = gl_;
    if (g.width() != width_ || g.height() != height_ || !material_) {
        material_ = agl::make_texture(gl, GL_TEXTURE_2D);
        gl.TextureStorage2D(material_.get(), 1, GL_RG8, g.width(), g.height());
        gl.TextureParameteri(material_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TextureParameteri(material_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        width_ = g.width();
        height_ = g.height();
    }
    const GLuint f = fbo_.get();
    gl.NamedFramebufferTexture(f, GL_DEPTH_STENCIL_ATTACHMENT, g.depth_stencil(), 0);
    gl.NamedFramebufferTexture(f, GL_COLOR_ATTACHMENT0, g.normals(), 0);
    gl.NamedFramebufferTexture(f, GL_COLOR_ATTACHMENT1, g.ids(), 0);
    gl.NamedFramebufferTexture(f, GL_COLOR_ATTACHMENT2, g.albedo(), 0);
    gl.NamedFramebufferTexture(f, GL_COLOR_ATTACHMENT3, material_.get(), 0);
    const GLenum draw[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
    gl.NamedFramebufferDrawBuffers(f, 4, draw);
    if (gl.CheckNamedFramebufferStatus(f, GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("material G-buffer framebuffer incomplete");
}

void MaterialRenderer::draw(const host::Camera& camera) const {
    const GladGLContext& gl = gl_;
    host::begin_gbuffer_pass(gl, fbo_.get(), camera, 4);
    gl.Viewport(0, 0, width_, height_);

    const GLuint prog = program_.get();
    gl.UseProgram(prog);
    const GLint u_mv = gl.GetUniformLocation(prog, "u_model_view");
    const GLint u_n = gl.GetUniformLocation(prog, "u_normal_to_world");
    const GLint u_id = gl.GetUniformLocation(prog, "u_instance");
    const GLint u_color = gl.GetUniformLocation(prog, "u_base_color");
    const GLint u_textured = gl.GetUniformLocation(prog, "u_textured");
    const GLint u_mr = gl.GetUniformLocation(prog, "u_metallic_roughness");
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_base_texture"), 0);
    const glm::mat4 proj(camera.projection);
    gl.UniformMatrix4fv(gl.GetUniformLocation(prog, "u_projection"), 1, GL_FALSE, glm::value_ptr(proj));
    for (size_t i = 0; i < scene_.instances.size(); ++i) {
        const host::Instance& inst = scene_.instances[i];
        if (inst.flags & ANTUMBRA_INSTANCE_HIDDEN) continue;
        const glm::mat4 mv(camera.view * inst.model);
        const glm::mat3 nm(glm::transpose(glm::inverse(glm::dmat3(inst.model))));
        gl.UniformMatrix4fv(u_mv, 1, GL_FALSE, glm::value_ptr(mv));
        gl.UniformMatrix3fv(u_n, 1, GL_FALSE, glm::value_ptr(nm));
        gl.Uniform1ui(u_id, GLuint(i));
        const GpuMesh& g = meshes_[inst.mesh];
        // Without a material: the host's colour, a dielectric of medium roughness.
        glm::vec4 base(inst.color, 1.0f);
        glm::vec2 mr(0.0f, 0.55f);
        bool textured = false;
        if (inst.material >= 0 && size_t(inst.material) < scene_.materials.size()) {
            const host::Material& m = scene_.materials[size_t(inst.material)];
            base = m.base_color;
            mr = glm::vec2(m.metallic, m.roughness);
            textured = g.has_uvs && m.base_color_texture >= 0 && size_t(m.base_color_texture) < textures_.size();
            if (textured) gl.BindTextureUnit(0, textures_[size_t(m.base_color_texture)].get());
        }
        gl.Uniform4fv(u_color, 1, glm::value_ptr(base));
        gl.Uniform1i(u_textured, textured);
        gl.Uniform2fv(u_mr, 1, glm::value_ptr(mr));
        gl.BindVertexArray(g.buffers.vao.get());
        gl.DrawElements(GL_TRIANGLES, g.buffers.index_count, GL_UNSIGNED_INT, nullptr);
    }
    gl.BindTextureUnit(0, 0);
    host::end_gbuffer_pass(gl);
}

}  // namespace viewer
