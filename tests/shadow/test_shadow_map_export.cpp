// antumbra.shadow_map_export/1: a host shader written from the extension header's GLSL
// snippet, sampling the exported map with the exported matrix, bias and sampler, gives
// the mask the shadowmap technique itself wrote (filter "none", each bias mode that moves
// receivers), for a directional and a spot light; and a technique without a map says so.
#include <catch2/catch.hpp>

#include "harness.hpp"

#include "gl/shader.hpp"
#include "host/image_io.hpp"
#include "host/scene.hpp"

#include <antumbra/ext/shadow_map_export.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

using namespace shadowtest;

namespace {

// The extension header's snippet, verbatim in substance, in a full-screen pass over
// world positions and normals the host already has.
const char* const kHostShader = R"(
layout(binding = 0) uniform sampler2D u_positions;   // xyz world, w = 1 where there is a surface
layout(binding = 1) uniform sampler2D u_normals;
layout(binding = 2) uniform sampler2DShadow u_map;
uniform mat4 u_world_to_light_clip;
uniform float u_texel_scale;
uniform vec2 u_offset;
uniform int u_spot;
uniform vec3 u_light;   // directional: direction travelled; spot: position
in vec2 v_uv;
layout(location = 0) out vec4 o_visibility;

float shadow_visibility(vec3 p, vec3 n, vec3 l) {
    float texel = u_texel_scale * (u_world_to_light_clip * vec4(p, 1.0)).w;
    float cos_l = clamp(dot(n, l), -1.0, 1.0);
    float sin_l = sqrt(max(1.0 - cos_l * cos_l, 0.0));
    vec3 q = p + l * (u_offset.x * texel) + n * (u_offset.y * sin_l * texel);
    vec4 c = u_world_to_light_clip * vec4(q, 1.0);
    if (!(c.w > 0.0)) return 1.0;
    vec3 s = c.xyz / c.w;
    return texture(u_map, vec3(s.xy * 0.5 + 0.5, s.z));
}

void main() {
    vec4 p = texelFetch(u_positions, ivec2(gl_FragCoord.xy), 0);
    if (p.w == 0.0) { o_visibility = vec4(1.0); return; }
    vec3 n = normalize(texelFetch(u_normals, ivec2(gl_FragCoord.xy), 0).xyz);
    vec3 l = u_spot != 0 ? normalize(u_light - p.xyz) : -u_light;
    o_visibility = vec4(shadow_visibility(p.xyz, n, l), 0.0, 0.0, 1.0);
}
)";

const antumbra_ext_shadow_map_export* export_of(const Technique& t, void** instance) {
    return static_cast<const antumbra_ext_shadow_map_export*>(
        antumbra_technique_get_extension(t.get(), ANTUMBRA_EXT_SHADOW_MAP_EXPORT, instance));
}

// The host's pass: the mask the snippet computes from the export, for every pixel of `f`.
std::vector<float> host_mask(const Frame& f, const antumbra_shadow_map_export_info& info, bool spot,
                             const glm::dvec3& light) {
    const GladGLContext& gl = Gl::get().gl();
    std::vector<float> positions(size_t(f.width) * f.height * 4, 0.0f), normals(positions.size(), 0.0f);
    for (size_t i = 0; i < f.world.size(); ++i) {
        if (f.background(i)) continue;
        for (int k = 0; k < 3; ++k) {
            positions[i * 4 + k] = float(f.world[i][k]);
            normals[i * 4 + k] = f.normal[i][k];
        }
        positions[i * 4 + 3] = 1.0f;
    }
    auto texture = [&](GLenum format, const std::vector<float>* data) {
        antumbra::gl::Texture t = antumbra::gl::make_texture(gl, GL_TEXTURE_2D);
        gl.TextureStorage2D(t.get(), 1, format, f.width, f.height);
        if (data) gl.TextureSubImage2D(t.get(), 0, 0, 0, f.width, f.height, GL_RGBA, GL_FLOAT, data->data());
        return t;
    };
    const antumbra::gl::Texture pos = texture(GL_RGBA32F, &positions), nrm = texture(GL_RGBA32F, &normals),
                                out = texture(GL_R32F, nullptr);
    antumbra::gl::Framebuffer fbo = antumbra::gl::make_framebuffer(gl);
    gl.NamedFramebufferTexture(fbo.get(), GL_COLOR_ATTACHMENT0, out.get(), 0);
    std::string error;
    const antumbra::gl::Program program = antumbra::gl::build_program(
        gl, {{GL_VERTEX_SHADER, antumbra::gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, kHostShader}}, "", error);
    REQUIRE(error == "");
    antumbra::gl::VertexArray vao = antumbra::gl::make_vertex_array(gl);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    gl.Viewport(0, 0, f.width, f.height);
    gl.UseProgram(program.get());
    gl.BindTextureUnit(0, pos.get());
    gl.BindTextureUnit(1, nrm.get());
    gl.BindTextureUnit(2, info.texture);
    gl.BindSampler(2, info.sampler);
    const glm::mat4 m = glm::make_mat4(info.world_to_light_clip);
    gl.UniformMatrix4fv(gl.GetUniformLocation(program.get(), "u_world_to_light_clip"), 1, GL_FALSE, &m[0][0]);
    gl.Uniform1f(gl.GetUniformLocation(program.get(), "u_texel_scale"), float(info.texel_scale));
    gl.Uniform2f(gl.GetUniformLocation(program.get(), "u_offset"), float(info.offset_towards_light),
                 float(info.offset_along_normal));
    gl.Uniform1i(gl.GetUniformLocation(program.get(), "u_spot"), spot ? 1 : 0);
    gl.Uniform3f(gl.GetUniformLocation(program.get(), "u_light"), float(light.x), float(light.y), float(light.z));
    gl.BindVertexArray(vao.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindSampler(2, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    return antumbra::host::read_red_float(gl, out.get(), f.width, f.height);
}

Scene box_on_plane(const antumbra_light_desc& light) {
    Scene s;
    s.add_instance(s.add_mesh(antumbra::host::make_plane(3.0, 8)), glm::dmat4(1.0), glm::vec3(0.8f), "ground");
    s.add_instance(s.add_mesh(antumbra::host::make_box(glm::dvec3(0.3, 0.4, 0.25))),
                   glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, 0.4, -0.2)), glm::vec3(0.7f), "box");
    s.lights.push_back(light);
    return s;
}

}  // namespace

