#include "shadow/batch_resolve.hpp"

#include "shadow/filter.hpp"
#include "shadow/glsl.hpp"
#include "shadow/screen_programs.hpp"

#include "gl/shader.hpp"
#include "plugin/frame_math.hpp"

#include <cstdio>

namespace antumbra::shadow {

const std::vector<LightUniform> kLookup2DLightUniforms = {
    {"mat4", "u_view_to_light_clip"}, {"float", "u_map_resolution"}, {"float", "u_texel_scale"},
    {"float", "u_depth_towards_light"}, {"int", "u_has_map"}};
const std::vector<LightUniform> kLookupCubeLightUniforms = {
    {"mat4", "u_view_to_light"}, {"float", "u_map_resolution"}, {"float", "u_far_distance"}, {"int", "u_has_map"}};

std::string light_uniform_name(const char* name, int index) {
    if (index < 0) return name;
    return std::string(name) + "_of[" + std::to_string(index) + "]";
}

namespace {

// Before the technique's surface_visibility(): what kGlslVisibilityMain declares.
const char* const kBatchHead = R"(
LIGHT_UNIFORM int u_has_map;
float surface_visibility(ivec2 px, float depth);
)";

// What both mains of a batch read and write: every LIGHT_UNIFORM as a per-light array, and
// one output per light.
std::string per_light_declarations(const std::vector<LightUniform>& uniforms) {
    std::string d;
    for (const LightUniform& u : uniforms)
        d += std::string("uniform ") + u.type + " " + u.name + "_of[SHADOW_BATCH_LIGHTS];\n";
    for (int i = 0; i < kMaxBatchLights; ++i)
        d += "layout(location = " + std::to_string(i) + ") out vec4 o_visibility_" + std::to_string(i) + ";\n";
    return d;
}

// How both mains begin: the pixel, its depth, whether it is background.
const char* const kMainHead = "uniform int u_light_count;\n"
                              "void main() {\n"
                              "    ivec2 px = ivec2(gl_FragCoord.xy);\n"
                              "    float depth = scene_depth(px);\n"
                              "    bool background = is_background(depth);\n";

}  // namespace

BatchResolve::BatchResolve(const char* lookup, std::vector<LightUniform> lookup_uniforms, const char* surface,
                           std::vector<LightUniform> surface_uniforms)
    : lookup_(lookup), surface_(surface), uniforms_(std::move(lookup_uniforms)) {
    uniforms_.insert(uniforms_.end(), surface_uniforms.begin(), surface_uniforms.end());
}

// After the surface: the per-light arrays, and a main unrolled over the lights (constant
// output locations and sampler indices), each light computed as its single render's main.
std::string BatchResolve::fragment_source() const {
    std::string tail = per_light_declarations(uniforms_) + kMainHead;
    for (int i = 0; i < kMaxBatchLights; ++i) {
        const std::string n = std::to_string(i);
        tail += "    if (" + n + " < u_light_count) {\n        g_light = " + n + ";\n";
        for (const LightUniform& u : uniforms_)
            tail += std::string("        ") + u.name + " = " + u.name + "_of[" + n + "];\n";
        tail += "        o_visibility_" + n + " = vec4(background ? 1.0 : surface_visibility(px, depth), 0.0, 0.0, 1.0);\n    }\n";
    }
    tail += "}\n";
    return std::string(plugin::kGlslScreenFrame) + kGlslReceiverOffset + lookup_ + kGlslFilterKernels + kBatchHead +
           surface_ + tail;
}

// The light-list main: every light's reach first, then a loop over the pixel's own list.
std::string BatchResolve::list_fragment_source() const {
    std::string tail = "uniform float u_layer_of[SHADOW_BATCH_LIGHTS];\n" + per_light_declarations(uniforms_);
    // Drawn over tiles, a pixel tests only the lights its tile's mask holds.
    tail += "#ifdef SHADOW_TILE_LIGHTS\n"
            "flat in uint v_tile_lights;\n"
            "bool light_in_tile(int i) { return ((v_tile_lights >> uint(i)) & 1u) != 0u; }\n"
            "#else\n"
            "bool light_in_tile(int i) { return true; }\n"
            "#endif\n";
    tail += "void load_light(int i) {\n    g_layer = u_layer_of[i];\n";
    for (const LightUniform& u : uniforms_) tail += std::string("    ") + u.name + " = " + u.name + "_of[i];\n";
    tail += "}\n";
    tail += kMainHead;
    // The pixel's list is a bit set, its lights taken lowest first, and each result written
    // by constant-index selects: arrays indexed per pixel (a list[count] of light indices,
    // v[list[k]]) become per-lane scatters and gathers on a CPU driver, which cost more than
    // the lookups they were to save (measured: 11.6 against 4.7 ms of the list's own work).
    tail += "    float v[SHADOW_BATCH_LIGHTS];\n"
            "    uint pending = 0u;\n"
            "    for (int i = 0; i < SHADOW_BATCH_LIGHTS; ++i) {\n"
            "        v[i] = background ? 1.0 : 0.0;\n"
            "        if (!background && i < u_light_count && light_in_tile(i)) {\n"
            "            load_light(i);\n"
            "            if (surface_in_reach(px, depth)) pending |= 1u << uint(i);\n"
            "        }\n"
            "    }\n"
            "    while (pending != 0u) {\n"
            "        int i = findLSB(pending);\n"
            "        pending &= pending - 1u;\n"
            "        load_light(i);\n"
            "        float r = surface_visibility(px, depth);\n"
            "        for (int j = 0; j < SHADOW_BATCH_LIGHTS; ++j)\n"
            "            if (j == i) v[j] = r;\n"
            "    }\n";
    for (int i = 0; i < kMaxBatchLights; ++i) {
        const std::string n = std::to_string(i);
        tail += "    o_visibility_" + n + " = vec4(v[" + n + "], 0.0, 0.0, 1.0);\n";
    }
    tail += "}\n";
    return std::string(plugin::kGlslScreenFrame) + kGlslReceiverOffset + lookup_ + kGlslFilterKernels + kBatchHead +
           "bool surface_in_reach(ivec2 px, float depth);\n" + surface_ + tail;
}

