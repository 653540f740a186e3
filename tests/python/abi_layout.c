/*
 * antumbra-abi-layout: prints, as JSON, the size and alignment of every public struct of
 * antumbra.h with the offset and size of each field, and the value of every constant the
 * Python binding declares, as this C compiler lays them out. The binding's layout test
 * compares its ctypes declarations with this, so a field of the wrong type, a missing
 * field or a wrong constant fails a test instead of corrupting memory at run time.
 * C99, and only the public header.
 */
#include <antumbra/antumbra.h>
#include <antumbra/planner.h>

#include <stddef.h>
#include <stdio.h>

static int first_struct = 1;
static int first_field = 1;

#define ALIGNOF(type) offsetof(struct { char c; type t; }, t)

static void begin_struct(const char* name, size_t size, size_t align) {
    printf("%s\n    \"%s\": {\"size\": %lu, \"align\": %lu, \"fields\": [", first_struct ? "" : ",", name,
           (unsigned long)size, (unsigned long)align);
    first_struct = 0;
    first_field = 1;
}

static void field(const char* name, size_t offset, size_t size) {
    printf("%s\n        {\"name\": \"%s\", \"offset\": %lu, \"size\": %lu}", first_field ? "" : ",", name,
           (unsigned long)offset, (unsigned long)size);
    first_field = 0;
}

static void end_struct(void) { printf("\n    ]}"); }

#define STRUCT(type) begin_struct(#type, sizeof(type), ALIGNOF(type))
#define FIELD(type, member) field(#member, offsetof(type, member), sizeof(((type*)0)->member))

static int first_constant = 1;
static void constant(const char* name, unsigned long value) {
    printf("%s\n    \"%s\": %lu", first_constant ? "" : ",", name, value);
    first_constant = 0;
}
#define CONSTANT(name) constant(#name, (unsigned long)(name))

