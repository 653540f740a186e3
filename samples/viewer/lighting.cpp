#include "lighting.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace viewer {

namespace host = antumbra::host;
namespace agl = antumbra::gl;

namespace {

constexpr int kMaxLights = int(LightRig::kMaxLights);
constexpr int kFirstLeftMaskUnit = 5;
constexpr int kFirstRightMaskUnit = kFirstLeftMaskUnit + kMaxLights;
constexpr int kAmbientLeftUnit = kFirstRightMaskUnit + kMaxLights;
constexpr int kAmbientRightUnit = kAmbientLeftUnit + 1;

const char* kShadeFragment = R"(
#define MAX_LIGHTS 8
uniform sampler2D u_depth;
uniform sampler2D u_normals;
uniform sampler2D u_albedo;
uniform sampler2D u_material;
uniform sampler2D u_mask_left[MAX_LIGHTS];
uniform sampler2D u_mask_right[MAX_LIGHTS];
uniform sampler2D u_ao_left;
uniform sampler2D u_ao_right;
uniform bool u_has_ao_left, u_has_ao_right;
uniform int u_wipe_x;
uniform vec2 u_size;
uniform mat4 u_inverse_projection;
uniform mat3 u_world_to_view;
uniform bool u_zero_to_one;
uniform int u_model;            // 0 metallic-roughness, 1 Blinn-Phong
uniform float u_ambient;
uniform int u_light_count;
uniform int u_type[MAX_LIGHTS];     // antumbra_light_type
uniform vec3 u_position[MAX_LIGHTS];  // view space
uniform vec3 u_direction[MAX_LIGHTS]; // view space: travel direction / axis / emitting normal
uniform float u_spot_cos[MAX_LIGHTS];
uniform float u_range[MAX_LIGHTS];
uniform vec3 u_radiance[MAX_LIGHTS];
out vec4 o_color;

const float PI = 3.14159265;

float ggx(float n_h, float a) {
    float a2 = a * a;
    float d = n_h * n_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}
float smith(float n_v, float n_l, float a) {
    float k = a * 0.5;
    return n_v / (n_v * (1.0 - k) + k) * n_l / (n_l * (1.0 - k) + k);
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 albedo = texelFetch(u_albedo, p, 0);
    if (albedo.a == 0.0) { o_color = vec4(0.035, 0.04, 0.055, 1.0); return; }  // background
    float d = texelFetch(u_depth, p, 0).r;
    vec2 uv = (vec2(p) + 0.5) / u_size;
    vec3 ndc = vec3(uv * 2.0 - 1.0, u_zero_to_one ? d : d * 2.0 - 1.0);
    vec4 vp = u_inverse_projection * vec4(ndc, 1.0);
    vec3 pos = vp.xyz / vp.w;
    vec3 n = normalize(u_world_to_view * texelFetch(u_normals, p, 0).xyz);
    vec3 v = normalize(-pos);
    vec2 mr = texelFetch(u_material, p, 0).rg;
    float metallic = mr.r, roughness = max(mr.g, 0.04);
    bool left = p.x < u_wipe_x;
    float ao = 1.0;
    if (left && u_has_ao_left) ao = clamp(texelFetch(u_ao_left, p, 0).r, 0.0, 1.0);
    if (!left && u_has_ao_right) ao = clamp(texelFetch(u_ao_right, p, 0).r, 0.0, 1.0);
    vec3 color = albedo.rgb * u_ambient * ao;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        vec3 l;
        float reach = 1.0;
        if (u_type[i] == 1) {
            l = -u_direction[i];
        } else {
            vec3 to_light = u_position[i] - pos;
            float dist = length(to_light);
            l = to_light / max(dist, 1e-6);
            if (u_range[i] > 0.0 && dist > u_range[i]) reach = 0.0;
            if (u_type[i] == 2) reach *= smoothstep(u_spot_cos[i], mix(u_spot_cos[i], 1.0, 0.2), dot(-l, u_direction[i]));
            // One-sided emitters (rect, disc) light only the half-space they face.
            if ((u_type[i] == 4 || u_type[i] == 5) && dot(-to_light, u_direction[i]) <= 0.0) reach = 0.0;
        }
        float n_l = dot(n, l);
        if (n_l <= 0.0 || reach == 0.0) continue;
        float visibility = clamp(left ? texelFetch(u_mask_left[i], p, 0).r : texelFetch(u_mask_right[i], p, 0).r, 0.0, 1.0);
        vec3 h = normalize(l + v);
        float n_h = max(dot(n, h), 0.0);
        vec3 direct;
        if (u_model == 0) {
            float n_v = max(dot(n, v), 1e-4);
            vec3 f0 = mix(vec3(0.04), albedo.rgb, metallic);
            vec3 f = f0 + (1.0 - f0) * pow(1.0 - max(dot(h, v), 0.0), 5.0);
            float a = roughness * roughness;
            vec3 specular = f * ggx(n_h, a) * smith(n_v, n_l, a) / (4.0 * n_v * n_l);
            vec3 diffuse = (1.0 - f) * (1.0 - metallic) * albedo.rgb;
            direct = (diffuse + PI * specular) * n_l;
        } else {
            direct = albedo.rgb * n_l * 0.95 + vec3(pow(n_h, 48.0) * 0.35);
        }
        color += visibility * reach * u_radiance[i] * direct;
    }
    o_color = vec4(color, 1.0);
}
)";

