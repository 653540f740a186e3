#include "light_classifier.hpp"

#include "shaders.hpp"

#include "volumes/shaders.hpp"

#include "shadow/bias.hpp"
#include "shadow/caster_reach.hpp"
#include "shadow/cube_face_culling.hpp"
#include "shadow/depth_format.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/glsl.hpp"
#include "shadow/light_fit.hpp"
#include "shadow/shadow_scene.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>

namespace antumbra::hybrid {

namespace s = shaders;

namespace {

constexpr shadow::DepthFormat kMapFormat = shadow::DepthFormat::depth32f;

// The host depth's quantum, for where a pixel's surface point can be: fixed-point formats
// step by 2^-bits, float ones by 2^-23 of the value (two steps taken, for rounding).
void depth_quantum(const GladGLContext& gl, GLuint depth_texture, float& absolute, float& relative) {
    GLint format = 0;
    gl.GetTextureLevelParameteriv(depth_texture, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    absolute = 0.0f;
    relative = 0.0f;
    switch (format) {
    case GL_DEPTH_COMPONENT32F:
    case GL_DEPTH32F_STENCIL8: relative = std::ldexp(1.0f, -22); break;
    case GL_DEPTH_COMPONENT16: absolute = std::ldexp(1.0f, -15); break;
    case GL_DEPTH_COMPONENT32: absolute = std::ldexp(1.0f, -22); break;
    default: absolute = std::ldexp(1.0f, -23); break;  // 24-bit
    }
}

}  // namespace

bool LightClassifier::Key::operator==(const Key& o) const {
    return inputs == o.inputs && std::memcmp(&view_proj, &o.view_proj, sizeof view_proj) == 0 &&
           casters == o.casters && far_plane == o.far_plane && faces == o.faces && margin == o.margin;
}

uint64_t LightClassifier::LightMaps::bytes() const {
    const uint64_t edge_texels = uint64_t(edges.resolution) * uint64_t(edges.resolution);
    const uint64_t cell_texels = uint64_t(cells_resolution) * uint64_t(cells_resolution);
    return map.memory_bytes() + cube.memory_bytes() + edge_texels * (edges.cube ? 6u : 1u) +
           4u * cell_texels * (cube_cells ? 6u : 1u);
}

LightClassifier::LightMaps& LightClassifier::entry_for(uint32_t light_id) {
    auto found = entries_.find(light_id);
    if (found == entries_.end()) {
        while (entries_.size() >= kMaxCachedLights) {
            auto oldest = entries_.begin();
            for (auto it = entries_.begin(); it != entries_.end(); ++it)
                if (it->second.last_use < oldest->second.last_use) oldest = it;
            entries_.erase(oldest);
        }
        found = entries_.try_emplace(light_id).first;
    }
    found->second.last_use = ++clock_;
    return found->second;
}

bool LightClassifier::ensure_programs(const GladGLContext& gl, std::string& error) {
    if (mask_program_) return true;
    const std::string map_glsl = std::string(s::kMapDeclarations) + s::kLinearDepth + s::kBlockCurvature;
    const std::string classify = std::string(plugin::kGlslScreenFrame) + map_glsl + s::kClassifyFragment;
    const std::string cell_bounds = map_glsl + s::kCellBoundsFragment;
    // The map's depth direction is the format's, fixed for this plugin.
    const std::string reversed =
        std::string("#define REVERSED ") + (shadow::depth_format_info(kMapFormat).reversed ? "1\n" : "0\n");
    // Per map projection (orthographic, perspective, cube): what the defines say.
    const std::string projections[3] = {"#define PERSPECTIVE 0\n#define CUBE 0\n" + reversed,
                                        "#define PERSPECTIVE 1\n#define CUBE 0\n" + reversed,
                                        "#define PERSPECTIVE 0\n#define CUBE 1\n" + reversed +
                                            shadow::kGlslCubeFaceCoords};
    const char* const names[3] = {"orthographic map", "perspective map", "cube map"};
    std::string labels[3][3];  // the jobs hold their c_str() until built
    std::vector<gl::ProgramJob> jobs = {
        {&edge_program_, "edge map", {{GL_VERTEX_SHADER, s::kEdgeVertex}, {GL_FRAGMENT_SHADER, s::kEdgeFragment}}, ""},
        {&mark_program_, "unsure marking",
         {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, s::kMarkFragment}}, ""},
        {&mask_program_, "unsure mask",
         {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, s::kMaskFragment}}, ""},
    };
    for (int p = 0; p < 3; ++p) {
        labels[p][0] = std::string("classification (") + names[p] + ")";
        labels[p][1] = std::string("classification from cell bounds (") + names[p] + ")";
        labels[p][2] = std::string("cell bounds (") + names[p] + ")";
        for (int cells = 0; cells < 2; ++cells)
            jobs.push_back({&classify_programs_[cells][p], labels[p][cells].c_str(),
                            {{GL_VERTEX_SHADER, volumes::shaders::kResolveVertex}, {GL_FRAGMENT_SHADER, classify}},
                            projections[p] + "#define CELL_BOUNDS " + (cells ? "1\n" : "0\n")});
        jobs.push_back({&cell_bound_programs_[p], labels[p][2].c_str(),
                        {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader}, {GL_FRAGMENT_SHADER, cell_bounds}},
                        projections[p]});
    }
    if (!gl::build_programs(gl, jobs, error)) return false;
    empty_vao_ = gl::make_vertex_array(gl);
    nearest_ = gl::make_sampler(gl);
    gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
    gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.SamplerParameteri(nearest_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return true;
}

