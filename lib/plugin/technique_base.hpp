// The base every technique plugin builds on: it loads the plugin's own GL entry points,
// wraps each prepare/render in a capture/restore of the host's GL state, binds the
// host's output texture in a framebuffer of the plugin's own, collects statistics, and
// turns C++ exceptions into status codes before they could cross the C boundary.
#pragma once

#include "gl/objects.hpp"
#include "gl/profiler.hpp"
#include "gl/state.hpp"
#include "plugin/params.hpp"

#include <antumbra/plugin.h>

#include <functional>
#include <memory>
#include <new>
#include <string>

namespace antumbra::plugin {

class Technique {
public:
    explicit Technique(const antumbra_host& host) : host_(host) {}
    virtual ~Technique() = default;
    Technique(const Technique&) = delete;
    Technique& operator=(const Technique&) = delete;

    // Loads GL through the host's get_proc_address; called once with the context current.
    antumbra_status init();

    // Parameter values live in the library and reach prepare/render in the call (read them
    // with plugin::param); this hook is for techniques that must react at once (the
    // default accepts every value).
    virtual antumbra_status set_param(uint32_t /*id*/, double /*value*/) { return ANTUMBRA_OK; }

    // One prepare or render, inside the state guard and the statistics scope. Whatever
    // throws (the technique, the guard's own allocation, a statistics hook) ends as
    // ANTUMBRA_ERROR_PLUGIN with a message, with no query left active and the host's
    // state restored.
    antumbra_status run(const antumbra_call& call, bool render) noexcept;

    // The extension `id` of this instance, or nullptr (antumbra_plugin_api.get_extension).
    virtual const void* extension(const char* /*id*/) { return nullptr; }

    const antumbra_host& host() const { return host_; }

protected:
    virtual antumbra_status prepare(const antumbra_call& call) = 0;
    virtual antumbra_status render(const antumbra_call& call) = 0;
    // GPU memory the technique holds now (reported in the statistics).
    virtual uint64_t gpu_memory() const { return 0; }
    // Texture units, image units and buffer slots the technique binds; the guard saves
    // and restores these (the defaults cover a technique using units 0..7).
    virtual gl::StateScope state_scope() const { return gl::StateScope{}; }

    const GladGLContext& gl() const { return gl_; }
    gl::PassProfiler& profiler() { return profiler_; }

    // Runs `body` as run() runs a prepare or render, for an entry point of the technique's
    // own (an extension's batch call): the host's state of `scope()` captured before and
    // restored after, the default render state set, and whatever throws (scope() included)
    // turned into ANTUMBRA_ERROR_PLUGIN ("internal error in <where>: ...") with no query
    // left active. The body begins and ends the profiler itself.
    antumbra_status guarded(const char* where, const std::function<gl::StateScope()>& scope,
                            const std::function<antumbra_status()>& body) noexcept;

    // Reports a failure to the host (the message is what antumbra_get_error_message
    // will say) and returns the status.
    antumbra_status fail(antumbra_status status, const std::string& message) const;
    void log(antumbra_log_level level, const std::string& message) const;

    // Binds a framebuffer of the plugin's own whose colour attachment 0 is the host's
    // output texture (and, when asked, whose depth-stencil attachment is the host's
    // depth-stencil image); sets viewport 0 and the scissor to the frame's viewport with
    // the scissor test on, and writes to red only. Re-attaches every call, because the host
    // may have deleted and re-made a texture under the same name.
    antumbra_status bind_output(const antumbra_plugin_frame& frame, bool with_depth_stencil);

private:
    const antumbra_host& host_;
    GladGLContext gl_{};
    gl::PassProfiler profiler_;
    gl::Framebuffer output_fbo_;
};

// Turns the exception being handled into ANTUMBRA_ERROR_PLUGIN with a message naming
// where it happened and what it said ("internal error in render: ..."), reported through
// host.set_error (and logged). Call only from inside a catch block.
antumbra_status report_current_exception(const antumbra_host& host, const char* where) noexcept;

// The C function table for technique class T (constructible from const antumbra_host&).
// No exception crosses it: each entry catches everything and reports it.
template <class T>
struct Callbacks {
    static antumbra_status create(const antumbra_host* host, void** out) noexcept {
        if (!host || !out) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
        try {
            auto t = std::make_unique<T>(*host);
            if (antumbra_status st = t->init()) return st;
            *out = static_cast<Technique*>(t.release());
            return ANTUMBRA_OK;
        } catch (...) {
            return report_current_exception(*host, "create");
        }
    }
    static void destroy(void* p) noexcept {
        try {
            delete static_cast<Technique*>(p);
        } catch (...) {
            // A destructor that throws has nobody to tell; the instance is gone either way.
        }
    }
    static antumbra_status set_param(void* p, uint32_t id, double value) noexcept {
        Technique* t = static_cast<Technique*>(p);
        try {
            return t->set_param(id, value);
        } catch (...) {
            return report_current_exception(t->host(), "set_param");
        }
    }
    static antumbra_status prepare(void* p, const antumbra_call* call) noexcept {
        return static_cast<Technique*>(p)->run(*call, false);
    }
    static antumbra_status render(void* p, const antumbra_call* call) noexcept {
        return static_cast<Technique*>(p)->run(*call, true);
    }
    static const void* get_extension(void* p, const char* id) noexcept {
        Technique* t = static_cast<Technique*>(p);
        try {
            return id ? t->extension(id) : nullptr;
        } catch (...) {
            report_current_exception(t->host(), "get_extension");
            return nullptr;
        }
    }
};

// What a plugin says about itself; make_table() turns it into the negotiated table.
struct Description {
    const char* name;
    const char* description;
    const char* version;
    uint32_t light_types;
    antumbra_output_kind output;
    uint32_t flags;
    ParamList params;
};

template <class T>
antumbra_plugin_api make_table(const Description& d) {
    antumbra_plugin_api api{};
    api.struct_size = sizeof api;
    api.interface_version = ANTUMBRA_PLUGIN_INTERFACE_CURRENT;
    api.name = d.name;
    api.description = d.description;
    api.version = d.version;
    api.light_types = d.light_types;
    api.output = d.output;
    api.flags = d.flags;
    api.param_count = d.params.count;
    api.params = d.params.params;
    api.create = &Callbacks<T>::create;
    api.destroy = &Callbacks<T>::destroy;
    api.set_param = &Callbacks<T>::set_param;
    api.prepare = &Callbacks<T>::prepare;
    api.render = &Callbacks<T>::render;
    api.get_extension = &Callbacks<T>::get_extension;
    return api;
}

}  // namespace antumbra::plugin

// Defines the plugin's one exported symbol from a Description and a technique class.
#define ANTUMBRA_PLUGIN(TechniqueClass, description_expr)                                         \
    extern "C" ANTUMBRA_PLUGIN_EXPORT antumbra_status antumbra_plugin_entry(                       \
        const antumbra_loader_info* loader, antumbra_plugin_api* api) {                            \
        static const antumbra_plugin_api table =                                                   \
            antumbra::plugin::make_table<TechniqueClass>(description_expr);                        \
        return antumbra::plugin::negotiate(loader, api, table);                                    \
    }