const char* kComposeFragment = R"(
uniform sampler2D u_color;
uniform sampler2D u_overlay;
uniform bool u_has_overlay;
uniform float u_opacity;
uniform ivec2 u_origin;
uniform int u_wipe_x;
uniform float u_exposure;
out vec4 o_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) - u_origin;
    vec3 c = texelFetch(u_color, p, 0).rgb;
    c = pow(1.0 - exp(-u_exposure * max(c, vec3(0.0))), vec3(1.0 / 2.2));
    if (u_has_overlay && (u_wipe_x < 0 || p.x < u_wipe_x)) {
        vec4 e = texelFetch(u_overlay, p, 0);
        c = mix(c, e.rgb, u_opacity * e.a);
    }
    if (u_wipe_x >= 0 && abs(p.x - u_wipe_x) < 1) c = vec3(1.0, 0.85, 0.3);
    o_color = vec4(c, 1.0);
}
)";

void uniform_i(const GladGLContext& gl, GLuint prog, const std::string& name, int v) {
    gl.Uniform1i(gl.GetUniformLocation(prog, name.c_str()), v);
}

}  // namespace

Lighting::Lighting(const GladGLContext& gl) : gl_(gl) {
    GLint units = 0;
    gl.GetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    if (units <= kAmbientRightUnit)
        throw std::runtime_error("the shading pass needs " + std::to_string(kAmbientRightUnit + 1) +
                                 " fragment texture units (8 lights per side of the wipe); this GL offers " +
                                 std::to_string(units));
    std::string error;
    shade_ = agl::build_program(gl, {{GL_VERTEX_SHADER, agl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, kShadeFragment}},
                                "", error);
    if (!shade_) throw std::runtime_error("viewer shading program: " + error);
    compose_ = agl::build_program(
        gl, {{GL_VERTEX_SHADER, agl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, kComposeFragment}}, "", error);
    if (!compose_) throw std::runtime_error("viewer compose program: " + error);
    empty_vao_ = agl::make_vertex_array(gl);
    fbo_ = agl::make_framebuffer(gl);
}