bool LightClassifier::ensure_edge_map(const GladGLContext& gl, EdgeMap& edges, int resolution, bool cube,
                                      std::string& error) {
    if (edges.texture && edges.resolution == resolution && edges.cube == cube) return true;
    edges.texture = gl::make_texture(gl, cube ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D);
    if (cube)
        gl.TextureStorage3D(edges.texture.get(), 1, GL_R8, resolution, resolution, 6);
    else
        gl.TextureStorage2D(edges.texture.get(), 1, GL_R8, resolution, resolution);
    if (!edge_fbo_) edge_fbo_ = gl::make_framebuffer(gl);
    if (cube)
        gl.NamedFramebufferTextureLayer(edge_fbo_.get(), GL_COLOR_ATTACHMENT0, edges.texture.get(), 0, 0);
    else
        gl.NamedFramebufferTexture(edge_fbo_.get(), GL_COLOR_ATTACHMENT0, edges.texture.get(), 0);
    if (gl.CheckNamedFramebufferStatus(edge_fbo_.get(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        edges.texture.reset();
        error = "the edge-map framebuffer (" + std::to_string(resolution) + "^2" + (cube ? " x 6" : "") +
                ") is incomplete";
        return false;
    }
    edges.resolution = resolution;
    edges.cube = cube;
    return true;
}

bool LightClassifier::update(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                             const ClassifierSettings& settings, const volumes::Silhouettes& silhouettes,
                             bool& issued, std::string& error) {
    const antumbra_plugin_light& light = *call.light;
    has_map_ = false;
    is_cube_ = light.desc.type == ANTUMBRA_LIGHT_POINT;
    current_ = &entry_for(light.id);
    if (is_cube_) return update_cube(gl, profiler, call, settings, silhouettes, issued, error);
    LightMaps& maps = *current_;
    shadow::ShadowScene scene = shadow::shadow_scene_from(*call.scene);
    if (light.desc.type == ANTUMBRA_LIGHT_SPOT) {
        // The fit puts a spot's near plane at the nearest instance's distance, which an
        // off-axis caster undercuts along the axis; the exact technique takes the nearest
        // plane the map's precision allows instead (a point at the light: distance 0).
        shadow::Box apex;
        apex.add(glm::dvec3(light.desc.position[0], light.desc.position[1], light.desc.position[2]));
        scene.add(apex, false, false);
    }
    shadow::MapSettings map;
    map.resolution = settings.resolution;
    map.format = kMapFormat;
    map.bias.mode = shadow::BiasMode::constant;  // no slope offset: the classifier knows every depth as drawn
    shadow::MapLayout layout;
    layout.resolution = settings.resolution;
    layout.reversed_depth = shadow::depth_format_info(kMapFormat).reversed;
    // The classifier reads a 4x4 block around a receiver and edges up to the margin's reach.
    layout.pad_texels = 3.0 + 2.25 * settings.margin;
    // A directional light keeps the frustum its cached maps were drawn with while that still
    // covers what the camera sees (fit_directional's hysteresis), so a moving camera reuses them.
    const shadow::LightSpace* previous = maps.key ? &maps.light : nullptr;
    const shadow::LightSpace fitted =
        shadow::fit_map_light(call, scene, layout, shadow::depth_format_info(kMapFormat).min_near_ratio, previous);
    if (!shadow::needs_map(light, scene) || fitted.empty) return true;
    has_map_ = true;

    // Keyed as shadowmap's cache: the light's generation and the casters in its reach, not
    // the whole scene's geometry generation (an instance moving elsewhere keeps the maps).
    shadow::MapInputs inputs = shadow::MapInputs::of(call, map);
    inputs.geometry_generation = 0;
    const Key key{inputs, fitted.view_proj, shadow::casters_in_reach(*call.scene, light, fitted), 0.0, 0,
                  settings.margin};
    if (maps.map.allocated() && maps.edges.texture && maps.key && *maps.key == key)
        return reuse(gl, profiler, maps, settings.resolution, false, 1u, issued, error);
    maps.key.reset();
    maps.light = fitted;
    if (!maps.map.ensure(gl, settings.resolution, kMapFormat, error)) return false;
    if (!ensure_edge_map(gl, maps.edges, settings.resolution, false, error)) return false;
    profiler.begin_pass("shadow_map");
    maps.map.render(gl, *call.scene, maps.light, map.bias, profiler);
    EdgeView view;
    view.clip_from_world = maps.light.view_proj;
    // A perspective map cuts edges where they pass behind the light's near region.
    if (maps.light.projection == shadow::LightProjection::perspective) view.min_w = float(0.5 * maps.light.near_plane);
    draw_edges(gl, maps.edges, *call.scene, silhouettes, settings.margin, {view});
    profiler.end_pass();
    maps.key = key;
    maps.uses = 0;
    maps.cells_ready = false;
    issued = true;
    return true;
}

// A point light: the cube block's distance map, face by face, and an edge map per face in
// the same face projection. Faces the frame needs no lookup from (lib/shadow's face culling)
// are not drawn; the classification treats their pixels as unsure, so the culling decides
// only cost, never a pixel's answer.
bool LightClassifier::update_cube(const GladGLContext& gl, gl::PassProfiler& profiler, const antumbra_call& call,
                                  const ClassifierSettings& settings, const volumes::Silhouettes& silhouettes,
                                  bool& issued, std::string& error) {
    const antumbra_plugin_light& light = *call.light;
    LightMaps& maps = *current_;
    const shadow::ShadowScene scene = shadow::shadow_scene_from(*call.scene);
    const shadow::CubeLight fitted = shadow::fit_cube_light(light, scene);
    if (!shadow::needs_map(light, scene) || fitted.range.empty) return true;
    shadow::MapSettings map;
    map.resolution = settings.resolution;
    map.format = kMapFormat;
    map.bias.mode = shadow::BiasMode::constant;  // no slope term: the classifier recovers every distance
    const uint32_t with_casters =
        shadow::cube_faces_with_casters(shadow::cube_casters(*call.scene, fitted), fitted);
    uint32_t drawn = shadow::cube_faces_needed(call, scene, fitted, map);
    has_map_ = true;

    Key key{shadow::MapInputs::of(call, map), shadow::cube_face_clip_from_world(0, fitted.position, fitted.range.near_plane),
            0, fitted.range.far_plane, drawn, settings.margin};
    // Faces drawn for the same texels stay valid (as cubemap's cache keeps them): a camera
    // needing only those reuses the maps, one needing another face redraws the union, so a
    // camera moving round a static light redraws it at most a few times.
    if (maps.key && maps.cube.allocated()) {
        Key same_faces = key;
        same_faces.faces = maps.key->faces;
        if (*maps.key == same_faces) {
            drawn |= maps.key->faces;
            key.faces = drawn;
        }
    }
    if (maps.cube.allocated() && maps.edges.texture && maps.key && *maps.key == key) {
        maps.cube_valid_faces = (drawn | ~with_casters) & shadow::kAllCubeFaces;
        return reuse(gl, profiler, maps, settings.resolution, true, drawn, issued, error);
    }
    maps.key.reset();
    maps.cube_light = fitted;
    maps.cube_valid_faces = (drawn | ~with_casters) & shadow::kAllCubeFaces;
    if (!maps.cube.ensure(gl, settings.resolution, kMapFormat, error)) return false;
    if (!ensure_edge_map(gl, maps.edges, settings.resolution, true, error)) return false;
    maps.cube.render(gl, *call.scene, maps.cube_light, map.bias, shadow::CubeFillMethod::six_passes, profiler, drawn);
    profiler.begin_pass("edge_map");
    std::vector<EdgeView> views;
    for (int face = 0; face < 6; ++face) {
        EdgeView view;
        view.clip_from_world = shadow::cube_face_clip_from_world(face, maps.cube_light.position,
                                                                 maps.cube_light.range.near_plane);
        view.min_w = float(0.5 * maps.cube_light.range.near_plane);
        view.layer = face;
        view.edges = (drawn & (1u << face)) != 0;  // every face is cleared; the drawn ones get edges
        views.push_back(view);
    }
    draw_edges(gl, maps.edges, *call.scene, silhouettes, settings.margin, views);
    profiler.end_pass();
    maps.key = key;
    maps.uses = 0;
    maps.cells_ready = false;
    issued = true;
    return true;
}

// A map classified once is likely to be classified again (a static light): from its second
// use on, the classification reads the cell bounds, formed here once. A map drawn for every
// call (a moving light) never pays for them.
bool LightClassifier::reuse(const GladGLContext& gl, gl::PassProfiler& profiler, LightMaps& maps, int resolution,
                            bool cube, uint32_t drawn_faces, bool& issued, std::string& error) {
    if (maps.uses == 0 || maps.cells_ready) return true;
    issued = true;
    if (!maps.cells || maps.cells_resolution != resolution || maps.cube_cells != cube) {
        maps.cells = gl::make_texture(gl, cube ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D);
        if (cube)
            gl.TextureStorage3D(maps.cells.get(), 1, GL_R32F, resolution, resolution, 6);
        else
            gl.TextureStorage2D(maps.cells.get(), 1, GL_R32F, resolution, resolution);
        maps.cells_resolution = resolution;
        maps.cube_cells = cube;
    }
    profiler.begin_pass("cell_bounds");
    const bool perspective = !cube && maps.light.projection == shadow::LightProjection::perspective;
    const GLuint program = cell_bound_programs_[cube ? 2 : perspective ? 1 : 0].get();
    gl.ProgramUniform1i(program, s::kResolution, resolution);
    if (cube) {
        gl.ProgramUniform2f(program, s::kNearFar, float(maps.cube_light.range.near_plane),
                            float(maps.cube_light.range.far_plane));
        const glm::vec2 store(maps.cube.stored_distance_constant_bias());
        gl.ProgramUniform2f(program, s::kCubeStore, store.x, store.y);
    } else {
        gl.ProgramUniform2f(program, s::kNearFar, float(maps.light.near_plane), float(maps.light.far_plane));
    }
    gl.BindTextureUnit(s::kMapUnit, cube ? maps.cube.face_array() : maps.map.texture());
    gl.BindSampler(s::kMapUnit, nearest_.get());
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, edge_fbo_.get());
    gl.ViewportIndexedf(0, 0.0f, 0.0f, float(resolution), float(resolution));
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    gl.Disablei(GL_SCISSOR_TEST, 0);
    gl.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    const GLfloat flat[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int layer = 0; layer < (cube ? 6 : 1); ++layer) {
        if (cube)
            gl.NamedFramebufferTextureLayer(edge_fbo_.get(), GL_COLOR_ATTACHMENT0, maps.cells.get(), 0, layer);
        else
            gl.NamedFramebufferTexture(edge_fbo_.get(), GL_COLOR_ATTACHMENT0, maps.cells.get(), 0);
        if (gl.CheckNamedFramebufferStatus(edge_fbo_.get(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            profiler.end_pass();
            error = "the cell-bound framebuffer (" + std::to_string(resolution) + "^2, R32F) is incomplete";
            return false;
        }
        if (!(drawn_faces & (1u << layer))) {
            // A face not drawn holds its clear value everywhere: a flat sheet, bound 0.
            gl.ClearNamedFramebufferfv(edge_fbo_.get(), GL_COLOR, 0, flat);
            continue;
        }
        gl.ProgramUniform1i(program, s::kLayer, layer);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        profiler.count_draw(1);
    }
    profiler.end_pass();
    maps.cells_ready = true;
    return true;
}

void LightClassifier::draw_edges(const GladGLContext& gl, const EdgeMap& edges, const antumbra_scene_data& scene,
                                 const volumes::Silhouettes& silhouettes, double margin,
                                 const std::vector<EdgeView>& views) {
    namespace vs = volumes::shaders;
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, edge_fbo_.get());
    gl.ViewportIndexedf(0, 0.0f, 0.0f, float(edges.resolution), float(edges.resolution));
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.Disablei(GL_SCISSOR_TEST, 0);  // index 0 only: the state guard covers viewport 0
    gl.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const GLuint program = edge_program_.get();
    // An edge reaches the receivers' block when it passes within 2.12 texels of the texel
    // that holds them (docs/hybrid.md): marked that far, times the margin.
    gl.ProgramUniform1f(program, s::kHalfWidth, float(2.25 * margin));
    gl.ProgramUniform1i(program, s::kMapResolution, edges.resolution);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    for (const EdgeView& view : views) {
        if (view.layer < 0)
            gl.NamedFramebufferTexture(edge_fbo_.get(), GL_COLOR_ATTACHMENT0, edges.texture.get(), 0);
        else
            gl.NamedFramebufferTextureLayer(edge_fbo_.get(), GL_COLOR_ATTACHMENT0, edges.texture.get(), 0,
                                            view.layer);
        gl.ClearNamedFramebufferfv(edge_fbo_.get(), GL_COLOR, 0, none);
        if (!view.edges) continue;
        gl.ProgramUniform1f(program, s::kMinW, view.min_w);
        for (uint32_t i = 0; i < scene.instance_count; ++i) {
            const antumbra_instance_data& inst = scene.instances[i];
            if (inst.flags & ANTUMBRA_INSTANCE_NO_CAST) continue;
            const volumes::Silhouettes::Volume* volume = silhouettes.find(inst.id);
            if (!volume) continue;
            const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
            const glm::mat4 clip(view.clip_from_world * plugin::to_dmat4(inst.model));
            gl.ProgramUniformMatrix4fv(program, s::kClipFromObject, 1, GL_FALSE, glm::value_ptr(clip));
            gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, vs::kPositions, mesh.position_buffer);
            gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, vs::kEdges, mesh.edge_buffer);
            gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, vs::kRecords, volume->records.get());
            gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, volume->commands.get());
            gl.DrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(volumes::kSixVerticesCommand));
        }
    }
}

