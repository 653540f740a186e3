#include "shadow/map_technique.hpp"

namespace antumbra::shadow {

antumbra_status MapTechnique::render(const antumbra_call& call) {
    if (antumbra_status st = update_map(call)) return st;
    if (antumbra_status st = bind_output(*call.frame, false)) return st;
    profiler().begin_pass("resolve");
    std::string error;
    const bool ok = resolve(call, error);
    profiler().count_draw(1);
    profiler().end_pass();
    if (!ok) return fail(ANTUMBRA_ERROR_GL, error);
    return ANTUMBRA_OK;
}

}  // namespace antumbra::shadow