void Lighting::shade(const ShadingInputs& in) {
    const GladGLContext& gl = gl_;
    const host::GBuffer& g = *in.gbuffer;
    if (g.width() != width_ || g.height() != height_ || !color_) {
        color_ = agl::make_texture(gl, GL_TEXTURE_2D);
        gl.TextureStorage2D(color_.get(), 1, GL_RGBA16F, g.width(), g.height());
        width_ = g.width();
        height_ = g.height();
        gl.NamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, color_.get(), 0);
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    gl.Viewport(0, 0, width_, height_);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLuint prog = shade_.get();
    gl.UseProgram(prog);
    const GLuint gtex[4] = {g.depth_stencil(), g.normals(), g.albedo(), in.material};
    const char* gnames[4] = {"u_depth", "u_normals", "u_albedo", "u_material"};
    for (int i = 0; i < 4; ++i) {
        gl.BindTextureUnit(GLuint(i), gtex[i]);
        uniform_i(gl, prog, gnames[i], i);
    }
    const std::vector<ViewerLight>& lights = *in.lights;
    const int count = int(std::min(lights.size(), size_t(kMaxLights)));
    const host::Camera& cam = *in.camera;
    const glm::dmat3 rot(cam.view);
    for (int i = 0; i < kMaxLights; ++i) {
        const LightMasks* right = in.right ? in.right : in.left;
        // Units without a light get the albedo texture: every sampler must name something.
        gl.BindTextureUnit(GLuint(kFirstLeftMaskUnit + i), i < count ? in.left->mask(size_t(i)) : g.albedo());
        gl.BindTextureUnit(GLuint(kFirstRightMaskUnit + i), i < count ? right->mask(size_t(i)) : g.albedo());
        const std::string idx = "[" + std::to_string(i) + "]";
        uniform_i(gl, prog, "u_mask_left" + idx, kFirstLeftMaskUnit + i);
        uniform_i(gl, prog, "u_mask_right" + idx, kFirstRightMaskUnit + i);
        if (i >= count) continue;
        const antumbra_light_desc& d = lights[size_t(i)].desc;
        const glm::dvec3 pos(cam.view * glm::dvec4(d.position[0], d.position[1], d.position[2], 1.0));
        glm::dvec3 dir = rot * glm::dvec3(d.direction[0], d.direction[1], d.direction[2]);
        if (glm::length(dir) > 0) dir = glm::normalize(dir);
        const glm::vec3 radiance = lights[size_t(i)].enabled ? lights[size_t(i)].color * lights[size_t(i)].intensity
                                                              : glm::vec3(0.0f);
        uniform_i(gl, prog, "u_type" + idx, int(d.type));
        gl.Uniform3fv(gl.GetUniformLocation(prog, ("u_position" + idx).c_str()), 1, glm::value_ptr(glm::vec3(pos)));
        gl.Uniform3fv(gl.GetUniformLocation(prog, ("u_direction" + idx).c_str()), 1, glm::value_ptr(glm::vec3(dir)));
        gl.Uniform1f(gl.GetUniformLocation(prog, ("u_spot_cos" + idx).c_str()), float(std::cos(d.spot_angle)));
        gl.Uniform1f(gl.GetUniformLocation(prog, ("u_range" + idx).c_str()), float(d.range));
        gl.Uniform3fv(gl.GetUniformLocation(prog, ("u_radiance" + idx).c_str()), 1, glm::value_ptr(radiance));
    }
    gl.BindTextureUnit(GLuint(kAmbientLeftUnit), in.ambient_left ? in.ambient_left : g.albedo());
    gl.BindTextureUnit(GLuint(kAmbientRightUnit), in.ambient_right ? in.ambient_right : g.albedo());
    uniform_i(gl, prog, "u_ao_left", kAmbientLeftUnit);
    uniform_i(gl, prog, "u_ao_right", kAmbientRightUnit);
    uniform_i(gl, prog, "u_has_ao_left", in.ambient_left != 0);
    uniform_i(gl, prog, "u_has_ao_right", in.ambient_right != 0);
    uniform_i(gl, prog, "u_wipe_x", in.right ? in.wipe_x : width_);
    gl.Uniform2f(gl.GetUniformLocation(prog, "u_size"), float(width_), float(height_));
    const glm::mat4 inv_p(glm::inverse(cam.projection));
    gl.UniformMatrix4fv(gl.GetUniformLocation(prog, "u_inverse_projection"), 1, GL_FALSE, glm::value_ptr(inv_p));
    const glm::mat3 rotf(rot);
    gl.UniformMatrix3fv(gl.GetUniformLocation(prog, "u_world_to_view"), 1, GL_FALSE, glm::value_ptr(rotf));
    uniform_i(gl, prog, "u_zero_to_one", cam.depth_range == ANTUMBRA_DEPTH_ZERO_TO_ONE);
    uniform_i(gl, prog, "u_model", int(in.model));
    gl.Uniform1f(gl.GetUniformLocation(prog, "u_ambient"), in.ambient);
    uniform_i(gl, prog, "u_light_count", count);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    for (int i = 0; i <= kAmbientRightUnit; ++i) gl.BindTextureUnit(GLuint(i), 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Lighting::compose(const int viewport[4], GLuint overlay, float opacity, int wipe_x, float exposure) const {
    const GladGLContext& gl = gl_;
    gl.Viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_SCISSOR_TEST);
    const GLuint prog = compose_.get();
    gl.UseProgram(prog);
    gl.BindTextureUnit(0, color_.get());
    gl.BindTextureUnit(1, overlay ? overlay : color_.get());
    uniform_i(gl, prog, "u_color", 0);
    uniform_i(gl, prog, "u_overlay", 1);
    uniform_i(gl, prog, "u_has_overlay", overlay != 0);
    gl.Uniform1f(gl.GetUniformLocation(prog, "u_opacity"), opacity);
    gl.Uniform2i(gl.GetUniformLocation(prog, "u_origin"), viewport[0], viewport[1]);
    uniform_i(gl, prog, "u_wipe_x", wipe_x);
    gl.Uniform1f(gl.GetUniformLocation(prog, "u_exposure"), exposure);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.BindTextureUnit(0, 0);
    gl.BindTextureUnit(1, 0);
}

}  // namespace viewer
