// The glue a C++ host writes once: an antumbra context on its GL context, its scene
// registered with antumbra, and errors turned into exceptions carrying the library's message.
#pragma once

#include "host/scene.hpp"

#include <antumbra/antumbra.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace antumbra::host {

class AntumbraError : public std::runtime_error {
public:
    AntumbraError(antumbra_status code, const std::string& message)
        : std::runtime_error(message), status(code) {}
    antumbra_status status;
};

// Throws AntumbraError with `what` and the context's message unless status is ANTUMBRA_OK.
void check(antumbra_status status, const antumbra_context* context, const std::string& what);

// A log level above every real one: collect messages without echoing them (tests that
// provoke errors on purpose).
constexpr antumbra_log_level kLogSilent = 0x7FFFFFFE;

// An antumbra context on the GL context current on this thread; log messages at or above
// `min_level` go to stderr.
class Library {
public:
    explicit Library(uint32_t flags = 0, antumbra_log_level min_level = ANTUMBRA_LOG_WARNING);
    ~Library();
    Library(const Library&) = delete;
    Library& operator=(const Library&) = delete;

    antumbra_context* get() const { return context_; }
    // Loads every plugin of the default folder (or ANTUMBRA_PLUGIN_PATH).
    void scan_plugins(const char* folder = nullptr);
    std::vector<antumbra_plugin*> plugins() const;
    antumbra_plugin* plugin(const std::string& name) const;
    // Throws AntumbraError naming the loaded techniques when one of `names` is not loaded
    // (a host's --technique typo must not quietly measure or render nothing).
    void require_plugins(const std::vector<std::string>& names) const;
    // Every message logged so far (tests look for GL debug errors here).
    const std::vector<std::string>& log() const { return log_; }
    void clear_log() { log_.clear(); }

private:
    static void on_log(void* user, antumbra_log_level level, const char* message);
    antumbra_context* context_ = nullptr;
    antumbra_log_level min_level_;
    std::vector<std::string> log_;
};

// A host Scene registered with antumbra: one antumbra mesh per host mesh, instances and
// lights in the same order as the host's.
class RegisteredScene {
public:
    RegisteredScene(antumbra_context* context, const Scene& scene);
    ~RegisteredScene();
    RegisteredScene(const RegisteredScene&) = delete;
    RegisteredScene& operator=(const RegisteredScene&) = delete;

    antumbra_scene* get() const { return scene_; }
    const std::vector<antumbra_light>& lights() const { return lights_; }
    const std::vector<antumbra_instance>& instances() const { return instances_; }
    const std::vector<antumbra_mesh>& meshes() const { return meshes_; }
    antumbra_light add_light(const antumbra_light_desc& desc);

private:
    antumbra_context* context_;
    antumbra_scene* scene_ = nullptr;
    std::vector<antumbra_mesh> meshes_;
    std::vector<antumbra_instance> instances_;
    std::vector<antumbra_light> lights_;
};

// The technique's name and what it declares, one line ("shadowmap: directional spot, ...").
std::string describe_plugin(const antumbra_plugin* plugin);

}  // namespace antumbra::host
