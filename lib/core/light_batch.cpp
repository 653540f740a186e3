// antumbra_technique_render_lights: many lights in one call. The whole batch is checked
// before anything is drawn; then a plugin offering "antumbra.light_batch/1" renders it in
// one call, and for any other plugin the library runs its single-light render per light,
// so every technique takes a batch and gives the masks single calls give.
#include "core/internal.hpp"
#include "core/light_culling.hpp"
#include "core/plugin_views.hpp"
#include "core/skipped_output.hpp"

#include "gl/debug_capture.hpp"
#include "gl/targets.hpp"

#include <antumbra/ext/light_batch.h>
#include <antumbra/ext/light_cache.h>

#include <algorithm>
#include <set>

namespace antumbra::core {

namespace {

constexpr const char* kFn = "antumbra_technique_render_lights";

antumbra_status fail(antumbra_context& ctx, antumbra_status st, const std::string& message) {
    return ctx.fail(st, std::string(kFn) + ": " + message);
}

// 2D texture views of the host's array layers, made for one call and deleted after it: a
// view kept across calls would keep a deleted array's storage alive under a reused name.
class LayerViews {
public:
    explicit LayerViews(const GladGLContext& gl) : gl_(gl) {}
    ~LayerViews() {
        if (!names_.empty()) gl_.DeleteTextures(GLsizei(names_.size()), names_.data());
    }
    LayerViews(const LayerViews&) = delete;
    LayerViews& operator=(const LayerViews&) = delete;
    GLuint make(GLuint array, GLenum format, GLuint layer) {
        GLuint view = 0;
        gl_.GenTextures(1, &view);  // a view needs a name that was never bound
        names_.push_back(view);
        gl_.TextureView(view, GL_TEXTURE_2D, array, format, 0, 1, layer, 1);
        return view;
    }

private:
    const GladGLContext& gl_;
    std::vector<GLuint> names_;
};

antumbra_status check_texture_output(antumbra_context& ctx, GLuint name, const std::string& field,
                                     const antumbra_frame_desc& frame) {
    const int64_t need_w = int64_t(frame.viewport[0]) + frame.viewport[2];
    const int64_t need_h = int64_t(frame.viewport[1]) + frame.viewport[3];
    if (name == 0) return fail(ctx, ANTUMBRA_ERROR_MISSING_TARGET, field + " is 0");
    const gl::ImageInfo out = gl::describe_texture(ctx.gl, name);
    if (!out.exists || out.target != GL_TEXTURE_2D)
        return fail(ctx, ANTUMBRA_ERROR_MISSING_TARGET, field + " " + std::to_string(name) + " is not a 2D texture");
    if (!out.color_renderable || out.depth_bits > 0)
        return fail(ctx, ANTUMBRA_ERROR_MISSING_TARGET,
                    field + " has format " + gl::format_name(out.internal_format) + ", which is not colour-renderable");
    if (out.width < need_w || out.height < need_h)
        return fail(ctx, ANTUMBRA_ERROR_MISSING_TARGET,
                    field + " is " + std::to_string(out.width) + "x" + std::to_string(out.height) +
                        ", smaller than the viewport needs (" + std::to_string(need_w) + "x" + std::to_string(need_h) + ")");
    if (name == frame.depth_texture || name == frame.normal_texture ||
        (frame.depth_stencil.target != ANTUMBRA_GL_RENDERBUFFER && name == frame.depth_stencil.name))
        return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, field + " is also an input of the frame");
    return ANTUMBRA_OK;
}

// Checks the outputs and gives one 2D texture per light (views for array layers).
antumbra_status resolve_outputs(antumbra_context& ctx, const antumbra_light_outputs* outputs, uint32_t count,
                                const antumbra_frame_desc& frame, LayerViews& views, std::vector<GLuint>& names) {
    if (!outputs) return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "outputs is NULL");
    if (antumbra_status st = check_struct_size(ctx, std::string(kFn) + ": outputs", outputs->struct_size,
                                               sizeof(antumbra_light_outputs)))
        return st;
    names.clear();
    if (outputs->kind == ANTUMBRA_LIGHT_OUTPUTS_TEXTURES) {
        if (!outputs->textures) return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "outputs->textures is NULL");
        std::set<GLuint> seen;
        for (uint32_t i = 0; i < count; ++i) {
            const std::string field = "outputs->textures[" + std::to_string(i) + "]";
            if (antumbra_status st = check_texture_output(ctx, outputs->textures[i], field, frame)) return st;
            if (!seen.insert(outputs->textures[i]).second)
                return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT,
                            field + " is the texture of another light; each light needs its own output");
            names.push_back(outputs->textures[i]);
        }
        return ANTUMBRA_OK;
    }
    if (outputs->kind != ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY)
        return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "outputs->kind is not an ANTUMBRA_LIGHT_OUTPUTS_* value");
    const GladGLContext& gl = ctx.gl;
    const GLuint array = outputs->array_texture;
    if (array == 0 || !gl.IsTexture(array))
        return fail(ctx, ANTUMBRA_ERROR_MISSING_TARGET, "outputs->array_texture " + std::to_string(array) + " is not a texture");
    GLint target = 0, immutable = 0, layers = 0, format = 0;
    gl.GetTextureParameteriv(array, GL_TEXTURE_TARGET, &target);
    if (target != GL_TEXTURE_2D_ARRAY)
        return fail(ctx, ANTUMBRA_ERROR_MISSING_TARGET,
                    "outputs->array_texture " + std::to_string(array) + " is not a GL_TEXTURE_2D_ARRAY");
    gl.GetTextureParameteriv(array, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    if (!immutable)
        return fail(ctx, ANTUMBRA_ERROR_MISSING_TARGET,
                    "outputs->array_texture has mutable storage; allocate it with glTextureStorage3D so that "
                    "its layers can be viewed as 2D textures");
    gl.GetTextureLevelParameteriv(array, 0, GL_TEXTURE_DEPTH, &layers);
    gl.GetTextureLevelParameteriv(array, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    if (uint64_t(outputs->first_layer) + count > uint64_t(layers))
        return fail(ctx, ANTUMBRA_ERROR_OUT_OF_RANGE,
                    "outputs->first_layer " + std::to_string(outputs->first_layer) + " + " + std::to_string(count) +
                        " lights needs " + std::to_string(uint64_t(outputs->first_layer) + count) +
                        " layers; outputs->array_texture has " + std::to_string(layers));
    for (uint32_t i = 0; i < count; ++i) {
        const GLuint view = views.make(array, GLenum(format), outputs->first_layer + i);
        const std::string field = "outputs->array_texture layer " + std::to_string(outputs->first_layer + i);
        if (antumbra_status st = check_texture_output(ctx, view, field, frame)) return st;
        names.push_back(view);
    }
    return ANTUMBRA_OK;
}

void add_stats(const antumbra_stats& one, antumbra_stats& sum) {
    sum.pass_count += one.pass_count;
    sum.draw_calls += one.draw_calls;
    sum.samples_passed += one.samples_passed;
    sum.gpu_ms += one.gpu_ms;
    sum.gpu_memory_bytes = one.gpu_memory_bytes;
    sum.cached = sum.cached && one.cached;
    for (uint32_t p = 0; p < one.pass_count && p < ANTUMBRA_MAX_PASSES; ++p) {
        const uint32_t at = sum.pass_count - one.pass_count + p;
        if (at < ANTUMBRA_MAX_PASSES) sum.passes[at] = one.passes[p];
    }
}

// The library's loop: one validated single-light render per light.
antumbra_status render_each(antumbra_technique& t, antumbra_scene& scene, const antumbra_light* lights, uint32_t count,
                            const antumbra_frame_desc& frame, const std::vector<GLuint>& outputs,
                            antumbra_stats* stats, antumbra_light_stats* light_stats) {
    // With the cache extension, its figures before and after each light give the light's
    // evictions and the cache's bytes.
    const antumbra_ext_light_cache* cache =
        t.plugin->api.get_extension && t.instance
            ? static_cast<const antumbra_ext_light_cache*>(t.plugin->api.get_extension(t.instance, ANTUMBRA_EXT_LIGHT_CACHE))
            : nullptr;
    auto cache_now = [&] {
        antumbra_plugin_cache_info info{};
        info.struct_size = sizeof info;
        if (cache && cache->get_info(t.instance, &info) != ANTUMBRA_OK) info = antumbra_plugin_cache_info{};
        return info;
    };
    antumbra_frame_desc one_frame = frame;
    for (uint32_t i = 0; i < count; ++i) {
        const antumbra_plugin_cache_info before = light_stats ? cache_now() : antumbra_plugin_cache_info{};
        one_frame.output_texture = outputs[i];
        antumbra_stats one{};
        one.struct_size = sizeof one;
        one.flags = stats ? stats->flags : 0;
        const bool want = stats || light_stats;
        const antumbra_status st = run_call(&t, &scene, lights[i], &one_frame, want ? &one : nullptr, true, kFn);
        if (st != ANTUMBRA_OK) return st;
        if (stats) add_stats(one, *stats);
        if (light_stats) {
            antumbra_light_stats& ls = light_stats[i];
            ls.result = one.cached ? ANTUMBRA_LIGHT_RESULT_CACHED : ANTUMBRA_LIGHT_RESULT_RAN;
            ls.pass_count = one.pass_count;
            ls.draw_calls = one.draw_calls;
            ls.gpu_ms = one.gpu_ms;
            ls.cache_bytes = one.gpu_memory_bytes;
            if (cache) {
                const antumbra_plugin_cache_info after = cache_now();
                ls.evictions = uint32_t(after.evictions - before.evictions);
                ls.cache_bytes = after.bytes;
            }
        }
    }
    return ANTUMBRA_OK;
}

// The plugin's own batch: one call with frozen views of every light.
struct LightBatchExtension {
    const antumbra_ext_light_batch* table = nullptr;
    void* instance = nullptr;
};

antumbra_status render_batch(antumbra_technique& t, antumbra_scene& scene, const LightBatchExtension& ext,
                             const std::vector<const Light*>& lights, const antumbra_frame_desc& frame,
                             const std::vector<GLuint>& outputs, antumbra_stats* stats,
                             antumbra_light_stats* light_stats) {
    antumbra_context& ctx = *t.context;
    const antumbra_plugin_api& api = t.plugin->api;
    // Culling as a single render does it (run_call): a skipped light is the library's under
    // WRITE_ONE and WRITE_NOTHING (its output written here, or left as it is); under REACH
    // it goes to the plugin as a light casting no shadow, under another generation, so that
    // it writes its reach mask and no cache of the shadowing light is taken for it.
    std::vector<antumbra_plugin_light> light_views;
    std::vector<GLuint> plugin_outputs;
    std::vector<size_t> batch_index;  // the plugin's light k is lights[batch_index[k]]
    for (size_t i = 0; i < lights.size(); ++i) {
        antumbra_plugin_light view = plugin_light_for(t, *lights[i]);
        if (t.culling != ANTUMBRA_CULLING_OFF) {
            const LightCull cull = cull_light(scene.plugin_view(), view.desc, frame.view, frame.projection,
                                              frame.depth_range);
            if (cull.reason != ANTUMBRA_SKIP_NONE && t.culling != ANTUMBRA_CULLING_REACH) {
                if (t.culling == ANTUMBRA_CULLING_WRITE_ONE) {
                    antumbra_frame_desc one = frame;
                    one.output_texture = outputs[i];
                    if (antumbra_status st = write_visibility_one(ctx, one, kFn)) return st;
                }
                if (light_stats) light_stats[i].result = ANTUMBRA_LIGHT_RESULT_SKIPPED;
                continue;
            }
            if (cull.reason != ANTUMBRA_SKIP_NONE) as_reach_only(view);
        }
        light_views.push_back(view);
        plugin_outputs.push_back(outputs[i]);
        batch_index.push_back(i);
    }
    if (light_views.empty()) return ANTUMBRA_OK;
    const antumbra_plugin_frame frame_view = plugin_frame(frame);
    antumbra_plugin_stats stats_view{};
    if (stats) stats_view = plugin_stats(*stats);
    std::vector<antumbra_plugin_light_stats> light_stat_views(light_views.size());
    for (auto& v : light_stat_views) v.struct_size = sizeof v;

    antumbra_light_batch_call call{};
    call.scene = &scene.plugin_view();
    call.lights = light_views.data();
    call.output_textures = plugin_outputs.data();
    call.frame = &frame_view;
    call.stats = stats ? &stats_view : nullptr;
    call.light_stats = light_stats ? light_stat_views.data() : nullptr;
    call.params = t.params.data();
    call.param_ids = t.param_ids.data();
    call.param_count = uint32_t(t.params.size());
    call.light_count = uint32_t(light_views.size());

    t.plugin_error.clear();
    antumbra_status st;
    {
        gl::DebugCapture capture(ctx.gl, (ctx.flags & ANTUMBRA_CONTEXT_CAPTURE_GL_DEBUG) != 0,
                                 [&ctx, &api](GLenum, GLenum type, GLenum, const char* message) {
                                     ctx.log(type == GL_DEBUG_TYPE_ERROR ? ANTUMBRA_LOG_ERROR : ANTUMBRA_LOG_DEBUG,
                                             std::string("GL debug (") + api.name + "): " + message);
                                 });
        st = ext.table->render_lights(ext.instance, &call);
    }
    if (stats) copy_stats(stats_view, *stats);
    if (light_stats)
        for (size_t k = 0; k < light_views.size(); ++k) {
            const antumbra_plugin_light_stats& from = light_stat_views[k];
            antumbra_light_stats& to = light_stats[batch_index[k]];
            to.result = from.result <= uint32_t(ANTUMBRA_LIGHT_RESULT_SKIPPED) ? from.result : uint32_t(ANTUMBRA_LIGHT_RESULT_NONE);
            to.pass_count = from.pass_count;
            to.draw_calls = from.draw_calls;
            to.evictions = from.evictions;
            to.cache_bytes = from.cache_bytes;
            to.gpu_ms = from.gpu_ms;
        }
    if (st != ANTUMBRA_OK) {
        const std::string why = t.plugin_error.empty() ? antumbra_status_name(st) : t.plugin_error;
        return fail(ctx, st, std::string("technique '") + api.name + "': " + why);
    }
    return ANTUMBRA_OK;
}

antumbra_status render_lights(antumbra_technique& t, antumbra_scene* scene, const antumbra_light* lights,
                              uint32_t count, const antumbra_frame_desc* frame, const antumbra_light_outputs* outputs,
                              antumbra_stats* stats, antumbra_light_stats* light_stats) {
    antumbra_context& ctx = *t.context;
    const antumbra_plugin_api& api = t.plugin->api;
    if (!scene) return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "scene is NULL");
    if (scene->context != &ctx) {
        const std::string message = std::string(kFn) + ": the scene belongs to another antumbra context than the technique";
        scene->context->fail(ANTUMBRA_ERROR_INVALID_STATE, message);
        return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE, message);
    }
    if (!lights) return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "lights is NULL");
    if (count == 0) return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "light_count is 0");
    if (count > ANTUMBRA_MAX_BATCH_LIGHTS)
        return fail(ctx, ANTUMBRA_ERROR_OUT_OF_RANGE, "light_count " + std::to_string(count) + " is above " +
                                                          std::to_string(ANTUMBRA_MAX_BATCH_LIGHTS) +
                                                          " (ANTUMBRA_MAX_BATCH_LIGHTS)");
    if (light_stats)
        for (uint32_t i = 0; i < count; ++i)
            if (antumbra_status st = check_struct_size(ctx, std::string(kFn) + ": light_stats[" + std::to_string(i) + "]",
                                                       light_stats[i].struct_size, sizeof(antumbra_light_stats)))
                return st;
    if (stats) {
        if (antumbra_status st = check_struct_size(ctx, std::string(kFn) + ": stats", stats->struct_size, sizeof(antumbra_stats)))
            return st;
        if (stats->flags & ~uint32_t(ANTUMBRA_STATS_GPU_TIME | ANTUMBRA_STATS_SAMPLES))
            return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "unknown bits in stats->flags");
    }
    std::vector<const Light*> light_data(count);
    std::map<uint32_t, uint32_t> index_of;
    for (uint32_t i = 0; i < count; ++i) {
        const std::string field = "lights[" + std::to_string(i) + "]";
        if (auto [at, fresh] = index_of.emplace(lights[i].id, i); !fresh)
            return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT,
                        field + " repeats lights[" + std::to_string(at->second) + "] (light " +
                            std::to_string(lights[i].id) + "); each light may appear once");
        if (lights[i].id == 0) {  // "no light": ambient-occlusion techniques only
            if (!(api.light_types & ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_NONE)))
                return fail(ctx, ANTUMBRA_ERROR_INVALID_HANDLE,
                            field + ": technique '" + api.name + "' needs a light (light.id is 0)");
            continue;
        }
        auto it = scene->lights.find(lights[i].id);
        if (it == scene->lights.end())
            return fail(ctx, ANTUMBRA_ERROR_INVALID_HANDLE,
                        field + " (light " + std::to_string(lights[i].id) + ") is not in this scene");
        if (!(api.light_types & ANTUMBRA_LIGHT_BIT(it->second.desc.type)))
            return fail(ctx, ANTUMBRA_ERROR_UNSUPPORTED, "technique '" + std::string(api.name) +
                                                             "' does not handle light type '" +
                                                             light_type_name(it->second.desc.type) + "' of " + field);
        light_data[i] = &it->second;
    }
    if (antumbra_status st = require_own_gl(ctx, kFn)) return st;
    if (!frame) return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT, "frame is NULL");
    if (antumbra_status st = check_struct_size(ctx, std::string(kFn) + ": frame", frame->struct_size, sizeof(antumbra_frame_desc)))
        return st;
    if (frame->output_texture != 0)
        return fail(ctx, ANTUMBRA_ERROR_INVALID_ARGUMENT,
                    "frame->output_texture must be 0: the masks go to `outputs`, one per light");

    LayerViews views(ctx.gl);
    std::vector<GLuint> output_names;
    if (antumbra_status st = resolve_outputs(ctx, outputs, count, *frame, views, output_names)) return st;
    antumbra_frame_desc checked = *frame;
    checked.output_texture = output_names[0];
    if (antumbra_status st = validate_frame(ctx, api, &checked, kFn)) return st;

    if (light_stats)
        for (uint32_t i = 0; i < count; ++i) {
            const uint32_t size = light_stats[i].struct_size;
            light_stats[i] = antumbra_light_stats{};
            light_stats[i].struct_size = size;
            light_stats[i].light_id = lights[i].id;
        }
    if (stats) {
        antumbra_stats fresh{};
        fresh.struct_size = stats->struct_size;
        fresh.flags = stats->flags;
        fresh.cached = 1;
        *stats = fresh;
    }

    if (antumbra_status st = ensure_instance(t, kFn)) return st;
    LightBatchExtension ext;
    if (api.get_extension) {
        ext.table = static_cast<const antumbra_ext_light_batch*>(api.get_extension(t.instance, ANTUMBRA_EXT_LIGHT_BATCH));
        ext.instance = t.instance;
    }
    // The extension takes lights only; a batch of "no light" (AO) goes through the loop.
    const bool all_lights = std::find(light_data.begin(), light_data.end(), nullptr) == light_data.end();
    if (!ext.table || !ext.table->render_lights || !all_lights)
        return render_each(t, *scene, lights, count, checked, output_names, stats, light_stats);
    for (const Light* l : light_data) check_stencil_budget(t, *scene, l, checked, kFn);
    checked.output_texture = 0;  // the plugin writes output_textures[i]
    return render_batch(t, *scene, ext, light_data, checked, output_names, stats, light_stats);
}

}  // namespace

}  // namespace antumbra::core

extern "C" {

ANTUMBRA_API antumbra_status antumbra_technique_render_lights(antumbra_technique* technique, antumbra_scene* scene,
                                                              const antumbra_light* lights, uint32_t light_count,
                                                              const antumbra_frame_desc* frame,
                                                              const antumbra_light_outputs* outputs,
                                                              antumbra_stats* stats, antumbra_light_stats* light_stats) {
    if (!technique) return antumbra::core::null_object(antumbra::core::kFn, "technique");
    return antumbra::core::guarded(*technique->context, antumbra::core::kFn, [&] {
        return antumbra::core::render_lights(*technique, scene, lights, light_count, frame, outputs, stats, light_stats);
    });
}

}  // extern "C"
