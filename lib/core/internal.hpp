// The library's own view of the objects behind the opaque handles of antumbra.h.
#pragma once

#include <antumbra/antumbra.h>
#include <antumbra/plugin.h>
#include <glad/gl.h>

#include "gl/objects.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace antumbra::core {
class VisibleDepth;  // depth_bounds.hpp
}

struct antumbra_plugin {
    antumbra_context* context = nullptr;
    void* library = nullptr;          // dlopen handle
    std::string path;                 // canonical path it was loaded from
    antumbra_plugin_api api{};
};

struct antumbra_context {
    GladGLContext gl{};
    uint32_t flags = 0;
    antumbra_get_proc_address_fn get_proc_address = nullptr;
    void* get_proc_address_user = nullptr;
    antumbra_log_fn log_fn = nullptr;
    void* log_user = nullptr;
    std::string error;
    bool quiet_failures = false;  // set while a scan loads files it may skip (it logs those itself)
    std::vector<std::unique_ptr<antumbra_plugin>> plugins;
    std::vector<antumbra_technique*> techniques;
    std::vector<antumbra_scene*> scenes;
    std::vector<struct antumbra_planner*> planners;
    // A buffer made on the GL context this context was created on, labelled with this
    // context's address: a [gl] call proves the current GL context is that one (or shares
    // its objects) by finding it (see require_own_gl).
    GLuint gl_sentinel = 0;
    std::string gl_sentinel_label;

    // Records the message of a failing call (and logs it) and returns the status.
    antumbra_status fail(antumbra_status status, const std::string& message);
    void log(antumbra_log_level level, const std::string& message) const;
};

namespace antumbra::core {

// What a registered mesh keeps: CPU copies (for topology and for plugins that need them),
// the GL buffers, and the plugin-facing description that points at both.
struct Mesh {
    std::string label;
    std::vector<float> positions;       // xyz
    std::vector<uint32_t> indices;      // triangle list
    std::vector<uint32_t> edges;        // 4 per edge
    std::vector<uint32_t> edge_faces;   // face references
    gl::Buffer position_buffer, index_buffer, edge_buffer, edge_face_buffer;
    antumbra_mesh_data data{};
    uint32_t users = 0;                 // instances referring to it
    uint64_t gpu_bytes = 0;
    uint32_t caster_layers = 0;         // estimate_caster_layers, computed when first needed
    bool caster_layers_known = false;   // reset whenever the positions change
};

struct Instance {
    antumbra_instance_data data{};
    uint32_t mesh_id = 0;
    bool hidden = false;
};

struct Light {
    antumbra_light_desc desc{};         // validated and normalized
    uint32_t id = 0;
    uint64_t generation = 1;            // changes whenever the light is updated
};

}  // namespace antumbra::core

struct antumbra_scene {
    antumbra_context* context = nullptr;
    uint64_t uid = 0;
    uint64_t geometry_generation = 1;
    // Changes only when a mesh is created, destroyed or deformed (not when an instance
    // moves): the per-light views of light_culling.cpp hash it with the instances they keep.
    uint64_t mesh_generation = 1;
    std::map<uint32_t, std::unique_ptr<antumbra::core::Mesh>> meshes;
    std::map<uint32_t, antumbra::core::Instance> instances;
    std::map<uint32_t, antumbra::core::Light> lights;

    // The plugin-facing arrays, rebuilt when geometry changed since the last build.
    uint64_t built_generation = 0;
    std::vector<antumbra_mesh_data> mesh_array;
    std::vector<antumbra_instance_data> instance_array;
    antumbra_scene_data data{};

    const antumbra_scene_data& plugin_view();
};

struct antumbra_technique {
    antumbra_context* context = nullptr;
    antumbra_plugin* plugin = nullptr;
    void* instance = nullptr;
    antumbra_host host{};
    std::vector<double> params;        // by parameter index
    std::vector<uint32_t> param_ids;   // params[i] is parameter param_ids[i]
    bool recreate_pending = false;
    std::string plugin_error;          // set through antumbra_host::set_error
    uint64_t stencil_warning_key = 0;  // the last stencil-budget warning logged (0: none)
    // antumbra_technique_invalidate: counters added to the generation of the lights the
    // plugin sees (plugin_light_for), for every light and per light id.
    uint64_t invalidated_all = 0;
    std::map<uint32_t, uint64_t> invalidated_lights;
    uint64_t cache_budget_bytes = 0;   // antumbra_technique_set_cache_budget (0 = unlimited)
    antumbra_culling culling = ANTUMBRA_CULLING_REACH;
    // Set by the planner around one render: a skip the library's own (frustum) culling
    // cannot see (a light hidden behind every visible surface by the depth buffer's bounds),
    // handled as `culling` handles any skip.
    antumbra_skip_reason forced_skip = ANTUMBRA_SKIP_NONE;
    // Set by the planner around one render with ANTUMBRA_PLAN_DEPTH_BOUNDS: where the camera
    // may see a surface, so the render path's culling marks receivers it hides (cull_light).
    const antumbra::core::VisibleDepth* visible_depth = nullptr;
    uint64_t gpu_memory_bytes = 0;     // as the plugin last reported (for calls it is not asked)
};

