// antumbra-screen-pass-cost: what one full-screen pass costs, built up step by step from
// an empty pass to a map technique's resolve (docs/screen_pass.md). Each case is the same
// full-screen draw over an analytic scene's depth (a ground, a sphere, sky above), timed
// with glFinish around every draw, in process CPU (llvmpipe's rasteriser threads run in
// the process) and wall time, median of the repetitions.
//
// The cases add one part of a resolve at a time, through the library's own GLSL
// (kGlslScreenFrame, kGlslLookup2D, kGlslFilterKernels, kGlslCasterReach), so the
// differences between rows say what each part costs. Structural cases vary what is not
// the shader: the output format, a quad instead of the triangle, a 1x1 scissor (the fixed
// cost of a draw), discard everywhere, a stencil test that rejects every pixel.
//
// Usage: antumbra-screen-pass-cost [--resolution WxH] [--reps N] [--case NAME ...]
//        (LP_NUM_THREADS sets llvmpipe's threads; perf record works on it, the JIT code
//        shows unnamed: compare cases instead.)

#include "host/egl_context.hpp"

#include "gl/objects.hpp"
#include "gl/shader.hpp"
#include "plugin/frame_math.hpp"
#include "plugin/screen_frame.hpp"
#include "shadow/caster_spheres.hpp"
#include "shadow/glsl.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace antumbra;

namespace {

// The analytic scene: a ground square at y = 0 (|x|, |z| < 8) and a unit sphere at
// (0, 1, 0), camera at (0, 2.5, 6) looking at (0, 0.5, 0); what no ray hits is background.
const char* const kSceneDepthFragment = R"(
#ifdef SCENE_AS_COLOUR
layout(location = 0) out vec4 o_depth;
#define gl_FragDepth o_depth.r
#endif
uniform mat4 u_inverse_view_projection;
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec2 u_size;
void main() {
    vec2 ndc = gl_FragCoord.xy / u_size * 2.0 - 1.0;
    vec4 far = u_inverse_view_projection * vec4(ndc, 1.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w - u_eye);
    float t = 1e30;
    vec3 oc = u_eye - vec3(0.0, 1.0, 0.0);
    float b = dot(oc, dir), c = dot(oc, oc) - 1.0, h = b * b - c;
    if (h > 0.0) { float s = -b - sqrt(h); if (s > 0.0) t = s; }
    if (dir.y < 0.0) {
        float s = -u_eye.y / dir.y;
        vec3 q = u_eye + s * dir;
        if (s < t && abs(q.x) < 8.0 && abs(q.z) < 8.0) t = s;
    }
    if (t == 1e30) { gl_FragDepth = 1.0; return; }
    vec4 clip = u_view_projection * vec4(u_eye + t * dir, 1.0);
    gl_FragDepth = clip.z / clip.w * 0.5 + 0.5;
}
)";

// The light's map: the same scene seen from a light above, as depth.
const char* const kLightDepthFragment = R"(
uniform mat4 u_inverse_light_view_projection;
uniform mat4 u_light_view_projection;
uniform vec2 u_size;
void main() {
    vec2 ndc = gl_FragCoord.xy / u_size * 2.0 - 1.0;
    vec4 a = u_inverse_light_view_projection * vec4(ndc, -1.0, 1.0);
    vec4 b = u_inverse_light_view_projection * vec4(ndc, 1.0, 1.0);
    vec3 o = a.xyz / a.w, dir = normalize(b.xyz / b.w - o);
    float t = 1e30;
    vec3 oc = o - vec3(0.0, 1.0, 0.0);
    float bb = dot(oc, dir), c = dot(oc, oc) - 1.0, h = bb * bb - c;
    if (h > 0.0) { float s = -bb - sqrt(h); if (s > 0.0) t = s; }
    if (dir.y < 0.0) t = min(t, -o.y / dir.y);
    if (t == 1e30) { gl_FragDepth = 1.0; return; }
    vec4 clip = u_light_view_projection * vec4(o + t * dir, 1.0);
    gl_FragDepth = clip.z / clip.w * 0.5 + 0.5;
}
)";

