// libFuzzer target: the C ABI's inputs. The bytes drive a sequence of calls with
// arbitrary descriptors: meshes (CPU arrays sized to what they claim, GL buffers with any
// offsets and counts), instances (any matrix bits), lights (any struct bytes), parameters
// (any id and value) and frames (any viewport, matrices, texture names) rendered by every
// plugin; light batches (any light lists and outputs), the planner (any calibration text,
// policy, light list and outputs), light culling, cache budgets and invalidation, and
// position updates. Every call must return a status; none may crash, leak or touch memory
// it was not given, and the GL context must hold no error afterwards.
#include "host/antumbra_bridge.hpp"
#include "host/egl_context.hpp"
#include "host/gbuffer.hpp"

#include <antumbra/ext/hybrid_path.h>
#include <antumbra/planner.h>

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using namespace antumbra::host;

struct World {
    EglContext gl{false};
    Library lib{0, kLogSilent};
    GBuffer gbuffer{gl.gl(), 16, 16};
    std::vector<antumbra_technique*> techniques;
    // Per technique, the ids its plugin declares: plugin-specific ones start at 100
    // (lib/shadow/params.hpp), beyond the arbitrary 0-40 range, so they are fuzzed by name.
    std::vector<std::vector<uint32_t>> param_ids;
    std::vector<uint32_t> outputs;  // R8 textures of the G-buffer's size, for batches and plans
    std::string calibration_path = "/tmp/fuzz_abi_calibration_" + std::to_string(getpid()) + ".json";
    World() {
        for (int i = 0; i < 4; ++i) {
            GLuint t = 0;
            gl.gl().CreateTextures(GL_TEXTURE_2D, 1, &t);
            gl.gl().TextureStorage2D(t, 1, GL_R8, 16, 16);
            outputs.push_back(t);
        }
        lib.scan_plugins();
        for (antumbra_plugin* p : lib.plugins()) {
            antumbra_technique* t = nullptr;
            if (antumbra_technique_create(lib.get(), p, &t) != ANTUMBRA_OK) continue;
            techniques.push_back(t);
            std::vector<uint32_t> ids;
            antumbra_technique_info info{};
            info.struct_size = sizeof info;
            if (antumbra_plugin_get_info(p, &info) == ANTUMBRA_OK)
                for (uint32_t i = 0; i < info.param_count; ++i) {
                    antumbra_param_info param{};
                    param.struct_size = sizeof param;
                    if (antumbra_plugin_get_param_info(p, i, &param) == ANTUMBRA_OK) ids.push_back(param.id);
                }
            param_ids.push_back(ids);
        }
    }
};
World* g_world = nullptr;

double any_double(FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: return in.ConsumeFloatingPointInRange<double>(-4.0, 4.0);
    case 1: return double(in.ConsumeIntegralInRange<int>(-2, 2));
    case 2: return in.ConsumeFloatingPoint<double>();  // any magnitude
    default: {
        uint64_t bits = in.ConsumeIntegral<uint64_t>();  // NaN, Inf, subnormals too
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return d;
    }
    }
}

void fill_doubles(FuzzedDataProvider& in, double* v, int n) {
    const bool sane = in.ConsumeBool();
    for (int i = 0; i < n; ++i) v[i] = sane ? ((i % 5 == 0) ? 1.0 : 0.0) + 0.25 * in.ConsumeFloatingPointInRange<double>(-1, 1)
                                            : any_double(in);
}