namespace antumbra::core {

// Checks a caller's struct_size against the sizes this library knows for a struct.
inline bool struct_size_ok(uint32_t size, size_t first_published, size_t current) {
    return size >= first_published && size <= current;
}

// Refuses a struct_size this library does not know, with the message
// "<field>->struct_size is N, expected M"; ANTUMBRA_OK when it is one it knows.
inline antumbra_status check_struct_size(antumbra_context& ctx, const std::string& field, uint32_t size,
                                         size_t current) {
    if (struct_size_ok(size, current, current)) return ANTUMBRA_OK;
    return ctx.fail(ANTUMBRA_ERROR_STRUCT_SIZE, field + "->struct_size is " + std::to_string(size) + ", expected " +
                                                    std::to_string(current));
}

// An all-zero model matrix means identity (the ABI's zero-is-default rule).
inline bool is_zero_matrix(const double m[16]) {
    for (int i = 0; i < 16; ++i)
        if (m[i] != 0.0) return false;
    return true;
}

inline bool all_finite(const double* v, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

// Whether a column-major 4x4 matrix is singular, judged scale-free: each column is scaled
// to unit length before the determinant is taken (of the 3x3 linear part for an affine
// matrix, whose translation cannot make it singular), so uniformly tiny or huge scales are
// invertible and only (nearly) dependent columns are refused.
bool is_singular(const double m[16]);

// Normalizes a finite vector without overflow or underflow (scaled by its largest
// component first); false for the zero vector.
bool normalize3(const double in[3], double out[3]);

// The largest world coordinate magnitude the library accepts (antumbra.h states it).
constexpr double kMaxWorldCoordinate = ANTUMBRA_MAX_WORLD_COORDINATE;

// The name of a light type ("point"), or "unknown" for a value outside the enum.
const char* light_type_name(uint32_t type);

// Records the message of a call whose first argument (the object that would hold it) was
// NULL; antumbra_get_error_message(NULL) returns it. Returns INVALID_ARGUMENT.
antumbra_status null_object(const char* function, const char* argument);

// Fails with INVALID_STATE unless the GL context current on this thread is the one `ctx`
// was created on or shares its objects; UNSUPPORTED when no GL context is current.
// With function == NULL it only answers, recording no message.
antumbra_status require_own_gl(antumbra_context& ctx, const char* function);
// The labelled buffer require_own_gl looks for, made at context creation, deleted at
// destruction (only when the right GL context is current).
void create_gl_sentinel(antumbra_context& ctx);
void delete_gl_sentinel(antumbra_context& ctx);

// Runs an ABI function's body, turning an exception (std::bad_alloc above all) into a status
// and a message instead of letting it cross the C boundary.
template <typename Body>
antumbra_status guarded(antumbra_context& ctx, const char* function, Body&& body) noexcept {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_MEMORY, std::string(function) + ": out of memory");
    } catch (const std::length_error&) {
        return ctx.fail(ANTUMBRA_ERROR_OUT_OF_MEMORY, std::string(function) + ": out of memory (size too large)");
    } catch (const std::exception& e) {
        return ctx.fail(ANTUMBRA_ERROR_INVALID_STATE, std::string(function) + ": internal error: " + e.what());
    }
}

// Checks a frame against the technique's declared needs and the host's GL objects.
antumbra_status validate_frame(antumbra_context& ctx, const antumbra_plugin_api& api,
                               const antumbra_frame_desc* frame, const char* function);

// Checks the table a plugin returned at negotiation; returns an empty string when sound.
std::string validate_plugin_api(const antumbra_plugin_api& api, uint32_t min_version,
                                uint32_t max_version);

// dlcloses a plugin's library (after every technique made from it is destroyed).
void unload_plugin(antumbra_plugin* plugin);

// Derives edge adjacency with multiplicities and the topology flags of `mesh`.
void build_topology(Mesh& mesh);

// The stencil budget of counting techniques (stencil_budget.cpp): the caster layers a ray
// may cross in a mesh (before halving for closed meshes), the counting bits of a stencil mask, and the warning logged when
// the granted bits are too few for the scene (once per change of estimate and bits).
uint32_t estimate_caster_layers(const Mesh& mesh);
uint32_t counting_bits(uint32_t stencil_mask);
void check_stencil_budget(antumbra_technique& technique, const antumbra_scene& scene,
                          const Light* light, const antumbra_frame_desc& frame,
                          const char* function);

// One prepare or render of one light, validated as the ABI says; `function` names the
// entry point in messages (technique.cpp).
antumbra_status run_call(antumbra_technique* technique, antumbra_scene* scene, antumbra_light light,
                         const antumbra_frame_desc* frame, antumbra_stats* stats, bool render,
                         const char* function);
// Re-creates the plugin instance when a NEEDS_RECREATE parameter changed since.
antumbra_status ensure_instance(antumbra_technique& technique, const char* function);
// The frozen view of a light as this technique's plugin sees it (invalidations included).
antumbra_plugin_light plugin_light_for(const antumbra_technique& technique, const Light& light);
// Hands the stored cache budget to a freshly (re-)created instance (light_cache.cpp).
antumbra_status replay_cache_budget(antumbra_technique& technique, const char* function);

}  // namespace antumbra::core