// The cases, each a step on the one before (CASE), plus the structural ones.
const char* const kCaseMain = R"(
layout(location = 0) out vec4 o_value;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
#if CASE == 0
    o_value = vec4(1.0, 0.0, 0.0, 1.0);
#elif CASE == 9
    discard;
#else
    float depth = scene_depth(px);
#if CASE == 1
    o_value = vec4(depth, 0.0, 0.0, 1.0);
#else
    if (is_background(depth)) { o_value = vec4(1.0, 0.0, 0.0, 1.0); return; }
    vec3 p = view_position(gl_FragCoord.xy, depth);
#if CASE == 2
    o_value = vec4(p.z, 0.0, 0.0, 1.0);
#elif CASE == 12 || CASE == 13 || CASE == 14
    // Control flow: the normal where no pixel takes it.
    vec3 n = vec3(0.0, 0.0, 1.0);
#if CASE == 12
    if (depth < -1.0) n = geometric_normal(px, p);  // a branch no pixel takes
#elif CASE == 13
    if (depth >= -1.0) discard;  // every pixel discards before the normal
    n = geometric_normal(px, p);
#else
    for (int i = 0; i < (depth < -1.0 ? 1 : 0); ++i) n = geometric_normal(px, p);  // a loop no pixel enters
#endif
    o_value = vec4(n, 1.0);
#elif CASE == 10 || CASE == 11
    // The normal's reads alone (10), and with the neighbours' positions (11).
    vec4 sum = vec4(p, 0.0);
    for (int a = 0; a < 2; ++a)
        for (int k = -2; k <= 2; ++k) {
            if (k == 0) continue;
            ivec2 q = clamp(px + (a == 0 ? ivec2(k, 0) : ivec2(0, k)), u_viewport.xy, u_viewport.xy + u_viewport.zw - 1);
            float d = scene_depth(q);
#if CASE == 11
            if (abs(k) == 1) sum.xyz += view_position(vec2(q) + 0.5, d);
#endif
            sum.w += d;
        }
    o_value = sum;
#else
#if CASE == 8
    vec3 n = normalize(cross(dFdx(p), dFdy(p)));
#else
    vec3 n = geometric_normal(px, p);
#endif
#if CASE == 3 || CASE == 8
    o_value = vec4(n, 1.0);
#else
#if CASE == 6
    if (!in_casters_reach(p)) { o_value = vec4(1.0, 0.0, 0.0, 1.0); return; }
#endif
    vec3 to_light = normalize(vec3(0.3, 1.0, 0.2));
    float texel = texel_world_size(light_clip(p));
    vec3 q = offset_receiver(p, n, to_light, texel);
    g_receiver = map_position(light_clip(q));
#if CASE == 4
    g_depth_gradient = vec2(0.0);
    o_value = vec4(shadow_tap(g_receiver.xy), 0.0, 0.0, 1.0);
#else
    g_depth_gradient = receiver_depth_gradient(q, n, to_light, texel);
    o_value = vec4(shadow_filter(g_receiver.xy), 0.0, 0.0, 1.0);
#endif
#endif
#endif
#endif
#endif
}
)";

struct Case {
    const char* name;
    const char* what;
    int shader;               // CASE
    int pcf_radius = 1;       // cases 5, 6
    GLenum format = GL_R8;    // output
    bool quad = false;        // two triangles instead of one
    bool scissor_1x1 = false;
    bool stencil_reject = false;
};

