/* Compiled as C99 and C11 with -Wall -Wextra -pedantic -Werror: the public headers are C. */
#include <antumbra/antumbra.h>
#include <antumbra/plugin.h>

int antumbra_header_check_c(void);
int antumbra_header_check_c(void) {
    antumbra_frame_desc frame = {0};
    antumbra_plugin_api api = {0};
    frame.struct_size = sizeof frame;
    api.struct_size = sizeof api;
    return (int)(frame.struct_size + api.struct_size + ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_SPOT));
}

#include <antumbra/ext/shadow_map_export.h>
int antumbra_header_check_ext_c(void);
int antumbra_header_check_ext_c(void) {
    antumbra_shadow_map_export_info info = {0};
    return (int)(info.resolution + sizeof(antumbra_ext_shadow_map_export));
}

#include <antumbra/ext/light_batch.h>
#include <antumbra/ext/light_cache.h>
int antumbra_header_check_batch_c(void);
int antumbra_header_check_batch_c(void) {
    antumbra_light_outputs outputs = {0};
    antumbra_light_stats light_stats = {0};
    antumbra_cache_info cache = {0};
    antumbra_plugin_light_stats plugin_stats = {0};
    outputs.struct_size = sizeof outputs;
    return (int)(outputs.struct_size + sizeof light_stats + sizeof cache + sizeof plugin_stats +
                 sizeof(antumbra_ext_light_batch) + sizeof(antumbra_ext_light_cache) +
                 sizeof(antumbra_light_batch_call) + sizeof(antumbra_plugin_cache_info));
}

#include <antumbra/planner.h>
int antumbra_header_check_planner_c(void);
int antumbra_header_check_planner_c(void) {
    antumbra_plan_policy policy = {0};
    antumbra_plan_entry entry = {0};
    policy.struct_size = sizeof policy;
    return (int)(policy.struct_size + sizeof entry + ANTUMBRA_SKIP_NO_CASTER);
}

#include <antumbra/ext/hybrid_path.h>
int antumbra_header_check_hybrid_c(void);
int antumbra_header_check_hybrid_c(void) {
    antumbra_hybrid_path_info info = {0};
    return (int)(info.path + sizeof(antumbra_ext_hybrid_path));
}