TEST_CASE("a host shader sampling the exported map reproduces the shadowmap technique's mask", "[export]") {
    const glm::dvec3 direction = glm::normalize(glm::dvec3(0.5, -1.0, 0.3));
    const glm::dvec3 spot_position(-1.2, 2.5, -1.2);
    struct Case {
        const char* name;
        antumbra_light_desc light;
        bool spot;
        glm::dvec3 host_light;
    } cases[] = {
        {"directional", directional_light(direction), false, direction},
        {"spot", spot_light(spot_position, glm::dvec3(0.0), 0.9), true, spot_position},
    };
    for (const Case& c : cases) {
        for (double bias_mode : {0.0, 1.0, 2.0}) {  // constant, slope_scaled, normal_offset
            INFO(c.name << ", bias_mode " << bias_mode);
            World world(box_on_plane(c.light));
            Technique t("shadowmap");
            t.set("filter", 0).set("bias_mode", bias_mode).set("resolution", 512);
            void* instance = nullptr;
            const antumbra_ext_shadow_map_export* ext = export_of(t, &instance);
            REQUIRE(ext != nullptr);
            antumbra_shadow_map_export_info info{};
            CHECK(ext->get(instance, &info) == ANTUMBRA_ERROR_INVALID_STATE);  // nothing drawn yet
            CHECK(ext->get(instance, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);

            const Frame f = render(world, t, world.light(), look_camera({2.5, 2.5, 3.0}, {0, 0.2, 0}, 160));
            REQUIRE(ext->get(instance, &info) == ANTUMBRA_OK);
            REQUIRE(info.has_map == 1);
            CHECK(info.resolution == 512);
            CHECK(info.texture != 0);
            CHECK(info.sampler != 0);
            const std::vector<float> host = host_mask(f, info, c.spot, c.host_light);

            size_t compared = 0, shadowed = 0, differ = 0;
            double worst = 0;
            for (size_t i = 0; i < host.size(); ++i) {
                if (f.background(i)) continue;
                if (c.spot) {  // the cone is the host's own business: compare inside it only
                    const glm::dvec3 to_p = glm::normalize(f.world[i] - spot_position);
                    if (glm::dot(to_p, glm::normalize(-spot_position)) < std::cos(0.85)) continue;
                }
                ++compared;
                if (f.visibility[i] < 0.5f) ++shadowed;
                const double d = std::fabs(double(host[i]) - double(f.visibility[i]));
                worst = std::max(worst, d);
                if (d > 0.02) ++differ;
            }
            INFO(compared << " pixels compared, " << shadowed << " shadowed, " << differ << " differ, worst " << worst);
            CHECK(shadowed > compared / 20);  // a real shadow is compared, not a lit plane
            // Float world positions (the host's) against the plugin's view-space double
            // products: the same taps up to rounding at a few edge pixels.
            CHECK(double(differ) <= 0.002 * double(compared));
        }
    }
}

TEST_CASE("the export says when no map was needed, and techniques without maps offer none", "[export]") {
    antumbra_light_desc light = directional_light(glm::dvec3(0.0, -1.0, 0.0));
    light.flags = ANTUMBRA_LIGHT_NO_SHADOWS;
    World world(box_on_plane(light));
    Technique t("shadowmap");
    void* instance = nullptr;
    const antumbra_ext_shadow_map_export* ext = export_of(t, &instance);
    REQUIRE(ext != nullptr);
    render(world, t, world.light(), look_camera({2.5, 2.5, 3.0}, {0, 0.2, 0}, 64));
    antumbra_shadow_map_export_info info{};
    info.texture = 77;
    REQUIRE(ext->get(instance, &info) == ANTUMBRA_OK);
    CHECK(info.has_map == 0);
    CHECK(info.texture == 0);

    Technique none("none");
    CHECK(export_of(none, &instance) == nullptr);
    CHECK(instance == nullptr);
}