const std::vector<Case> kCases = {
    {"empty", "constant output", 0},
    {"depth", "+ the depth, written out", 1},
    {"position", "+ background test, view position", 2},
    {"normal", "+ the normal rebuilt from depth", 3},
    {"normal-reads", "position + the normal's 8 neighbour reads, summed", 10},
    {"normal-reads-pos", "+ the 4 neighbours' view positions", 11},
    {"normal-untaken", "position + the normal in an if no pixel takes", 12},
    {"normal-discarded", "position, discard everywhere, then the normal", 13},
    {"normal-loop0", "position + the normal in a loop no pixel enters", 14},
    {"normal-dfdx", "position + cross(dFdx, dFdy) normal instead", 8},
    {"lookup", "+ one hardware 2x2 shadow comparison", 4},
    {"pcf3", "+ receiver plane, PCF 3x3 (4 taps)", 5, 1},
    {"pcf5", "+ receiver plane, PCF 5x5 (9 taps)", 5, 2},
    {"reach-pcf3", "+ the caster-reach test before PCF 3x3", 6, 1},
    {"empty-r32f", "empty, R32F output", 0, 1, GL_R32F},
    {"empty-rgba16f", "empty, RGBA16F output", 0, 1, GL_RGBA16F},
    {"empty-rgba32f", "empty, RGBA32F output", 0, 1, GL_RGBA32F},
    {"empty-quad", "empty, two triangles", 0, 1, GL_R8, true},
    {"discard", "discard every fragment", 9},
    {"normal-1x1", "normal, 1x1 scissor (a draw's fixed cost)", 3, 1, GL_R8, false, true},
    {"normal-stencil", "normal, stencil test rejecting every pixel", 3, 1, GL_R8, false, false, true},
};

double process_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void set_mat4(const GladGLContext& gl, GLuint program, const char* name, const glm::mat4& m) {
    gl.ProgramUniformMatrix4fv(program, gl.GetUniformLocation(program, name), 1, GL_FALSE, glm::value_ptr(m));
}

// The viewport as two triangles (6 vertices), against the library's one covering triangle.
const char* const kQuadVertexShader = R"(
void main() {
    const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}
)";