void LightClassifier::ensure_screen_targets(const GladGLContext& gl, int width, int height, int tile_size) {
    if (!class_image_ || class_width_ != width || class_height_ != height) {
        class_image_ = gl::make_texture(gl, GL_TEXTURE_2D);
        gl.TextureStorage2D(class_image_.get(), 1, GL_R8UI, width, height);
        class_width_ = width;
        class_height_ = height;
    }
    const int tx = (width + tile_size - 1) / tile_size, ty = (height + tile_size - 1) / tile_size;
    if (!tiles_ || tx != tiles_x_ || ty != tiles_y_) {
        tiles_ = gl::make_buffer(gl);
        gl.NamedBufferStorage(tiles_.get(), GLsizeiptr(tx) * ty * 4, nullptr, GL_DYNAMIC_STORAGE_BIT);
        tiles_x_ = tx;
        tiles_y_ = ty;
    }
}

const std::vector<uint32_t>& LightClassifier::classify(const GladGLContext& gl, gl::PassProfiler& profiler,
                                                       const antumbra_call& call, const ClassifierSettings& settings,
                                                       const volumes::DepthConvention& depth) {
    const antumbra_plugin_frame& frame = *call.frame;
    const int width = frame.viewport[2], height = frame.viewport[3];
    ensure_screen_targets(gl, width, height, settings.tile_size);
    const GLuint zero = 0;
    gl.ClearNamedBufferData(tiles_.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    // Background pixels are never classified (below), so they must read as lit.
    gl.ClearTexImage(class_image_.get(), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, &zero);

    profiler.begin_pass("classify");
    const bool cube = has_map_ && is_cube_;
    const LightMaps* maps = has_map_ ? current_ : nullptr;
    const bool perspective = maps && !cube && maps->light.projection == shadow::LightProjection::perspective;
    const bool cells = maps && maps->cells_ready;
    const GLuint program = classify_programs_[cells ? 1 : 0][cube ? 2 : perspective ? 1 : 0].get();
    screen_frame_.bind(gl, program, frame);
    const glm::dmat4 view_from_clip = glm::inverse(plugin::to_dmat4(frame.projection));
    // A cube map is read by light-relative position (formed in double: the light's offset
    // is removed before anything is rounded to float), a 2D map by its light clip.
    glm::dmat4 light_from_world = maps && !cube ? maps->light.view_proj : glm::dmat4(1.0);
    if (cube) light_from_world[3] = glm::dvec4(-maps->cube_light.position, 1.0);
    const glm::mat4 m(light_from_world * glm::inverse(plugin::to_dmat4(frame.view)) * view_from_clip);
    const glm::vec4 view_w_row(glm::row(view_from_clip, 3));
    float ulp_abs = 0.0f, ulp_rel = 0.0f;
    depth_quantum(gl, frame.depth_texture, ulp_abs, ulp_rel);
    gl.ProgramUniformMatrix4fv(program, s::kLightFromClip, 1, GL_FALSE, glm::value_ptr(m));
    gl.ProgramUniform4fv(program, s::kViewWRow, 1, glm::value_ptr(view_w_row));
    gl.ProgramUniform1i(program, s::kResolution, settings.resolution);
    gl.ProgramUniform1f(program, s::kMargin, float(settings.margin));
    gl.ProgramUniform1f(program, s::kDepthUlpAbs, ulp_abs);
    gl.ProgramUniform1f(program, s::kDepthUlpRel, ulp_rel);
    gl.ProgramUniform1i(program, s::kTileSize, settings.tile_size);
    gl.ProgramUniform1i(program, s::kTilesX, tiles_x_);
    // Off a spot's map is outside its cone, where the light pass already wrote 0.
    gl.ProgramUniform1i(program, s::kOutsideIsLit, call.light->desc.type == ANTUMBRA_LIGHT_SPOT);
    gl.ProgramUniform1i(program, s::kNoMap, has_map_ ? 0 : 1);
    if (cube) {
        gl.ProgramUniform2f(program, s::kNearFar, float(maps->cube_light.range.near_plane),
                            float(maps->cube_light.range.far_plane));
        gl.ProgramUniform1i(program, s::kValidFaces, int(maps->cube_valid_faces));
        const glm::vec2 store(maps->cube.stored_distance_constant_bias());
        gl.ProgramUniform2f(program, s::kCubeStore, store.x, store.y);
    } else if (maps) {
        gl.ProgramUniform2f(program, s::kNearFar, float(maps->light.near_plane), float(maps->light.far_plane));
    }
    if (maps) {
        gl.BindTextureUnit(s::kMapUnit, cube ? maps->cube.face_array() : maps->map.texture());
        gl.BindSampler(s::kMapUnit, nearest_.get());
        gl.BindTextureUnit(s::kEdgeUnit, maps->edges.texture.get());
        gl.BindSampler(s::kEdgeUnit, nearest_.get());
        if (cells) {
            gl.BindTextureUnit(s::kCellsUnit, maps->cells.get());
            gl.BindSampler(s::kCellsUnit, nearest_.get());
        }
        ++current_->uses;
    }
    gl.BindImageTexture(s::kClassImage, class_image_.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8UI);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, s::kTilesBinding, tiles_.get());
    // The triangle lies on the far plane and the depth test passes only where the host drew
    // something: background pixels are rejected before the shader runs (early fragment
    // tests), which a CPU rasterizer turns into skipped work, unlike a branch in the shader.
    gl.ProgramUniform1f(program, volumes::shaders::kFarNdc, depth.far_ndc);
    gl.ClipControl(GL_LOWER_LEFT, depth.zero_to_one ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    gl.Enable(GL_DEPTH_CLAMP);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.DepthFunc(depth.reversed ? GL_LESS : GL_GREATER);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_BLEND);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    profiler.count_draw(1);
    gl.Disable(GL_DEPTH_TEST);  // the passes after this one set their own
    gl.MemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    tile_flags_.resize(size_t(tiles_x_) * size_t(tiles_y_));
    gl.GetNamedBufferSubData(tiles_.get(), 0, GLsizeiptr(tile_flags_.size() * 4), tile_flags_.data());
    profiler.end_pass();
    return tile_flags_;
}

void LightClassifier::draw_unsure(const GladGLContext& gl, const antumbra_plugin_frame& frame, bool mask_output) const {
    const GLuint program = mask_output ? mask_program_.get() : mark_program_.get();
    gl.ProgramUniform2i(program, 0, frame.viewport[0], frame.viewport[1]);
    gl.BindImageTexture(s::kClassImage, class_image_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8UI);
    gl.UseProgram(program);
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

uint64_t LightClassifier::gpu_bytes() const {
    uint64_t bytes = 0;
    for (const auto& [id, maps] : entries_) bytes += maps.bytes();
    bytes += uint64_t(class_width_) * uint64_t(class_height_);
    bytes += uint64_t(tiles_x_) * uint64_t(tiles_y_) * 4;
    return bytes;
}

}  // namespace antumbra::hybrid