GLuint BatchResolve::begin(const GladGLContext& gl, const antumbra_plugin_frame& frame, const MapSettings& settings,
                           std::string& error) {
    return program_for(gl, frame, settings, Main::every_light, error);
}

GLuint BatchResolve::begin_list(const GladGLContext& gl, const antumbra_plugin_frame& frame,
                                const MapSettings& settings, std::string& error) {
    return program_for(gl, frame, settings, Main::list, error);
}

GLuint BatchResolve::begin_tiled(const GladGLContext& gl, const antumbra_plugin_frame& frame,
                                 const MapSettings& settings, std::string& error) {
    return program_for(gl, frame, settings, Main::tiled_list, error);
}

GLuint BatchResolve::program_for(const GladGLContext& gl, const antumbra_plugin_frame& frame,
                                 const MapSettings& settings, Main main, std::string& error) {
    const int samples = settings.filter == Filter::poisson ? settings.poisson_samples : 0;
    const auto key = std::make_tuple(int(settings.filter), samples, main);
    auto it = programs_.find(key);
    if (it == programs_.end()) {
        const bool list = main != Main::every_light, tiled = main == Main::tiled_list;
        const std::string defines =
            filter_defines(settings.filter, samples) + "#define SHADOW_BATCH_LIGHTS " + std::to_string(kMaxBatchLights) +
            "\n#define SCREEN_FRAME_ONE_SURFACE\n#define LIGHT_UNIFORM\n" + (list ? "#define SHADOW_LAYER_ARRAY\n" : "") +
            (tiled ? "#define SHADOW_TILE_LIGHTS\n#define TILE " + std::to_string(TileLightCulling::kTile) + "\n"
                   : std::string());
        gl::Program program = ScreenPrograms::build(gl, list ? list_fragment_source() : fragment_source(), defines,
                                                    samples, error, tiled ? kGlslTileQuadVertex : nullptr);
        if (!program) return 0;
        it = programs_.emplace(key, std::move(program)).first;
    }
    const GLuint program = it->second.get();
    frame_.bind(gl, program, frame);
    ScreenPrograms::set_settings(gl, program, settings);
    return program;
}

bool BatchResolve::draw(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame,
                        const uint32_t* outputs, int count, std::string& error) {
    return draw_within(gl, program, frame, outputs, count, frame.viewport, error);
}

bool BatchResolve::draw_within(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame,
                               const uint32_t* outputs, int count, const int32_t scissor[4], std::string& error) {
    if (!bind_outputs(gl, frame, outputs, count, error)) return false;
    gl.ScissorIndexed(0, scissor[0], scissor[1], scissor[2], scissor[3]);
    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl);
    plugin::set_uniform(gl, program, "u_light_count", count);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    return true;
}

bool BatchResolve::draw_tiles(const GladGLContext& gl, GLuint program, const antumbra_plugin_frame& frame,
                              const uint32_t* outputs, int count, TileLightCulling& tiles, int group,
                              std::string& error) {
    if (!bind_outputs(gl, frame, outputs, count, error)) return false;
    plugin::set_uniform(gl, program, "u_light_count", count);
    tiles.draw(gl, program, group);
    return true;
}

bool BatchResolve::bind_outputs(const GladGLContext& gl, const antumbra_plugin_frame& frame, const uint32_t* outputs,
                                int count, std::string& error) {
    if (!fbo_) fbo_ = gl::make_framebuffer(gl);
    const GLuint fbo = fbo_.get();
    GLenum buffers[kMaxBatchLights];
    for (int i = 0; i < kMaxBatchLights; ++i) {
        // Re-attached every call: the host may have re-made a texture under the same name.
        gl.NamedFramebufferTexture(fbo, GLenum(GL_COLOR_ATTACHMENT0 + i), i < count ? outputs[i] : 0, 0);
        buffers[i] = i < count ? GLenum(GL_COLOR_ATTACHMENT0 + i) : GLenum(GL_NONE);
    }
    gl.NamedFramebufferDrawBuffers(fbo, kMaxBatchLights, buffers);
    const GLenum status = gl.CheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04X", status);
        error = std::string("the batch's output framebuffer is incomplete (status ") + hex + ")";
        return false;
    }
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    const int32_t* vp = frame.viewport;
    gl.ViewportIndexedf(0, float(vp[0]), float(vp[1]), float(vp[2]), float(vp[3]));
    gl.ScissorIndexed(0, vp[0], vp[1], vp[2], vp[3]);
    gl.Enablei(GL_SCISSOR_TEST, 0);
    for (int i = 0; i < count; ++i) gl.ColorMaski(GLuint(i), GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    return true;
}

}  // namespace antumbra::shadow