void add_mesh(FuzzedDataProvider& in, antumbra_scene* scene, std::vector<antumbra_mesh>& meshes) {
    const GladGLContext& gl = g_world->gl.gl();
    antumbra_mesh_desc d{};
    d.struct_size = in.ConsumeBool() ? sizeof d : in.ConsumeIntegral<uint32_t>();
    const uint32_t vertices = in.ConsumeIntegralInRange<uint32_t>(0, 64);
    const uint32_t stride = in.ConsumeBool() ? 0 : in.ConsumeIntegralInRange<uint32_t>(0, 40);
    const uint32_t indices = in.ConsumeIntegralInRange<uint32_t>(0, 96);
    // CPU arrays hold exactly what the descriptor claims (a host that lies about its own
    // arrays is beyond any library's checking); their contents are arbitrary.
    std::vector<float> positions(size_t(vertices) * std::max<uint32_t>(stride, 12) / 4 + 3);
    for (float& f : positions) f = float(any_double(in));
    std::vector<uint32_t> index_data(indices);
    for (uint32_t& i : index_data) i = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, vertices) : in.ConsumeIntegral<uint32_t>();
    d.vertex_count = vertices;
    d.index_count = indices;
    d.position_stride = stride;
    GLuint buffers[2] = {};
    if (in.ConsumeBool()) {
        d.positions = positions.data();
        d.indices = in.ConsumeBool() ? index_data.data() : nullptr;
    } else {
        // GL source: the library must check counts, strides and offsets against the buffers.
        gl.CreateBuffers(2, buffers);
        gl.NamedBufferStorage(buffers[0], GLsizeiptr(positions.size() * 4), positions.data(), 0);
        gl.NamedBufferStorage(buffers[1], GLsizeiptr(index_data.size() * 4 + 4), nullptr, GL_DYNAMIC_STORAGE_BIT);
        if (!index_data.empty()) gl.NamedBufferSubData(buffers[1], 0, GLsizeiptr(index_data.size() * 4), index_data.data());
        d.gl_position_buffer = in.ConsumeBool() ? buffers[0] : in.ConsumeIntegral<uint32_t>();
        d.gl_position_stride = stride;
        d.gl_position_offset = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint64_t>(0, 64) : in.ConsumeIntegral<uint64_t>();
        d.gl_index_buffer = in.ConsumeBool() ? buffers[1] : 0;
        d.gl_index_type = in.PickValueInArray<uint32_t>({0u, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT, GL_UNSIGNED_BYTE, GL_FLOAT});
        d.gl_index_offset = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint64_t>(0, 64) : in.ConsumeIntegral<uint64_t>();
    }
    // Only a GL source may claim more vertices than it has: the library checks that one.
    if (!d.positions && in.ConsumeBool()) d.vertex_count = in.ConsumeIntegral<uint32_t>();
    antumbra_mesh m{};
    if (antumbra_mesh_create(scene, &d, &m) == ANTUMBRA_OK) meshes.push_back(m);
    if (buffers[0]) gl.DeleteBuffers(2, buffers);
}

// A frame with any matrices, viewport and texture names, or the G-buffer's own targets.
antumbra_frame_desc fuzzed_frame(FuzzedDataProvider& in) {
    antumbra_frame_desc f{};
    f.struct_size = in.ConsumeBool() ? sizeof f : in.ConsumeIntegral<uint32_t>();
    fill_doubles(in, f.view, 16);
    fill_doubles(in, f.projection, 16);
    if (in.ConsumeBool()) { f.projection[11] = -1.0; f.projection[15] = 0.0; }  // perspective-like
    for (int k = 0; k < 4; ++k)
        f.viewport[k] = in.ConsumeBool() ? in.ConsumeIntegralInRange<int32_t>(0, 16) : in.ConsumeIntegral<int32_t>();
    const antumbra_frame_desc good = g_world->gbuffer.frame(Camera{});
    f.depth_texture = in.ConsumeBool() ? good.depth_texture : in.ConsumeIntegralInRange<uint32_t>(0, 64);
    f.output_texture = in.ConsumeBool() ? good.output_texture : in.ConsumeIntegralInRange<uint32_t>(0, 64);
    f.normal_texture = in.ConsumeBool() ? good.normal_texture : in.ConsumeIntegralInRange<uint32_t>(0, 64);
    f.depth_stencil = in.ConsumeBool() ? good.depth_stencil : antumbra_gl_image{in.ConsumeIntegralInRange<uint32_t>(0, 64), in.ConsumeIntegral<uint32_t>()};
    f.stencil_mask = in.ConsumeIntegral<uint32_t>();
    f.depth_range = in.ConsumeIntegralInRange<uint32_t>(0, 2);
    f.normal_encoding = in.ConsumeIntegralInRange<uint32_t>(0, 2);
    return f;
}

