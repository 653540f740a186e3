// Compiled as C++11 .. C++20 with -Wall -Wextra -pedantic -Werror.
#include <antumbra/antumbra.h>
#include <antumbra/plugin.h>
#include <antumbra/ext/shadow_map_export.h>
#include <antumbra/ext/light_batch.h>
#include <antumbra/ext/light_cache.h>
#include <antumbra/ext/hybrid_path.h>
#include <antumbra/planner.h>

int antumbra_header_check_cxx();
int antumbra_header_check_cxx() {
    antumbra_frame_desc frame{};
    frame.struct_size = sizeof frame;
    static_assert(sizeof(antumbra_status) == 4, "status codes are 32-bit");
    static_assert(sizeof(antumbra_light_type) == 4, "enums are 32-bit");
    static_assert(sizeof(antumbra_light_outputs_kind) == 4 && sizeof(antumbra_light_result) == 4, "enums are 32-bit");
    return static_cast<int>(frame.struct_size);
}