gl::Program build_or_die(const GladGLContext& gl, const std::string& fragment, const std::string& defines,
                         bool quad = false) {
    std::string error;
    gl::Program p = gl::build_program(
        gl, {{GL_VERTEX_SHADER, quad ? kQuadVertexShader : gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, fragment}},
        defines, error);
    if (!p) {
        std::fprintf(stderr, "%s\n", error.c_str());
        std::exit(1);
    }
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    int width = 640, height = 360, reps = 15;
    std::string depth_format = "d24s8";
    std::vector<std::string> only;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--resolution") && i + 1 < argc) {
            if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return 2;
        } else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) {
            reps = std::max(1, std::atoi(argv[++i]));
        } else if (!std::strcmp(argv[i], "--depth-format") && i + 1 < argc) {
            depth_format = argv[++i];
        } else if (!std::strcmp(argv[i], "--case") && i + 1 < argc) {
            only.push_back(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: %s [--resolution WxH] [--reps N] [--depth-format d24s8|d32fs8|d32f|r32f] [--case NAME ...]\n", argv[0]);
            return 2;
        }
    }
    host::EglContext context(false);
    const GladGLContext& gl = context.gl();
    std::printf("# %s, %dx%d, %d reps, LP_NUM_THREADS=%s, camera depth %s\n", context.renderer().c_str(), width, height, reps,
                std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "(unset)", depth_format.c_str());

    const glm::mat4 projection = glm::perspective(glm::radians(60.0f), float(width) / float(height), 0.1f, 100.0f);
    const glm::vec3 eye(0.0f, 2.5f, 6.0f);
    const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const int map_size = 2048;
    const glm::mat4 light_vp = glm::ortho(-9.0f, 9.0f, -9.0f, 9.0f, 0.1f, 30.0f) *
                               glm::lookAt(glm::vec3(3.0f, 10.0f, 2.0f), glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));

    gl::VertexArray vao = gl::make_vertex_array(gl);
    gl.BindVertexArray(vao.get());

    // The camera's depth (with stencil, for the stencil case) and the light's map.
    gl::Texture depth = gl::make_texture(gl, GL_TEXTURE_2D);
    const bool colour_depth = depth_format == "r32f";
    const GLenum depth_internal = depth_format == "d32fs8" ? GL_DEPTH32F_STENCIL8
                                  : depth_format == "d32f" ? GL_DEPTH_COMPONENT32F
                                  : colour_depth           ? GL_R32F
                                                           : GL_DEPTH24_STENCIL8;
    gl.TextureStorage2D(depth.get(), 1, depth_internal, width, height);
    gl::Texture map = gl::make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(map.get(), 1, GL_DEPTH_COMPONENT32F, map_size, map_size);
    gl.TextureParameteri(map.get(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TextureParameteri(map.get(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl.TextureParameteri(map.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TextureParameteri(map.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TextureParameteri(map.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(map.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_ALWAYS);
    {
        gl::Framebuffer fb = gl::make_framebuffer(gl);
        const GLenum attachment = colour_depth                   ? GL_COLOR_ATTACHMENT0
                                  : depth_internal == GL_DEPTH_COMPONENT32F ? GL_DEPTH_ATTACHMENT
                                                                           : GL_DEPTH_STENCIL_ATTACHMENT;
        gl.NamedFramebufferTexture(fb.get(), attachment, depth.get(), 0);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fb.get());
        gl.Viewport(0, 0, width, height);
        gl::Program p = build_or_die(gl, kSceneDepthFragment, colour_depth ? "#define SCENE_AS_COLOUR 1\n" : "");
        set_mat4(gl, p.get(), "u_inverse_view_projection", glm::inverse(projection * view));
        set_mat4(gl, p.get(), "u_view_projection", projection * view);
        gl.ProgramUniform3f(p.get(), gl.GetUniformLocation(p.get(), "u_eye"), eye.x, eye.y, eye.z);
        gl.ProgramUniform2f(p.get(), gl.GetUniformLocation(p.get(), "u_size"), float(width), float(height));
        gl.UseProgram(p.get());
        gl.DrawArrays(GL_TRIANGLES, 0, 3);

        gl.NamedFramebufferTexture(fb.get(), attachment, 0, 0);
        gl.NamedFramebufferTexture(fb.get(), GL_DEPTH_ATTACHMENT, map.get(), 0);
        gl.Viewport(0, 0, map_size, map_size);
        gl::Program l = build_or_die(gl, kLightDepthFragment, "");
        set_mat4(gl, l.get(), "u_inverse_light_view_projection", glm::inverse(light_vp));
        set_mat4(gl, l.get(), "u_light_view_projection", light_vp);
        gl.ProgramUniform2f(l.get(), gl.GetUniformLocation(l.get(), "u_size"), float(map_size), float(map_size));
        gl.UseProgram(l.get());
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        gl.Finish();
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    gl.Disable(GL_DEPTH_TEST);

    antumbra_plugin_frame frame{};
    frame.struct_size = sizeof frame;
    frame.depth_range = ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE;
    for (int i = 0; i < 16; ++i) {
        frame.view[i] = glm::value_ptr(view)[i];
        frame.projection[i] = glm::value_ptr(projection)[i];
    }
    frame.viewport[2] = width;
    frame.viewport[3] = height;
    frame.depth_texture = depth.get();
    plugin::ScreenFrame screen_frame;

    std::printf("%-16s %10s %10s  %s\n", "case", "cpu ms", "wall ms", "what");
    for (const Case& c : kCases) {
        if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end()) continue;
        const std::string fragment = std::string(plugin::kGlslScreenFrame) + shadow::kGlslReceiverOffset +
                                     shadow::kGlslLookup2D + shadow::kGlslFilterKernels + shadow::kGlslCasterReach +
                                     kCaseMain;
        const std::string defines = "#define SCREEN_FRAME_ONE_SURFACE 1\n#define CASE " + std::to_string(c.shader) +
                                    "\n#define SHADOW_PCF_RADIUS " + std::to_string(c.pcf_radius) + "\n";
        gl::Program program = build_or_die(gl, fragment, defines, c.quad);
        const GLuint p = program.get();
        screen_frame.bind(gl, p, frame);
        gl.BindTextureUnit(2, map.get());
        plugin::set_uniform(gl, p, "u_has_map", 1);
        set_mat4(gl, p, "u_view_to_light_clip", light_vp * glm::inverse(view));
        gl.ProgramUniform1f(p, gl.GetUniformLocation(p, "u_map_resolution"), float(map_size));
        gl.ProgramUniform1f(p, gl.GetUniformLocation(p, "u_texel_scale"), 18.0f / float(map_size));
        gl.ProgramUniform1f(p, gl.GetUniformLocation(p, "u_depth_towards_light"), -1.0f);
        gl.ProgramUniform1f(p, gl.GetUniformLocation(p, "u_offset_towards_light"), 1.0f);
        gl.ProgramUniform1f(p, gl.GetUniformLocation(p, "u_offset_along_normal"), 1.0f);
        // Caster reach: the sphere as the one caster, the light a ball of radius 0.5.
        const glm::vec3 light_centre = glm::vec3(view * glm::vec4(3.0f, 10.0f, 2.0f, 1.0f));
        const glm::vec3 sphere_centre = glm::vec3(view * glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
        gl.ProgramUniform4f(p, gl.GetUniformLocation(p, "u_reach_light"), light_centre.x, light_centre.y,
                            light_centre.z, 0.5f);
        gl.ProgramUniform4f(p, gl.GetUniformLocation(p, "u_reach_casters[0]"), sphere_centre.x, sphere_centre.y,
                            sphere_centre.z, 1.001f);
        gl.ProgramUniform1i(p, gl.GetUniformLocation(p, "u_reach_caster_count"), 1);
        gl.ProgramUniform1f(p, gl.GetUniformLocation(p, "u_reach_offset"), 0.002f);

        gl::Texture out = gl::make_texture(gl, GL_TEXTURE_2D);
        gl.TextureStorage2D(out.get(), 1, c.format, width, height);
        gl::Framebuffer fb = gl::make_framebuffer(gl);
        gl.NamedFramebufferTexture(fb.get(), GL_COLOR_ATTACHMENT0, out.get(), 0);
        if (c.stencil_reject) {
            // The camera depth texture can't be both sampled and attached; a stencil
            // renderbuffer of the same size stands in.
            GLuint rb = 0;
            gl.CreateRenderbuffers(1, &rb);
            gl.NamedRenderbufferStorage(rb, GL_DEPTH24_STENCIL8, width, height);
            gl.NamedFramebufferRenderbuffer(fb.get(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb);
        }
        gl.BindFramebuffer(GL_FRAMEBUFFER, fb.get());
        gl.Viewport(0, 0, width, height);
        if (c.stencil_reject) {
            gl.ClearStencil(0);
            gl.Clear(GL_STENCIL_BUFFER_BIT);
            gl.Enable(GL_STENCIL_TEST);
            gl.StencilFunc(GL_EQUAL, 1, 0xFF);
        }
        if (c.scissor_1x1) {
            gl.Enable(GL_SCISSOR_TEST);
            gl.Scissor(0, 0, 1, 1);
        }
        gl.UseProgram(p);
        auto draw = [&] { gl.DrawArrays(GL_TRIANGLES, 0, c.quad ? 6 : 3); };
        draw();
        gl.Finish();
        std::vector<double> cpu, wall;
        for (int r = 0; r < reps; ++r) {
            const double c0 = process_seconds(), w0 = wall_seconds();
            draw();
            gl.Finish();
            cpu.push_back(1e3 * (process_seconds() - c0));
            wall.push_back(1e3 * (wall_seconds() - w0));
        }
        gl.Disable(GL_STENCIL_TEST);
        gl.Disable(GL_SCISSOR_TEST);
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        std::printf("%-16s %10.2f %10.2f  %s\n", c.name, median(cpu), median(wall), c.what);
        std::fflush(stdout);
    }
    return 0;
}