// Output texture names for a batch or a plan: the world's own outputs (colour-renderable,
// the G-buffer's size), the G-buffer's depth (not colour-renderable) or any name.
std::vector<uint32_t> fuzzed_outputs(FuzzedDataProvider& in, size_t count) {
    std::vector<uint32_t> names(count);
    for (uint32_t& n : names) {
        switch (in.ConsumeIntegralInRange<int>(0, 2)) {
        case 0: n = g_world->outputs[in.ConsumeIntegralInRange<size_t>(0, g_world->outputs.size() - 1)]; break;
        case 1: n = g_world->gbuffer.frame(Camera{}).depth_texture; break;
        default: n = in.ConsumeIntegralInRange<uint32_t>(0, 64); break;
        }
    }
    return names;
}

// A calibration file for the planner: any text, or a valid header with fuzzed entries.
std::string fuzzed_calibration(FuzzedDataProvider& in) {
    if (in.ConsumeBool()) return in.ConsumeRandomLengthString(2048);
    std::string text = "{\"format\": \"antumbra-calibration/1\", \"unshadowed_ms\": " +
                       std::to_string(any_double(in)) + ", \"techniques\": [";
    const int entries = in.ConsumeIntegralInRange<int>(0, 4);
    for (int i = 0; i < entries; ++i) {
        text += i ? ", {" : "{";
        text += "\"technique\": \"" + std::string(in.PickValueInArray({"none", "shadowmap", "cubemap", "volumes", "pcss",
                                                                            "arealight", "ssao", "hybrid", "x"})) + "\"";
        text += ", \"light\": \"" + std::string(in.PickValueInArray({"directional", "spot", "point", "rect", "disc",
                                                                        "sphere", "ao", "?"})) + "\"";
        for (const char* key : {"cost_ratio", "cached_ratio", "misclassified", "mae"})
            if (in.ConsumeBool()) text += std::string(", \"") + key + "\": " + std::to_string(any_double(in));
        if (in.ConsumeBool())
            text += ", \"params\": {\"" + in.ConsumeRandomLengthString(12) + "\": " + std::to_string(any_double(in)) + "}";
        text += "}";
    }
    return text + "]}";
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    g_world = new World();
    if (g_world->techniques.empty()) {
        std::fprintf(stderr, "fuzz_abi: no technique could be created (plugins not found?)\n");
        std::abort();
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzedDataProvider in(data, size);
    World& w = *g_world;
    antumbra_context* ctx = w.lib.get();
    antumbra_scene* scene = nullptr;
    if (antumbra_scene_create(ctx, &scene) != ANTUMBRA_OK) std::abort();
    std::vector<antumbra_mesh> meshes;
    std::vector<antumbra_instance> instances;
    std::vector<antumbra_light> lights;
    auto pick_id = [&](auto& list) -> uint32_t {
        if (!list.empty() && in.ConsumeBool()) return list[in.ConsumeIntegralInRange<size_t>(0, list.size() - 1)].id;
        return in.ConsumeIntegral<uint32_t>();
    };
    for (int step = 0; step < 24 && in.remaining_bytes() > 0; ++step) {
        switch (in.ConsumeIntegralInRange<int>(0, 10)) {
        case 0: add_mesh(in, scene, meshes); break;
        case 1: case 2: {
            antumbra_instance_desc d{};
            d.struct_size = sizeof d;
            d.flags = in.ConsumeBool() ? 0u : in.ConsumeIntegral<uint32_t>();
            d.mesh.id = pick_id(meshes);
            fill_doubles(in, d.model, 16);
            if (in.ConsumeBool()) std::memset(d.model, 0, sizeof d.model);
            antumbra_instance inst{};
            if (!instances.empty() && in.ConsumeBool())
                antumbra_instance_update(scene, antumbra_instance{pick_id(instances)}, &d);
            else if (antumbra_instance_create(scene, &d, &inst) == ANTUMBRA_OK)
                instances.push_back(inst);
            break;
        }
        case 3: {
            antumbra_light_desc d{};
            if (in.ConsumeBool()) {
                const std::vector<uint8_t> raw = in.ConsumeBytes<uint8_t>(sizeof d);
                // An exhausted input gives no bytes and a null data(): memcpy must not see it.
                if (!raw.empty()) std::memcpy(&d, raw.data(), raw.size());
            } else {
                d.type = in.ConsumeIntegralInRange<uint32_t>(0, ANTUMBRA_LIGHT_TYPE_COUNT);
                fill_doubles(in, d.position, 3);
                fill_doubles(in, d.direction, 3);
                fill_doubles(in, d.up, 3);
                d.range = any_double(in);
                d.spot_angle = in.ConsumeFloatingPointInRange<double>(-1.0, 2.0);
                fill_doubles(in, d.size, 2);
            }
            if (in.ConsumeBool()) d.struct_size = sizeof d;
            antumbra_light l{};
            if (antumbra_light_create(scene, &d, &l) == ANTUMBRA_OK) lights.push_back(l);
            break;
        }
        case 4: {
            const size_t k = in.ConsumeIntegralInRange<size_t>(0, w.techniques.size() - 1);
            const std::vector<uint32_t>& declared = w.param_ids[k];
            const double value = any_double(in);
            // A declared id (any plugin-specific one included), or any id at all.
            const uint32_t id = !declared.empty() && in.ConsumeBool()
                                    ? declared[in.ConsumeIntegralInRange<size_t>(0, declared.size() - 1)]
                                    : in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, 40) : in.ConsumeIntegral<uint32_t>();
            antumbra_technique_set_param(w.techniques[k], id, value);
            break;
        }
        case 5: {
            antumbra_technique* t = w.techniques[in.ConsumeIntegralInRange<size_t>(0, w.techniques.size() - 1)];
            antumbra_frame_desc f = fuzzed_frame(in);
            antumbra_stats stats{};
            stats.struct_size = sizeof stats;
            stats.flags = in.ConsumeIntegralInRange<uint32_t>(0, 4);
            const antumbra_light light{lights.empty() || in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, 2) : pick_id(lights)};
            antumbra_technique_render(t, scene, light, &f, in.ConsumeBool() ? &stats : nullptr);
            break;
        }
        case 6: {  // a light batch
            antumbra_technique* t = w.techniques[in.ConsumeIntegralInRange<size_t>(0, w.techniques.size() - 1)];
            std::vector<antumbra_light> batch(in.ConsumeIntegralInRange<size_t>(0, 6));
            for (antumbra_light& l : batch) l.id = in.ConsumeBool() ? pick_id(lights) : in.ConsumeIntegralInRange<uint32_t>(0, 2);
            antumbra_frame_desc f = fuzzed_frame(in);
            if (in.ConsumeBool()) f.output_texture = 0;
            const std::vector<uint32_t> names = fuzzed_outputs(in, batch.size());
            antumbra_light_outputs outputs{};
            outputs.struct_size = in.ConsumeBool() ? sizeof outputs : in.ConsumeIntegral<uint32_t>();
            outputs.kind = in.ConsumeIntegralInRange<uint32_t>(0, 2);
            outputs.textures = in.ConsumeBool() ? names.data() : nullptr;
            outputs.array_texture = in.ConsumeIntegralInRange<uint32_t>(0, 64);
            outputs.first_layer = in.ConsumeIntegral<uint32_t>();
            std::vector<antumbra_light_stats> per_light(batch.size());
            for (antumbra_light_stats& s : per_light) s.struct_size = in.ConsumeBool() ? sizeof s : in.ConsumeIntegral<uint32_t>();
            antumbra_stats stats{};
            stats.struct_size = sizeof stats;
            stats.flags = in.ConsumeIntegralInRange<uint32_t>(0, 4);
            const uint32_t count = in.ConsumeBool() ? uint32_t(batch.size()) : in.ConsumeIntegralInRange<uint32_t>(0, 300);
            // The library reads `count` entries of every array: give it that many.
            batch.resize(std::max<size_t>(batch.size(), count));
            std::vector<uint32_t> padded = names;
            padded.resize(batch.size());
            if (outputs.textures) outputs.textures = padded.data();
            per_light.resize(batch.size(), antumbra_light_stats{sizeof(antumbra_light_stats), 0, 0, 0, 0, 0});
            antumbra_technique_render_lights(t, scene, batch.empty() || in.ConsumeBool() ? batch.data() : nullptr, count, &f,
                                             in.ConsumeBool() ? &outputs : nullptr, in.ConsumeBool() ? &stats : nullptr,
                                             in.ConsumeBool() ? per_light.data() : nullptr);
            break;
        }
        case 7: {  // the planner: a calibration, a plan, its execution
            antumbra_planner_desc d{};
            d.struct_size = in.ConsumeBool() ? sizeof d : in.ConsumeIntegral<uint32_t>();
            d.reserved = in.ConsumeBool() ? 0u : in.ConsumeIntegral<uint32_t>();
            if (in.ConsumeBool()) {
                const std::string text = fuzzed_calibration(in);
                if (FILE* file = std::fopen(w.calibration_path.c_str(), "wb")) {
                    std::fwrite(text.data(), 1, text.size(), file);
                    std::fclose(file);
                }
                d.calibration_path = w.calibration_path.c_str();
            }
            antumbra_planner* planner = nullptr;
            if (antumbra_planner_create(ctx, &d, &planner) != ANTUMBRA_OK) break;
            antumbra_plan_policy policy{};
            policy.struct_size = in.ConsumeBool() ? sizeof policy : in.ConsumeIntegral<uint32_t>();
            policy.kind = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, 2) : in.ConsumeIntegral<uint32_t>();
            policy.flags = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, 31) : in.ConsumeIntegral<uint32_t>();
            policy.reserved = in.ConsumeBool() ? 0u : in.ConsumeIntegral<uint32_t>();
            policy.max_misclassified = in.ConsumeBool() ? 0.0 : any_double(in);
            policy.max_mae = in.ConsumeBool() ? 0.0 : any_double(in);
            policy.budget_ms = any_double(in);
            std::vector<antumbra_light> planned(in.ConsumeIntegralInRange<size_t>(0, 4));
            for (antumbra_light& l : planned) l.id = pick_id(lights);
            const antumbra_frame_desc f = fuzzed_frame(in);
            if (antumbra_plan(planner, scene, planned.data(), uint32_t(planned.size()), &f, &policy) == ANTUMBRA_OK) {
                const uint32_t entries = antumbra_plan_entry_count(planner);
                antumbra_plan_entry entry{};
                entry.struct_size = in.ConsumeBool() ? sizeof entry : in.ConsumeIntegral<uint32_t>();
                antumbra_plan_get_entry(planner, in.ConsumeIntegralInRange<uint32_t>(0, entries + 1), &entry);
                const std::vector<uint32_t> names = fuzzed_outputs(in, entries);
                const antumbra_frame_desc at = in.ConsumeBool() ? f : fuzzed_frame(in);
                antumbra_plan_execute(planner, scene, &at, names.empty() && in.ConsumeBool() ? nullptr : names.data(),
                                      in.ConsumeIntegralInRange<uint32_t>(0, 8));
            }
            (void)std::strlen(antumbra_plan_report(planner));
            antumbra_planner_destroy(planner);
            break;
        }
        case 8: {  // culling, cache budgets and invalidation
            antumbra_technique* t = w.techniques[in.ConsumeIntegralInRange<size_t>(0, w.techniques.size() - 1)];
            const antumbra_frame_desc f = fuzzed_frame(in);
            antumbra_skip_reason reason = 0;
            antumbra_light_cull(scene, antumbra_light{pick_id(lights)}, &f, in.ConsumeBool() ? &reason : nullptr);
            antumbra_technique_set_culling(t, in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, 4) : in.ConsumeIntegral<uint32_t>());
            antumbra_technique_set_cache_budget(t, in.ConsumeIntegral<uint64_t>());
            antumbra_technique_invalidate(t, scene, antumbra_light{in.ConsumeBool() ? 0u : pick_id(lights)});
            // Extensions by any id; the hybrid's path report before and after renders.
            void* instance = nullptr;
            const std::string id = in.ConsumeBool() ? std::string(ANTUMBRA_EXT_HYBRID_PATH) : in.ConsumeRandomLengthString(40);
            const void* ext = antumbra_technique_get_extension(t, id.c_str(), in.ConsumeBool() ? &instance : nullptr);
            if (ext && id == ANTUMBRA_EXT_HYBRID_PATH) {
                const auto* path = static_cast<const antumbra_ext_hybrid_path*>(ext);
                antumbra_hybrid_path_info info{};
                path->last_call(instance, in.ConsumeBool() ? &info : nullptr);
            }
            break;
        }
        case 9: {  // new positions for a mesh
            if (meshes.empty()) break;
            antumbra_mesh_positions_desc d{};
            d.struct_size = in.ConsumeBool() ? sizeof d : in.ConsumeIntegral<uint32_t>();
            d.vertex_count = in.ConsumeIntegralInRange<uint32_t>(0, 64);
            d.position_stride = in.ConsumeBool() ? 0 : in.ConsumeIntegralInRange<uint32_t>(0, 40);
            std::vector<float> positions(size_t(d.vertex_count) * std::max<uint32_t>(d.position_stride, 12) / 4 + 3);
            for (float& v : positions) v = float(any_double(in));
            GLuint buffer = 0;
            if (in.ConsumeBool()) {
                d.positions = positions.data();
            } else {
                w.gl.gl().CreateBuffers(1, &buffer);
                w.gl.gl().NamedBufferStorage(buffer, GLsizeiptr(positions.size() * 4), positions.data(), 0);
                d.gl_position_buffer = in.ConsumeBool() ? buffer : in.ConsumeIntegralInRange<uint32_t>(0, 64);
                d.gl_position_stride = d.position_stride;
                d.gl_position_offset = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint64_t>(0, 64) : in.ConsumeIntegral<uint64_t>();
            }
            d.reserved = in.ConsumeBool() ? 0u : in.ConsumeIntegral<uint32_t>();
            antumbra_mesh_update_positions(scene, antumbra_mesh{pick_id(meshes)}, &d);
            if (buffer) w.gl.gl().DeleteBuffers(1, &buffer);
            break;
        }
        default:
            if (!meshes.empty()) antumbra_mesh_destroy(scene, antumbra_mesh{pick_id(meshes)});
            if (!lights.empty()) antumbra_light_destroy(scene, antumbra_light{pick_id(lights)});
            if (!instances.empty()) antumbra_instance_destroy(scene, antumbra_instance{pick_id(instances)});
            break;
        }
    }
    antumbra_scene_destroy(scene);
    // The library's calls leave the host's context as they found it: no error raised.
    if (w.gl.gl().GetError() != GL_NO_ERROR) std::abort();
    return 0;
}
