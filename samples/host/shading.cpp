#include "host/shading.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <stdexcept>

namespace antumbra::host {

namespace {
const char* kShadeFragment = R"(
in vec2 v_uv;
uniform sampler2D u_depth;
uniform sampler2D u_normals;
uniform sampler2D u_albedo;
uniform sampler2D u_visibility;
uniform sampler2D u_ao;
uniform bool u_has_visibility;
uniform bool u_has_ao;
uniform mat4 u_inverse_projection;
uniform mat3 u_world_to_view;       // rotation part of the view matrix
uniform int u_light_type;           // antumbra_light_type
uniform vec3 u_light_view;          // light position in view space (or direction towards it)
uniform vec3 u_spot_axis_view;
uniform float u_spot_cos;
uniform bool u_zero_to_one;
out vec4 o_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = texelFetch(u_depth, p, 0).r;
    vec4 albedo = texelFetch(u_albedo, p, 0);
    if (albedo.a == 0.0) { o_color = vec4(0.16, 0.18, 0.22, 1.0); return; }  // background
    vec3 ndc = vec3(v_uv * 2.0 - 1.0, u_zero_to_one ? d : d * 2.0 - 1.0);
    vec4 vp = u_inverse_projection * vec4(ndc, 1.0);
    vec3 pos = vp.xyz / vp.w;
    vec3 n = normalize(u_world_to_view * texelFetch(u_normals, p, 0).xyz);
    vec3 l;
    float attenuation = 1.0;
    if (u_light_type == 1) {
        l = normalize(u_light_view);
    } else {
        vec3 to_light = u_light_view - pos;
        l = normalize(to_light);
        if (u_light_type == 2) {
            float c = dot(-l, u_spot_axis_view);
            attenuation = smoothstep(u_spot_cos, mix(u_spot_cos, 1.0, 0.2), c);
        }
    }
    float visibility = u_has_visibility ? clamp(texelFetch(u_visibility, p, 0).r, 0.0, 1.0) : 1.0;
    float ao = u_has_ao ? clamp(texelFetch(u_ao, p, 0).r, 0.0, 1.0) : 1.0;
    vec3 v = normalize(-pos);
    vec3 h = normalize(l + v);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), 48.0) * 0.35 : 0.0;
    vec3 c = albedo.rgb * (0.18 * ao) + visibility * attenuation * (albedo.rgb * diffuse * 0.95 + vec3(specular));
    // No light (ANTUMBRA_LIGHT_NONE: an ambient-occlusion frame): the ambient term alone, at
    // full strength, so the image shows the accessibility. Shaded as a light, its zero
    // position put a point light at the world's origin, whose highlight on the floor read as
    // a light streak in the benchmark's AO images.
    if (u_light_type == 0) c = albedo.rgb * ao;
    o_color = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
)";
}  // namespace

Shader::Shader(const GladGLContext& gl) : gl_(gl) {
    std::string error;
    program_ = gl::build_program(gl, {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, kShadeFragment}},
                                 "", error);
    if (!program_) throw std::runtime_error("shading program: " + error);
    empty_vao_ = gl::make_vertex_array(gl);
    fbo_ = gl::make_framebuffer(gl);
}

void Shader::shade(const GBuffer& t, const Camera& camera, const antumbra_light_desc& light, GLuint visibility,
                   GLuint ambient_occlusion) const {
    const GladGLContext& gl = gl_;
    gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, t.color(), 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    gl.Viewport(0, 0, t.width(), t.height());
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLuint prog = program_.get();
    gl.UseProgram(prog);
    const GLuint textures[5] = {t.depth_stencil(), t.normals(), t.albedo(), visibility ? visibility : t.albedo(),
                                ambient_occlusion ? ambient_occlusion : t.albedo()};
    const char* names[5] = {"u_depth", "u_normals", "u_albedo", "u_visibility", "u_ao"};
    for (int i = 0; i < 5; ++i) {
        gl.BindTextureUnit(GLuint(i), textures[i]);
        gl.Uniform1i(gl.GetUniformLocation(prog, names[i]), i);
    }
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_has_visibility"), visibility != 0);
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_has_ao"), ambient_occlusion != 0);
    const glm::mat4 inv_p(glm::inverse(camera.projection));
    gl.UniformMatrix4fv(gl.GetUniformLocation(prog, "u_inverse_projection"), 1, GL_FALSE, glm::value_ptr(inv_p));
    const glm::mat3 rot(glm::dmat3(camera.view));
    gl.UniformMatrix3fv(gl.GetUniformLocation(prog, "u_world_to_view"), 1, GL_FALSE, glm::value_ptr(rot));
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_light_type"), int(light.type));
    glm::dvec3 l;
    if (light.type == ANTUMBRA_LIGHT_DIRECTIONAL)
        l = glm::dmat3(camera.view) * -glm::dvec3(light.direction[0], light.direction[1], light.direction[2]);
    else
        l = glm::dvec3(camera.view * glm::dvec4(light.position[0], light.position[1], light.position[2], 1.0));
    const glm::vec3 lf(l);
    gl.Uniform3fv(gl.GetUniformLocation(prog, "u_light_view"), 1, glm::value_ptr(lf));
    glm::dvec3 axis = glm::dmat3(camera.view) * glm::dvec3(light.direction[0], light.direction[1], light.direction[2]);
    if (glm::length(axis) > 0) axis = glm::normalize(axis);
    const glm::vec3 af(axis);
    gl.Uniform3fv(gl.GetUniformLocation(prog, "u_spot_axis_view"), 1, glm::value_ptr(af));
    gl.Uniform1f(gl.GetUniformLocation(prog, "u_spot_cos"), float(std::cos(light.spot_angle)));
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_zero_to_one"), camera.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    for (int i = 0; i < 5; ++i) gl.BindTextureUnit(GLuint(i), 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace antumbra::host
