// antumbra-viewer: explore the shadow techniques of every loaded plugin in a window, with
// a Dear ImGui interface: technique and parameters (widgets generated from each plugin's
// descriptions), lights of every type (several at once, dragged in the view), materials,
// a live cost plot from the technique's stats, the ray-traced accuracy overlay, a wipe
// between two techniques, a scripted tour (--demo) and per-frame recording (--record).
// Usage: options.cpp (kUsage); design: docs/viewer.md.
#include "accuracy_job.hpp"
#include "cost_history.hpp"
#include "demo_tour.hpp"
#include "light_masks.hpp"
#include "planned_shadows.hpp"
#include "light_rig.hpp"
#include "lighting.hpp"
#include "material_renderer.hpp"
#include "options.hpp"
#include "param_widgets.hpp"
#include "technique_set.hpp"

#include "host/antumbra_bridge.hpp"
#include "host/camera.hpp"
#include "host/default_scene.hpp"
#include "host/gbuffer.hpp"
#include "host/gltf_loader.hpp"
#include "host/image_io.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using namespace viewer;
namespace host = antumbra::host;

namespace {

using Clock = std::chrono::steady_clock;

antumbra_proc glfw_proc(void*, const char* name) { return reinterpret_cast<antumbra_proc>(glfwGetProcAddress(name)); }

// What the person (or the tour, or the script) has chosen.
struct ViewState {
    double azimuth = 0.35, elevation = 0.45, zoom = 1.0;
    int technique = 0;      // shadow technique (left of the wipe)
    bool planned = false;   // the planner chooses per light instead (left of the wipe)
    int compare = -1;       // technique right of the wipe, -1 = none
    int ambient = -1;       // ambient-occlusion technique, -1 = none
    float wipe = 0.5f;      // wipe position as a fraction of the view's width
    bool side_by_side = false;  // compare in two half-width views of the same camera instead
    bool measure = true;    // query GPU time and fragments per pass every frame
    ShadingModel model = ShadingModel::metallic_roughness;
    float ambient_level = 0.18f;
    float exposure = 1.6f;
    bool tour = false;
    float overlay_opacity = 0.85f;
};

// The accuracy overlay as the interface shows it.
struct Overlay {
    std::optional<AccuracyResult> result;
    antumbra::gl::Texture texture;
    bool wanted = false;     // a request is waiting for the next rendered frame
    bool awaiting = false;   // a job was started and its result not yet taken (a job that
                             // has finished is no longer busy, but its result is unread)
    bool printed = false;
    std::string message;
};

std::vector<int> shadow_techniques(const TechniqueSet& set) {
    std::vector<int> out;
    for (size_t i = 0; i < set.all().size(); ++i)
        if (!set.all()[i].ambient_occlusion()) out.push_back(int(i));
    return out;
}

int next_shadow_technique(const TechniqueSet& set, int from, int step) {
    const std::vector<int> list = shadow_techniques(set);
    if (list.empty()) return from;
    auto it = std::find(list.begin(), list.end(), from);
    const int at = it == list.end() ? 0 : int(it - list.begin());
    return list[size_t((at + step + int(list.size())) % int(list.size()))];
}

uint64_t mix_hash(uint64_t h, const void* data, size_t size) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

// What an overlay was computed for: camera, the light, technique and its settings.
uint64_t view_signature(const host::Camera& camera, const antumbra_light_desc& light, const TechniqueEntry& t) {
    uint64_t h = 1469598103934665603ull;
    h = mix_hash(h, &camera.view, sizeof camera.view);
    h = mix_hash(h, &camera.projection, sizeof camera.projection);
    h = mix_hash(h, &camera.width, sizeof camera.width);
    h = mix_hash(h, &camera.height, sizeof camera.height);
    h = mix_hash(h, &light, sizeof light);
    const std::string s = t.name() + "|" + t.settings();
    return mix_hash(h, s.data(), s.size());
}

std::string lights_text(const std::vector<ViewerLight>& lights) {
    std::string s;
    for (const ViewerLight& l : lights)
        if (l.enabled) s += std::string(s.empty() ? "" : ";") + light_type_label(l.desc.type);
    return s;
}

// The window's pixels (interface included), bottom row first, as a PNG.
void save_screenshot(const GladGLContext& gl, int width, int height, const std::string& path) {
    std::vector<unsigned char> pixels(size_t(width) * size_t(height) * 4);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    gl.ReadBuffer(GL_BACK);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    for (size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
    host::write_png(path, width, height, 4, pixels.data());
    std::printf("screenshot: %s (%dx%d)\n", path.c_str(), width, height);
    std::fflush(stdout);
}

// High-DPI: ImGui works in window coordinates; sizes and the font follow the monitor's
// content scale (re-applied when the window moves to a monitor of another scale).
void apply_content_scale(GLFWwindow* window, float& current) {
    float sx = 1.0f, sy = 1.0f;
    glfwGetWindowContentScale(window, &sx, &sy);
    const float scale = std::max(1.0f, std::max(sx, sy));
    if (scale == current) return;
    current = scale;
    ImGui::GetStyle() = ImGuiStyle();
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(scale);
    ImGui::GetIO().FontGlobalScale = scale;
}

// "name=value" from the command line, through the same checked setter as the widgets.
void set_param_by_name(TechniqueEntry& t, antumbra_context* ctx, const std::string& assignment) {
    const size_t eq = assignment.find('=');
    const std::string name = assignment.substr(0, eq), text = eq == std::string::npos ? "" : assignment.substr(eq + 1);
    for (const antumbra_param_info& p : t.params) {
        if (name != p.name) continue;
        double value = std::atof(text.c_str());
        for (uint32_t i = 0; i < p.enum_count; ++i)
            if (text == p.enum_labels[i]) value = double(i);
        if (antumbra_technique_set_param(t.handle, p.id, value) != ANTUMBRA_OK)
            throw std::runtime_error("--at param: " + std::string(antumbra_get_error_message(ctx)));
        return;
    }
    throw std::runtime_error("--at param: " + t.name() + " has no parameter '" + name + "'");
}

void light_type_chips(const TechniqueEntry& t) {
    if (t.ambient_occlusion()) {
        ImGui::SameLine();
        ImGui::TextDisabled("ambient occlusion");
        return;
    }
    static const char* const chip[] = {"", "dir", "spot", "point", "rect", "disc", "sphere"};
    for (uint32_t type = ANTUMBRA_LIGHT_DIRECTIONAL; type < ANTUMBRA_LIGHT_TYPE_COUNT; ++type) {
        ImGui::SameLine();
        if (t.handles(type)) {
            ImGui::TextUnformatted(chip[type]);
        } else {
            ImGui::TextDisabled("%s", chip[type]);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.unsupported_reason(type).c_str());
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    try {
        options = parse_options(argc, argv);
    } catch (const UsageError& e) {
        if (*e.what()) std::fprintf(stderr, "antumbra-viewer: %s\n", e.what());
        std::fputs(kUsage, *e.what() ? stderr : stdout);
        return *e.what() ? 2 : 0;
    }
    if (!glfwInit()) {
        std::fprintf(stderr, "antumbra-viewer: glfwInit failed (no display? try xvfb-run)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // high-DPI: the window keeps its size in points
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "antumbra viewer", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "antumbra-viewer: no OpenGL 4.5 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.frames < 0 ? 1 : 0);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is the program's, not a file's in the working folder
    float content_scale = 0.0f;
    apply_content_scale(window, content_scale);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    int code = 0;
    try {
        GladGLContext gl{};
        if (!gladLoadGLContext(&gl, reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)))
            throw std::runtime_error("cannot load GL through GLFW");
        host::Scene scene;
        if (options.scene_file.empty()) {
            scene = host::default_scene();
        } else {
            host::load_gltf(options.scene_file, scene);
            if (scene.lights.empty()) host::stand_on_ground(scene);
        }
        const host::Bounds bounds = scene.bounds();
        // KHR_lights_punctual lights of the file become the rig's; else one directional.
        std::vector<antumbra_light_desc> initial = scene.lights;
        if (initial.empty()) initial.push_back(host::directional_light_for(bounds));
        scene.lights.clear();

        // The library gets GLFW's loader, exactly as an engine would pass its own.
        antumbra_context_desc cd{};
        cd.struct_size = sizeof cd;
        cd.get_proc_address = glfw_proc;
        antumbra_context* ctx = nullptr;
        host::check(antumbra_context_create(&cd, &ctx), nullptr, "antumbra_context_create");
        {
            TechniqueSet techniques(ctx);
            if (options.print_widgets)
                for (const TechniqueEntry& t : techniques.all())
                    for (const antumbra_param_info& p : t.params) {
                        std::string labels;
                        for (uint32_t i = 0; i < p.enum_count; ++i) labels += std::string(i ? "|" : " ") + p.enum_labels[i];
                        std::printf("widget %s.%s %s%s\n", t.info.name, p.name, widget_for(p).describe().c_str(),
                                    labels.c_str());
                    }
            if (shadow_techniques(techniques).empty()) throw std::runtime_error("no shadow technique found");
            host::RegisteredScene registered(ctx, scene);
            LightRig rig(ctx, registered.get(), bounds);
            // The file's colours; intensities relative to its brightest light (the viewer's
            // shading has no physical units: the brightest glTF light shades as 1).
            double brightest = 0.0;
            for (const host::Scene::LightEmission& e : scene.light_emission) brightest = std::max(brightest, e.intensity);
            for (size_t i = 0; i < initial.size(); ++i) {
                if (!rig.add(initial[i])) {
                    std::fprintf(stderr, "antumbra-viewer: %s\n", rig.message().c_str());
                    continue;
                }
                if (i < scene.light_emission.size() && brightest > 0.0) {
                    rig.lights().back().color = scene.light_emission[i].color;
                    rig.lights().back().intensity =
                        float(std::clamp(scene.light_emission[i].intensity / brightest, 0.0, 4.0));
                }
            }
            MaterialRenderer materials(gl, scene);
            Lighting lighting(gl);
            LightMasks left(gl), right(gl), ambient_masks(gl);
            PlannedShadows planned(ctx);
            std::unique_ptr<host::GBuffer> gbuffer;
            AccuracyJob accuracy(scene);
            Overlay overlay;
            CostHistory history;
            Recorder recorder;
            if (!options.record.empty()) recorder.open(options.record);

            ViewState state;
            // Start with the first technique that shadows the first light.
            state.technique = shadow_techniques(techniques).front();
            for (int i : shadow_techniques(techniques))
                if (!rig.lights().empty() && techniques.all()[size_t(i)].handles(rig.lights()[0].desc.type)) {
                    state.technique = i;
                    break;
                }
            auto technique_named = [&](const std::string& name) {
                const int i = techniques.find(name);
                if (i < 0) throw std::runtime_error("no technique '" + name + "' (loaded: see the panel)");
                return i;
            };
            auto choose = [&](const std::string& name, bool for_compare) {
                if (name == "planner" && !for_compare) {
                    if (!planned.available()) throw std::runtime_error(planned.error());
                    state.planned = true;
                    return;
                }
                const int i = technique_named(name);
                if (techniques.all()[size_t(i)].ambient_occlusion()) state.ambient = i;
                else if (for_compare) state.compare = i;
                else {
                    state.technique = i;
                    state.planned = false;
                }
            };
            if (!options.technique.empty()) choose(options.technique, false);
            if (!options.compare.empty()) choose(options.compare, true);
            state.side_by_side = options.side_by_side;
            overlay.wanted = options.accuracy;
            state.tour = options.demo;
            // The tour shows the techniques that shadow the first light (and `none`, the control).
            std::vector<int> toured;
            for (int i : shadow_techniques(techniques))
                if (rig.lights().empty() || techniques.all()[size_t(i)].handles(rig.lights()[0].desc.type)) toured.push_back(i);
            DemoTour tour(toured);
            const antumbra_light_desc tour_light = rig.lights().empty() ? antumbra_light_desc{} : rig.lights()[0].desc;

            bool orbiting = false;
            double last_x = 0, last_y = 0;
            const Clock::time_point started = Clock::now();
            std::vector<std::string> pending_screenshots;
            bool wipe_dragging = false;
            struct { bool active = false, down = false; float x = 0, y = 0; } scripted_mouse;
            long frame = 0;
            for (;; ++frame) {
                glfwPollEvents();
                if (glfwWindowShouldClose(window)) break;
                const Clock::time_point frame_start = Clock::now();
                const bool frames_done = options.frames > 0 && frame >= options.frames;
                // --frames ends the run, but not before a requested overlay has arrived.
                if (frames_done && !overlay.wanted && !overlay.awaiting) break;
                if (frames_done && std::chrono::duration<double>(Clock::now() - started).count() > 900.0)
                    throw std::runtime_error("the accuracy overlay did not finish in 15 minutes");

                for (const ScriptedAction& a : options.actions) {
                    if (a.frame != frame) continue;
                    if (a.verb == "technique") choose(a.argument, false);
                    else if (a.verb == "compare") choose(a.argument, true);
                    else if (a.verb == "side-by-side") state.side_by_side = a.argument != "off";
                    else if (a.verb == "ao") state.ambient = a.argument.empty() ? -1 : technique_named(a.argument);
                    else if (a.verb == "light") {
                        const antumbra_light_type t = host::light_type_from_name(a.argument);
                        if (t == ANTUMBRA_LIGHT_NONE) throw std::runtime_error("--at light: unknown type '" + a.argument + "'");
                        if (!rig.add(rig.placed(t))) throw std::runtime_error(rig.message());
                    } else if (a.verb == "resize") {
                        const size_t x = a.argument.find('x');
                        glfwSetWindowSize(window, std::atoi(a.argument.c_str()), std::atoi(a.argument.c_str() + x + 1));
                    } else if (a.verb == "iconify") glfwIconifyWindow(window);
                    else if (a.verb == "restore") glfwRestoreWindow(window);
                    else if (a.verb == "accuracy") overlay.wanted = true;
                    else if (a.verb == "screenshot") pending_screenshots.push_back(a.argument);
                    else if (a.verb == "mouse") {
                        scripted_mouse.active = a.argument != "off";
                        if (scripted_mouse.active) {
                            float x = 0, y = 0;
                            char button[8] = "";
                            if (std::sscanf(a.argument.c_str(), "%f,%f,%7s", &x, &y, button) < 2)
                                throw std::runtime_error("--at mouse wants X,Y[,down|up], got '" + a.argument + "'");
                            scripted_mouse.x = x;
                            scripted_mouse.y = y;
                            if (std::strcmp(button, "down") == 0) scripted_mouse.down = true;
                            if (std::strcmp(button, "up") == 0) scripted_mouse.down = false;
                        }
                    } else if (a.verb == "plan") {
                        planned.set_policy(a.argument.empty() ? "exact" : a.argument);
                        choose("planner", false);
                    } else if (a.verb == "param") set_param_by_name(techniques.all()[size_t(state.technique)], ctx, a.argument);
                }

                int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
                glfwGetFramebufferSize(window, &fb_w, &fb_h);
                glfwGetWindowSize(window, &win_w, &win_h);
                if (fb_w <= 0 || fb_h <= 0 || glfwGetWindowAttrib(window, GLFW_ICONIFIED)) {
                    // Minimised: nothing to draw into; keep the loop (and a script) going.
                    if (options.frames < 0) glfwWaitEventsTimeout(0.1);
                    continue;
                }
                const float fb_scale = win_w > 0 ? float(fb_w) / float(win_w) : 1.0f;
                apply_content_scale(window, content_scale);

                // The tour drives camera, first light and techniques.
                if (state.tour) {
                    const double t = options.frames > 0 ? tour.length_s() * double(frame) / double(options.frames)
                                                        : std::chrono::duration<double>(Clock::now() - started).count();
                    const TourPose pose = tour.at(t);
                    state.azimuth = pose.azimuth;
                    state.elevation = pose.elevation;
                    state.zoom = pose.zoom;
                    if (pose.technique >= 0) state.technique = pose.technique;
                    state.compare = pose.compare;
                    if (!rig.lights().empty()) {
                        antumbra_light_desc d = tour_light;
                        const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), pose.light_turn, glm::dvec3(0, 1, 0));
                        const glm::dvec3 c = bounds.center();
                        const glm::dvec3 p = glm::dvec3(turn * glm::dvec4(glm::dvec3(d.position[0], d.position[1], d.position[2]) - c, 1.0)) + c;
                        const glm::dvec3 dir = glm::dvec3(turn * glm::dvec4(d.direction[0], d.direction[1], d.direction[2], 0.0));
                        for (int k = 0; k < 3; ++k) {
                            d.position[k] = p[k];
                            d.direction[k] = dir[k];
                        }
                        // Only while the person has not changed the light's type.
                        if (rig.lights()[0].desc.type == tour_light.type) rig.update(0, d);
                    }
                }

                ImGui_ImplOpenGL3_NewFrame();
                ImGui_ImplGlfw_NewFrame();
                if (scripted_mouse.active) {
                    io.MousePos = ImVec2(scripted_mouse.x, scripted_mouse.y);
                    io.MouseDown[0] = scripted_mouse.down;
                }
                ImGui::NewFrame();

                // The panel on the left; the view takes the rest of the window.
                const float panel_w = std::min(float(win_w), 360.0f * content_scale);
                const int view_x = int(std::lround(panel_w * fb_scale));
                const int view_w = std::max(1, fb_w - view_x), view_h = std::max(1, fb_h);
                // Side by side, each technique gets half the view, seen by the same camera.
                const bool side_by_side = state.compare >= 0 && state.side_by_side;
                const int scene_w = side_by_side ? std::max(1, view_w / 2) : view_w;
                if (!gbuffer || gbuffer->width() != scene_w || gbuffer->height() != view_h) {
                    gbuffer = std::make_unique<host::GBuffer>(gl, scene_w, view_h);
                    materials.attach(*gbuffer);
                }

                // Input in the view: the wipe line and light handles first, then orbit and zoom.
                if (state.compare >= 0 && !side_by_side) {
                    const float line_x = panel_w + state.wipe * float(view_w) / fb_scale;
                    if (!io.WantCaptureMouse && ImGui::IsMouseClicked(ImGuiMouseButton_Left) &&
                        std::abs(io.MousePos.x - line_x) < 6.0f)
                        wipe_dragging = true;
                }
                if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) || state.compare < 0 || side_by_side) wipe_dragging = false;
                if (wipe_dragging)
                    state.wipe = std::clamp((io.MousePos.x - panel_w) * fb_scale / float(view_w), 0.0f, 1.0f);
                const bool dragging_light = rig.handles(
                    host::orbit_camera(bounds, state.azimuth, state.elevation, scene_w, view_h, state.zoom),
                    ImVec2(panel_w, 0.0f), fb_scale);
                if (!io.WantCaptureMouse && !dragging_light && !wipe_dragging) {
                    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && orbiting) {
                        state.azimuth -= double(io.MousePos.x - last_x) * 0.008;
                        state.elevation = std::clamp(state.elevation + double(io.MousePos.y - last_y) * 0.008, -1.4, 1.5);
                    }
                    orbiting = ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.MousePos.x > panel_w;
                    if (io.MouseWheel != 0.0f) state.zoom = std::clamp(state.zoom * std::pow(0.9, double(io.MouseWheel)), 0.2, 4.0);
                } else {
                    orbiting = false;
                }
                last_x = io.MousePos.x;
                last_y = io.MousePos.y;
                if (!io.WantCaptureKeyboard) {
                    if (ImGui::IsKeyPressed(GLFW_KEY_TAB)) {
                        state.technique = next_shadow_technique(techniques, state.technique, io.KeyShift ? -1 : 1);
                        state.planned = false;
                    }
                    if (ImGui::IsKeyPressed(GLFW_KEY_W))
                        state.compare = state.compare >= 0 ? -1 : next_shadow_technique(techniques, state.technique, 1);
                    if (ImGui::IsKeyPressed(GLFW_KEY_A)) overlay.wanted = true;
                    if (ImGui::IsKeyPressed(GLFW_KEY_F12) || ImGui::IsKeyPressed(GLFW_KEY_P)) {
                        char name[64];
                        std::snprintf(name, sizeof name, "antumbra-%ld.png", long(std::time(nullptr)));
                        pending_screenshots.push_back(name);
                    }
                    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
                }

                if (options.frames > 0 && frame == 0)
                    for (const LightRig::HandleSpot& h : rig.handle_spots())
                        std::printf("handle: light %d %s at %.1f,%.1f\n", h.light, h.kind == 0 ? "position" : "aim", h.x, h.y);

                // The frame: G-buffer, masks of every light, shading, composition.
                const host::Camera camera =
                    host::orbit_camera(bounds, state.azimuth, state.elevation, scene_w, view_h, state.zoom);
                materials.draw(camera);
                const antumbra_frame_desc fd = gbuffer->frame(camera);
                TechniqueEntry& shadow = techniques.all()[size_t(state.technique)];
                const size_t light_count = std::max<size_t>(rig.lights().size(), 1);
                left.ensure(scene_w, view_h, light_count);
                TechniqueCost cost, compare_cost, ambient_cost;
                if (state.planned) {
                    planned.render(registered.get(), rig.lights(), fd, left, state.measure, cost);
                    if (options.frames > 0) planned.print_when_changed();
                } else {
                    left.render(shadow, ctx, registered.get(), rig.lights(), fd, state.measure, cost);
                }
                // What the left of the wipe shows, as labels name it.
                const std::string shown = state.planned ? "planner (" + planned.policy_text() + ")" : shadow.name();
                TechniqueEntry* compare = state.compare >= 0 ? &techniques.all()[size_t(state.compare)] : nullptr;
                if (compare) {
                    right.ensure(scene_w, view_h, light_count);
                    right.render(*compare, ctx, registered.get(), rig.lights(), fd, state.measure, compare_cost);
                }
                GLuint ao = 0;
                if (state.ambient >= 0) {
                    ambient_masks.ensure(scene_w, view_h, 1);
                    ambient_masks.render_ambient(techniques.all()[size_t(state.ambient)], ctx, registered.get(), fd,
                                                 state.measure, ambient_cost);
                    ao = ambient_masks.shadowed(0) ? ambient_masks.mask(0) : 0;
                }
                ShadingInputs in;
                in.gbuffer = gbuffer.get();
                in.material = materials.material();
                in.camera = &camera;
                in.lights = &rig.lights();
                in.left = &left;
                in.right = compare && !side_by_side ? &right : nullptr;
                const int wipe_x = int(std::lround(state.wipe * float(scene_w)));
                in.wipe_x = wipe_x;
                in.ambient_left = in.ambient_right = ao;
                in.model = state.model;
                in.ambient = state.ambient_level;
                // Side by side the second view is shaded after the first is composed (below).
                lighting.shade(in);

                // The accuracy overlay: request with this frame's mask, show while current.
                const int selected = std::clamp(rig.selected(), 0, std::max(0, int(rig.lights().size()) - 1));
                // An overlay is current while camera, its light and the technique's settings are.
                auto signature_of = [&](int light) -> uint64_t {
                    return light >= 0 && size_t(light) < rig.lights().size()
                               ? view_signature(camera, rig.lights()[size_t(light)].desc, shadow)
                               : 0;
                };
                if (overlay.wanted && !accuracy.busy()) {
                    overlay.wanted = false;
                    if (rig.lights().empty() || !left.shadowed(size_t(selected))) {
                        overlay.message = rig.lights().empty() ? "no light to compare"
                                                               : shown + " does not shadow the selected light";
                        if (options.frames > 0) std::printf("accuracy: %s\n", overlay.message.c_str());
                    } else {
                        AccuracyRequest r;
                        r.label = shown + ", light " + std::to_string(selected) + " (" +
                                  light_type_label(rig.lights()[size_t(selected)].desc.type) + ")";
                        r.camera = camera;
                        r.light = rig.lights()[size_t(selected)].desc;
                        r.technique = host::read_red_float(gl, left.mask(size_t(selected)), scene_w, view_h);
                        std::vector<int> inst, prim;
                        host::read_ids(gl, gbuffer->ids(), scene_w, view_h, inst, prim);
                        r.raster_instance.assign(inst.begin(), inst.end());
                        r.raster_triangle.resize(prim.size());
                        for (size_t i = 0; i < prim.size(); ++i)
                            r.raster_triangle[i] = prim[i] < 0 ? 0xFFFFFFFFu : uint32_t(prim[i]);
                        r.light_index = selected;
                        r.signature = signature_of(selected);
                        overlay.message.clear();
                        overlay.printed = false;
                        accuracy.start(std::move(r));
                        overlay.awaiting = true;
                    }
                }
                if (std::optional<AccuracyResult> res = accuracy.take()) {
                    overlay.awaiting = false;
                    overlay.result = std::move(res);
                    const AccuracyResult& a = *overlay.result;
                    if (a.error.empty()) {
                        overlay.texture = antumbra::gl::make_texture(gl, GL_TEXTURE_2D);
                        gl.TextureStorage2D(overlay.texture.get(), 1, GL_RGBA8, a.width, a.height);
                        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
                        gl.TextureSubImage2D(overlay.texture.get(), 0, 0, 0, a.width, a.height, GL_RGBA, GL_UNSIGNED_BYTE,
                                             a.overlay.data());
                        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
                        if (a.hard)
                            std::printf("accuracy: %s: %.4f %% misclassified (%llu of %llu compared pixels, %llu "
                                        "silhouette), MAE %.5f, RMSE %.5f, traced in %.2f s\n",
                                        a.label.c_str(), 100.0 * a.misclassified, static_cast<unsigned long long>(a.wrong),
                                        static_cast<unsigned long long>(a.compared),
                                        static_cast<unsigned long long>(a.silhouette), a.mae, a.rmse, a.seconds);
                        else
                            std::printf("accuracy: %s: MAE %.5f, RMSE %.5f over %llu compared pixels (%llu silhouette; "
                                        "soft light: no lit/shadowed classes), traced in %.2f s\n",
                                        a.label.c_str(), a.mae, a.rmse, static_cast<unsigned long long>(a.compared),
                                        static_cast<unsigned long long>(a.silhouette), a.seconds);
                    } else {
                        std::printf("accuracy: %s: %s\n", a.label.c_str(), a.error.c_str());
                    }
                    std::fflush(stdout);
                }
                const bool overlay_current = overlay.result && overlay.result->error.empty() && overlay.texture &&
                                             overlay.result->signature == signature_of(overlay.result->light_index) &&
                                             overlay.result->width == scene_w && overlay.result->height == view_h;

                gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
                gl.Viewport(0, 0, fb_w, fb_h);
                gl.ClearColor(0.09f, 0.09f, 0.11f, 1.0f);
                gl.Clear(GL_COLOR_BUFFER_BIT);
                const int view_rect[4] = {view_x, 0, scene_w, view_h};
                lighting.compose(view_rect, overlay_current ? overlay.texture.get() : 0, state.overlay_opacity,
                                 compare && !side_by_side ? wipe_x : -1, state.exposure);
                if (side_by_side) {
                    in.left = &right;
                    lighting.shade(in);
                    const int right_rect[4] = {view_x + scene_w, 0, scene_w, view_h};
                    lighting.compose(right_rect, 0, 0.0f, -1, state.exposure);
                    ImDrawList* bg = ImGui::GetBackgroundDrawList();
                    const float half = float(scene_w) / fb_scale;
                    bg->AddText(ImVec2(panel_w + 8, 8), IM_COL32(255, 230, 150, 255), shown.c_str());
                    bg->AddText(ImVec2(panel_w + half + 8, 8), IM_COL32(255, 230, 150, 255), compare->info.name);
                    bg->AddLine(ImVec2(panel_w + half, 0), ImVec2(panel_w + half, float(win_h)), IM_COL32(20, 20, 24, 255), 2.0f);
                } else if (compare) {
                    ImDrawList* bg = ImGui::GetBackgroundDrawList();
                    const float x = panel_w + float(wipe_x) / fb_scale;
                    bg->AddText(ImVec2(x - ImGui::CalcTextSize(shown.c_str()).x - 8, 8), IM_COL32(255, 230, 150, 255),
                                shown.c_str());
                    bg->AddText(ImVec2(x + 8, 8), IM_COL32(255, 230, 150, 255), compare->info.name);
                }

                // ---- the panel ----
                ImGui::SetNextWindowPos(ImVec2(0, 0));
                ImGui::SetNextWindowSize(ImVec2(panel_w, float(win_h)));
                ImGui::Begin("antumbra", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
                if (ImGui::CollapsingHeader("Technique", ImGuiTreeNodeFlags_DefaultOpen)) {
                    if (planned.available()) {
                        if (ImGui::RadioButton("planner", state.planned)) state.planned = true;
                        if (ImGui::IsItemHovered())
                            ImGui::SetTooltip("antumbra_plan chooses, per light, a technique or a skip (planner.h)");
                        ImGui::SameLine();
                        ImGui::TextDisabled("chooses per light");
                    }
                    for (size_t i = 0; i < techniques.all().size(); ++i) {
                        const TechniqueEntry& t = techniques.all()[i];
                        if (t.ambient_occlusion()) continue;
                        if (ImGui::RadioButton(t.info.name, !state.planned && state.technique == int(i))) {
                            state.technique = int(i);
                            state.planned = false;
                        }
                        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", t.info.description, t.info.version);
                        light_type_chips(t);
                        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
                        ImGui::Indent();
                        ImGui::TextWrapped("%s", t.capabilities().c_str());
                        ImGui::Unindent();
                        ImGui::PopStyleColor();
                    }
                    ImGui::Separator();
                    if (!state.planned) {
                        ImGui::Text("%s parameters", shadow.info.name);
                        parameter_widgets(shadow, ctx);
                        if (!shadow.last_error.empty())
                            ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", shadow.last_error.c_str());
                    }
                }
                if (state.planned && ImGui::CollapsingHeader("Plan", ImGuiTreeNodeFlags_DefaultOpen)) planned.panel(rig.lights());
                if (ImGui::CollapsingHeader("Compare")) {
                    const char* preview = compare ? compare->info.name : "off";
                    if (ImGui::BeginCombo("right of the line", preview)) {
                        if (ImGui::Selectable("off", !compare)) state.compare = -1;
                        for (size_t i = 0; i < techniques.all().size(); ++i)
                            if (!techniques.all()[i].ambient_occlusion() &&
                                ImGui::Selectable(techniques.all()[i].info.name, state.compare == int(i)))
                                state.compare = int(i);
                        ImGui::EndCombo();
                    }
                    ImGui::Checkbox("side by side", &state.side_by_side);
                    if (!state.side_by_side) {
                        ImGui::SameLine();
                        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
                        ImGui::SliderFloat("wipe", &state.wipe, 0.0f, 1.0f, "%.2f");
                    }
                    if (compare) {
                        ImGui::Text("%s parameters", compare->info.name);
                        parameter_widgets(*compare, ctx);
                        if (!compare->last_error.empty())
                            ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", compare->last_error.c_str());
                    }
                }
                if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) rig.panel(&shadow);
                if (ImGui::CollapsingHeader("Materials and shading")) {
                    int model = int(state.model);
                    ImGui::RadioButton("metallic-roughness", &model, 0);
                    ImGui::SameLine();
                    ImGui::RadioButton("Blinn-Phong", &model, 1);
                    state.model = ShadingModel(model);
                    ImGui::SliderFloat("ambient", &state.ambient_level, 0.0f, 1.0f);
                    ImGui::SliderFloat("exposure", &state.exposure, 0.1f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
                    ImGui::Text("%zu materials, %zu textures", scene.materials.size(), scene.textures.size());
                    const char* ao_preview = state.ambient >= 0 ? techniques.all()[size_t(state.ambient)].info.name : "off";
                    if (ImGui::BeginCombo("ambient occlusion", ao_preview)) {
                        if (ImGui::Selectable("off", state.ambient < 0)) state.ambient = -1;
                        for (size_t i = 0; i < techniques.all().size(); ++i)
                            if (techniques.all()[i].ambient_occlusion() &&
                                ImGui::Selectable(techniques.all()[i].info.name, state.ambient == int(i)))
                                state.ambient = int(i);
                        ImGui::EndCombo();
                    }
                    if (state.ambient >= 0) parameter_widgets(techniques.all()[size_t(state.ambient)], ctx);
                }
                if (ImGui::CollapsingHeader("Accuracy", ImGuiTreeNodeFlags_DefaultOpen)) {
                    if (ImGui::Button(accuracy.busy() ? "tracing..." : "compare with the reference (A)") && !accuracy.busy())
                        overlay.wanted = true;
                    if (accuracy.busy()) ImGui::ProgressBar(accuracy.progress());
                    if (!overlay.message.empty()) ImGui::TextDisabled("%s", overlay.message.c_str());
                    if (overlay.result) {
                        const AccuracyResult& a = *overlay.result;
                        ImGui::TextWrapped("%s", a.label.c_str());
                        if (!a.error.empty()) {
                            ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", a.error.c_str());
                        } else {
                            if (a.hard) ImGui::Text("misclassified %.4f %% (%llu px)", 100.0 * a.misclassified,
                                                    static_cast<unsigned long long>(a.wrong));
                            ImGui::Text("MAE %.5f  RMSE %.5f", a.mae, a.rmse);
                            ImGui::TextDisabled("%llu px compared, %llu silhouette; %.1f s",
                                                static_cast<unsigned long long>(a.compared),
                                                static_cast<unsigned long long>(a.silhouette), a.seconds);
                            if (!overlay_current) ImGui::TextDisabled("(stale: the view, light or settings changed)");
                            ImGui::SliderFloat("overlay", &state.overlay_opacity, 0.0f, 1.0f);
                            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
                            ImGui::TextWrapped(a.hard ? "greys agree (lit, shadowed); red missed shadow, blue false shadow, "
                                                        "amber silhouette, dark green light behind the surface"
                                                      : "grey of the reference; red brighter than it, blue darker");
                            ImGui::PopStyleColor();
                        }
                    }
                }
                if (ImGui::CollapsingHeader("Cost", ImGuiTreeNodeFlags_DefaultOpen)) {
                    ImGui::Checkbox("measure GPU time per pass", &state.measure);
                    history.draw();
                    if (compare)
                        ImGui::Text("%s: GPU %.3f ms, %u passes", compare->info.name, compare_cost.gpu_ms, compare_cost.passes);
                }
                if (ImGui::CollapsingHeader("Help")) {
                    ImGui::Checkbox("demo tour", &state.tour);
                    ImGui::TextWrapped("%s", kUsage);
                }
                ImGui::End();

                ImGui::Render();
                gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
                gl.Viewport(0, 0, fb_w, fb_h);
                ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

                const bool last = options.frames > 0 && frame + 1 >= options.frames && !overlay.wanted && !overlay.awaiting;
                if (last && !options.screenshot.empty()) pending_screenshots.push_back(options.screenshot);
                for (const std::string& path : pending_screenshots) save_screenshot(gl, fb_w, fb_h, path);
                pending_screenshots.clear();
                glfwSwapBuffers(window);

                // Frame time: from after the event poll to after the swap.
                FrameRecord record;
                record.frame = frame;
                record.frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
                record.time_s = std::chrono::duration<double>(frame_start - started).count();
                record.technique = state.planned ? "planner" : shadow.name();
                record.settings = state.planned ? planned.policy_text() : shadow.settings();
                record.lights = lights_text(rig.lights());
                record.compare = compare ? compare->name() : "";
                record.cost = cost;
                history.push(record);
                recorder.write(record);
            }
        }
        antumbra_context_destroy(ctx);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "antumbra-viewer: %s\n", e.what());
        code = 1;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}