int main(void) {
    printf("{\n  \"structs\": {");

    STRUCT(antumbra_context_desc);
    FIELD(antumbra_context_desc, struct_size);
    FIELD(antumbra_context_desc, flags);
    FIELD(antumbra_context_desc, get_proc_address);
    FIELD(antumbra_context_desc, get_proc_address_user);
    FIELD(antumbra_context_desc, log);
    FIELD(antumbra_context_desc, log_user);
    end_struct();

    STRUCT(antumbra_technique_info);
    FIELD(antumbra_technique_info, struct_size);
    FIELD(antumbra_technique_info, interface_version);
    FIELD(antumbra_technique_info, name);
    FIELD(antumbra_technique_info, description);
    FIELD(antumbra_technique_info, version);
    FIELD(antumbra_technique_info, path);
    FIELD(antumbra_technique_info, light_types);
    FIELD(antumbra_technique_info, output);
    FIELD(antumbra_technique_info, flags);
    FIELD(antumbra_technique_info, param_count);
    end_struct();

    STRUCT(antumbra_param_info);
    FIELD(antumbra_param_info, struct_size);
    FIELD(antumbra_param_info, id);
    FIELD(antumbra_param_info, name);
    FIELD(antumbra_param_info, description);
    FIELD(antumbra_param_info, type);
    FIELD(antumbra_param_info, flags);
    FIELD(antumbra_param_info, min_value);
    FIELD(antumbra_param_info, max_value);
    FIELD(antumbra_param_info, default_value);
    FIELD(antumbra_param_info, enum_count);
    FIELD(antumbra_param_info, enum_labels);
    FIELD(antumbra_param_info, sweep_count);
    FIELD(antumbra_param_info, sweep_values);
    end_struct();

    STRUCT(antumbra_mesh);
    FIELD(antumbra_mesh, id);
    end_struct();
    STRUCT(antumbra_instance);
    FIELD(antumbra_instance, id);
    end_struct();
    STRUCT(antumbra_light);
    FIELD(antumbra_light, id);
    end_struct();

    STRUCT(antumbra_mesh_desc);
    FIELD(antumbra_mesh_desc, struct_size);
    FIELD(antumbra_mesh_desc, vertex_count);
    FIELD(antumbra_mesh_desc, index_count);
    FIELD(antumbra_mesh_desc, positions);
    FIELD(antumbra_mesh_desc, position_stride);
    FIELD(antumbra_mesh_desc, indices);
    FIELD(antumbra_mesh_desc, gl_position_buffer);
    FIELD(antumbra_mesh_desc, gl_position_stride);
    FIELD(antumbra_mesh_desc, gl_position_offset);
    FIELD(antumbra_mesh_desc, gl_index_buffer);
    FIELD(antumbra_mesh_desc, gl_index_type);
    FIELD(antumbra_mesh_desc, gl_index_offset);
    FIELD(antumbra_mesh_desc, label);
    end_struct();
    STRUCT(antumbra_mesh_positions_desc);
    FIELD(antumbra_mesh_positions_desc, struct_size);
    FIELD(antumbra_mesh_positions_desc, vertex_count);
    FIELD(antumbra_mesh_positions_desc, positions);
    FIELD(antumbra_mesh_positions_desc, position_stride);
    FIELD(antumbra_mesh_positions_desc, gl_position_buffer);
    FIELD(antumbra_mesh_positions_desc, gl_position_stride);
    FIELD(antumbra_mesh_positions_desc, reserved);
    FIELD(antumbra_mesh_positions_desc, gl_position_offset);
    end_struct();

    STRUCT(antumbra_mesh_info);
    FIELD(antumbra_mesh_info, struct_size);
    FIELD(antumbra_mesh_info, flags);
    FIELD(antumbra_mesh_info, vertex_count);
    FIELD(antumbra_mesh_info, triangle_count);
    FIELD(antumbra_mesh_info, edge_count);
    FIELD(antumbra_mesh_info, boundary_edge_count);
    FIELD(antumbra_mesh_info, nonmanifold_edge_count);
    FIELD(antumbra_mesh_info, degenerate_triangle_count);
    FIELD(antumbra_mesh_info, bounds_min);
    FIELD(antumbra_mesh_info, bounds_max);
    FIELD(antumbra_mesh_info, gpu_memory_bytes);
    end_struct();

    STRUCT(antumbra_instance_desc);
    FIELD(antumbra_instance_desc, struct_size);
    FIELD(antumbra_instance_desc, flags);
    FIELD(antumbra_instance_desc, mesh);
    FIELD(antumbra_instance_desc, model);
    end_struct();

    STRUCT(antumbra_light_desc);
    FIELD(antumbra_light_desc, struct_size);
    FIELD(antumbra_light_desc, type);
    FIELD(antumbra_light_desc, flags);
    FIELD(antumbra_light_desc, reserved);
    FIELD(antumbra_light_desc, position);
    FIELD(antumbra_light_desc, direction);
    FIELD(antumbra_light_desc, up);
    FIELD(antumbra_light_desc, range);
    FIELD(antumbra_light_desc, spot_angle);
    FIELD(antumbra_light_desc, size);
    end_struct();

    STRUCT(antumbra_gl_image);
    FIELD(antumbra_gl_image, name);
    FIELD(antumbra_gl_image, target);
    end_struct();

    STRUCT(antumbra_frame_desc);
    FIELD(antumbra_frame_desc, struct_size);
    FIELD(antumbra_frame_desc, depth_range);
    FIELD(antumbra_frame_desc, view);
    FIELD(antumbra_frame_desc, projection);
    FIELD(antumbra_frame_desc, viewport);
    FIELD(antumbra_frame_desc, depth_texture);
    FIELD(antumbra_frame_desc, normal_texture);
    FIELD(antumbra_frame_desc, normal_encoding);
    FIELD(antumbra_frame_desc, stencil_mask);
    FIELD(antumbra_frame_desc, depth_stencil);
    FIELD(antumbra_frame_desc, output_texture);
    end_struct();

    STRUCT(antumbra_pass_stats);
    FIELD(antumbra_pass_stats, name);
    FIELD(antumbra_pass_stats, gpu_ms);
    FIELD(antumbra_pass_stats, samples_passed);
    FIELD(antumbra_pass_stats, draw_calls);
    FIELD(antumbra_pass_stats, primitives);
    end_struct();

    STRUCT(antumbra_stats);
    FIELD(antumbra_stats, struct_size);
    FIELD(antumbra_stats, flags);
    FIELD(antumbra_stats, pass_count);
    FIELD(antumbra_stats, draw_calls);
    FIELD(antumbra_stats, samples_passed);
    FIELD(antumbra_stats, gpu_memory_bytes);
    FIELD(antumbra_stats, gpu_ms);
    FIELD(antumbra_stats, cached);
    FIELD(antumbra_stats, skipped);
    FIELD(antumbra_stats, passes);
    end_struct();

    STRUCT(antumbra_light_outputs);
    FIELD(antumbra_light_outputs, struct_size);
    FIELD(antumbra_light_outputs, kind);
    FIELD(antumbra_light_outputs, textures);
    FIELD(antumbra_light_outputs, array_texture);
    FIELD(antumbra_light_outputs, first_layer);
    end_struct();

    STRUCT(antumbra_light_stats);
    FIELD(antumbra_light_stats, struct_size);
    FIELD(antumbra_light_stats, light_id);
    FIELD(antumbra_light_stats, result);
    FIELD(antumbra_light_stats, pass_count);
    FIELD(antumbra_light_stats, draw_calls);
    FIELD(antumbra_light_stats, evictions);
    FIELD(antumbra_light_stats, cache_bytes);
    FIELD(antumbra_light_stats, gpu_ms);
    end_struct();

    STRUCT(antumbra_cache_info);
    FIELD(antumbra_cache_info, struct_size);
    FIELD(antumbra_cache_info, per_light);
    FIELD(antumbra_cache_info, entries);
    FIELD(antumbra_cache_info, reserved);
    FIELD(antumbra_cache_info, bytes);
    FIELD(antumbra_cache_info, budget_bytes);
    FIELD(antumbra_cache_info, hits);
    FIELD(antumbra_cache_info, misses);
    FIELD(antumbra_cache_info, evictions);
    end_struct();

    STRUCT(antumbra_planner_desc);
    FIELD(antumbra_planner_desc, struct_size);
    FIELD(antumbra_planner_desc, reserved);
    FIELD(antumbra_planner_desc, calibration_path);
    end_struct();

    STRUCT(antumbra_plan_policy);
    FIELD(antumbra_plan_policy, struct_size);
    FIELD(antumbra_plan_policy, kind);
    FIELD(antumbra_plan_policy, flags);
    FIELD(antumbra_plan_policy, reserved);
    FIELD(antumbra_plan_policy, max_misclassified);
    FIELD(antumbra_plan_policy, max_mae);
    FIELD(antumbra_plan_policy, budget_ms);
    end_struct();

    STRUCT(antumbra_plan_entry);
    FIELD(antumbra_plan_entry, struct_size);
    FIELD(antumbra_plan_entry, action);
    FIELD(antumbra_plan_entry, light);
    FIELD(antumbra_plan_entry, skip_reason);
    FIELD(antumbra_plan_entry, plugin);
    FIELD(antumbra_plan_entry, hard_by_penumbra);
    FIELD(antumbra_plan_entry, param_count);
    FIELD(antumbra_plan_entry, param_ids);
    FIELD(antumbra_plan_entry, param_values);
    FIELD(antumbra_plan_entry, predicted_ms);
    FIELD(antumbra_plan_entry, predicted_error);
    FIELD(antumbra_plan_entry, penumbra_pixels);
    FIELD(antumbra_plan_entry, executed);
    FIELD(antumbra_plan_entry, cached);
    FIELD(antumbra_plan_entry, pass_count);
    FIELD(antumbra_plan_entry, reserved);
    FIELD(antumbra_plan_entry, gpu_ms);
    end_struct();

    printf("\n  },\n  \"constants\": {");
    CONSTANT(ANTUMBRA_OK);
    CONSTANT(ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CONSTANT(ANTUMBRA_ERROR_STRUCT_SIZE);
    CONSTANT(ANTUMBRA_ERROR_OUT_OF_RANGE);
    CONSTANT(ANTUMBRA_ERROR_INVALID_HANDLE);
    CONSTANT(ANTUMBRA_ERROR_NOT_FOUND);
    CONSTANT(ANTUMBRA_ERROR_LOAD_FAILED);
    CONSTANT(ANTUMBRA_ERROR_INCOMPATIBLE);
    CONSTANT(ANTUMBRA_ERROR_UNSUPPORTED);
    CONSTANT(ANTUMBRA_ERROR_MISSING_TARGET);
    CONSTANT(ANTUMBRA_ERROR_GL);
    CONSTANT(ANTUMBRA_ERROR_OUT_OF_MEMORY);
    CONSTANT(ANTUMBRA_ERROR_PLUGIN);
    CONSTANT(ANTUMBRA_ERROR_INVALID_STATE);
    CONSTANT(ANTUMBRA_LIGHT_NONE);
    CONSTANT(ANTUMBRA_LIGHT_DIRECTIONAL);
    CONSTANT(ANTUMBRA_LIGHT_SPOT);
    CONSTANT(ANTUMBRA_LIGHT_POINT);
    CONSTANT(ANTUMBRA_LIGHT_AREA_RECT);
    CONSTANT(ANTUMBRA_LIGHT_AREA_DISC);
    CONSTANT(ANTUMBRA_LIGHT_AREA_SPHERE);
    CONSTANT(ANTUMBRA_LIGHT_TYPE_COUNT);
    CONSTANT(ANTUMBRA_OUTPUT_VISIBILITY);
    CONSTANT(ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION);
    CONSTANT(ANTUMBRA_TECHNIQUE_EXACT);
    CONSTANT(ANTUMBRA_TECHNIQUE_NEEDS_STENCIL);
    CONSTANT(ANTUMBRA_TECHNIQUE_NEEDS_NORMALS);
    CONSTANT(ANTUMBRA_TECHNIQUE_USES_NORMALS);
    CONSTANT(ANTUMBRA_TECHNIQUE_FRACTIONAL);
    CONSTANT(ANTUMBRA_PARAM_BOOL);
    CONSTANT(ANTUMBRA_PARAM_INT);
    CONSTANT(ANTUMBRA_PARAM_FLOAT);
    CONSTANT(ANTUMBRA_PARAM_ENUM);
    CONSTANT(ANTUMBRA_PARAM_NEEDS_RECREATE);
    CONSTANT(ANTUMBRA_PARAM_SWEEP);
    CONSTANT(ANTUMBRA_PARAM_LOG_SCALE);
    CONSTANT(ANTUMBRA_PARAM_SAMPLE_COUNT);
    CONSTANT(ANTUMBRA_PARAM_DEBUG_VIEW);
    CONSTANT(ANTUMBRA_LOG_DEBUG);
    CONSTANT(ANTUMBRA_LOG_INFO);
    CONSTANT(ANTUMBRA_LOG_WARNING);
    CONSTANT(ANTUMBRA_LOG_ERROR);
    CONSTANT(ANTUMBRA_CONTEXT_CAPTURE_GL_DEBUG);
    CONSTANT(ANTUMBRA_MESH_CLOSED);
    CONSTANT(ANTUMBRA_MESH_HAS_BOUNDARY);
    CONSTANT(ANTUMBRA_MESH_NON_MANIFOLD);
    CONSTANT(ANTUMBRA_MESH_INCONSISTENT_WINDING);
    CONSTANT(ANTUMBRA_MESH_HAS_DEGENERATE);
    CONSTANT(ANTUMBRA_INSTANCE_NO_CAST);
    CONSTANT(ANTUMBRA_INSTANCE_NO_RECEIVE);
    CONSTANT(ANTUMBRA_INSTANCE_HIDDEN);
    CONSTANT(ANTUMBRA_LIGHT_NO_SHADOWS);
    CONSTANT(ANTUMBRA_GL_TEXTURE_2D);
    CONSTANT(ANTUMBRA_GL_RENDERBUFFER);
    CONSTANT(ANTUMBRA_DEPTH_NEGATIVE_ONE_TO_ONE);
    CONSTANT(ANTUMBRA_DEPTH_ZERO_TO_ONE);
    CONSTANT(ANTUMBRA_NORMALS_SIGNED);
    CONSTANT(ANTUMBRA_NORMALS_UNSIGNED);
    CONSTANT(ANTUMBRA_MAX_PASSES);
    CONSTANT(ANTUMBRA_STATS_GPU_TIME);
    CONSTANT(ANTUMBRA_STATS_SAMPLES);
    CONSTANT(ANTUMBRA_MAX_BATCH_LIGHTS);
    CONSTANT(ANTUMBRA_LIGHT_OUTPUTS_TEXTURES);
    CONSTANT(ANTUMBRA_LIGHT_OUTPUTS_TEXTURE_ARRAY);
    CONSTANT(ANTUMBRA_LIGHT_RESULT_NONE);
    CONSTANT(ANTUMBRA_LIGHT_RESULT_RAN);
    CONSTANT(ANTUMBRA_LIGHT_RESULT_CACHED);
    CONSTANT(ANTUMBRA_LIGHT_RESULT_SKIPPED);
    CONSTANT(ANTUMBRA_SKIP_NONE);
    CONSTANT(ANTUMBRA_SKIP_NO_SHADOWS);
    CONSTANT(ANTUMBRA_SKIP_OUT_OF_VIEW);
    CONSTANT(ANTUMBRA_SKIP_NO_CASTER);
    CONSTANT(ANTUMBRA_CULLING_REACH);
    CONSTANT(ANTUMBRA_CULLING_WRITE_ONE);
    CONSTANT(ANTUMBRA_CULLING_WRITE_NOTHING);
    CONSTANT(ANTUMBRA_CULLING_OFF);
    CONSTANT(ANTUMBRA_POLICY_EXACT);
    CONSTANT(ANTUMBRA_POLICY_MAX_ERROR);
    CONSTANT(ANTUMBRA_POLICY_BUDGET_MS);
    CONSTANT(ANTUMBRA_PLAN_AMBIENT_OCCLUSION);
    CONSTANT(ANTUMBRA_PLAN_NO_CULLING);
    CONSTANT(ANTUMBRA_PLAN_NO_REUSE);
    CONSTANT(ANTUMBRA_PLAN_KEEP_OUTPUTS);
    CONSTANT(ANTUMBRA_PLAN_RELATIVE_TARGETS);
    CONSTANT(ANTUMBRA_PLAN_SKIP);
    CONSTANT(ANTUMBRA_PLAN_RUN);
    CONSTANT(ANTUMBRA_PLAN_REUSE);
    CONSTANT(ANTUMBRA_PLAN_MAX_PARAMS);
    CONSTANT(ANTUMBRA_VERSION_MAJOR);
    CONSTANT(ANTUMBRA_VERSION_MINOR);
    printf("\n  }\n}\n");
    return 0;
}
