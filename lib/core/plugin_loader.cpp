// Loading plugins: dlopen, the one entry point, interface-version negotiation by range,
// and checking the table a plugin returns before anything of it is called.
#include "core/internal.hpp"
#include "core/plugin_views.hpp"

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace {

const char* kPluginSuffixes[] = {".so", ".dylib", ".dll"};

bool has_plugin_suffix(const fs::path& p) {
    const std::string ext = p.extension().string();
    return std::any_of(std::begin(kPluginSuffixes), std::end(kPluginSuffixes),
                       [&](const char* s) { return ext == s; });
}

std::string canonical_or_same(const std::string& path) {
    std::error_code ec;
    fs::path c = fs::canonical(path, ec);
    return ec ? path : c.string();
}

std::string version_range(uint32_t lo, uint32_t hi) {
    return lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi);
}

// The folder this library was loaded from (dladdr on one of its own functions).
std::string library_folder() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&antumbra_default_plugin_folder), &info) && info.dli_fname)
        return fs::path(canonical_or_same(info.dli_fname)).parent_path().string();
    return {};
}

}  // namespace

namespace antumbra::core {

void unload_plugin(antumbra_plugin* plugin) {
    if (plugin && plugin->library) {
        dlclose(plugin->library);
        plugin->library = nullptr;
    }
}

}  // namespace antumbra::core

extern "C" {

ANTUMBRA_API const char* antumbra_default_plugin_folder(void) {
    static const std::string folder = [] {
        const std::string here = library_folder();
        std::error_code ec;
        if (!here.empty()) {
            // A build tree: build/lib/libantumbra.so beside build/plugins.
            const fs::path build = fs::path(here).parent_path() / "plugins";
            if (fs::is_directory(build, ec)) return build.string();
            // An install: <libdir>/libantumbra.so beside <libdir>/antumbra/plugins.
            const fs::path installed = fs::path(here) / "antumbra" / "plugins";
            if (fs::is_directory(installed, ec)) return installed.string();
        }
        return std::string(ANTUMBRA_INSTALL_PLUGIN_DIR);
    }();
    return folder.c_str();
}

ANTUMBRA_API antumbra_status antumbra_plugin_load(antumbra_context* context, const char* path,
                                                  antumbra_plugin** out_plugin) {
    if (!context) return antumbra::core::null_object("antumbra_plugin_load", "context");
    if (!path || !out_plugin)
        return context->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                             "antumbra_plugin_load: path and out_plugin must not be NULL");
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        // Say why: a symlink loop or an unreadable folder is not a missing file.
        std::string why = "no plugin file at '" + std::string(path) + "'";
        if (ec && ec != std::errc::no_such_file_or_directory)
            why = "cannot reach plugin file '" + std::string(path) + "': " + ec.message();
        else if (!ec && fs::exists(path, ec))
            why = "'" + std::string(path) + "' is not a regular file";
        return context->fail(ANTUMBRA_ERROR_NOT_FOUND, "antumbra_plugin_load: " + why);
    }
    const std::string canonical = canonical_or_same(path);
    for (auto& p : context->plugins) {
        if (p->path == canonical) {
            *out_plugin = p.get();
            return ANTUMBRA_OK;
        }
    }

    // RTLD_LOCAL: a plugin's symbols never resolve another's (or the host's), and with
    // hidden visibility it exports nothing but its entry point anyway.
#if defined(ANTUMBRA_SANITIZE)
    // Under LeakSanitizer a plugin stays mapped after dlclose, so a leak it made is reported
    // with its own symbols instead of as "<unknown module>".
    void* lib = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
#else
    void* lib = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
#endif
    if (!lib) {
        const char* why = dlerror();
        return context->fail(ANTUMBRA_ERROR_LOAD_FAILED, "cannot open plugin '" + canonical +
                                                             "': " + (why ? why : "dlopen failed"));
    }
    auto entry = reinterpret_cast<antumbra_plugin_entry_fn>(dlsym(lib, ANTUMBRA_PLUGIN_ENTRY_NAME));
    if (!entry) {
        dlclose(lib);
        return context->fail(ANTUMBRA_ERROR_LOAD_FAILED,
                             "plugin '" + canonical + "' exports no " ANTUMBRA_PLUGIN_ENTRY_NAME);
    }

    antumbra_loader_info loader{};
    loader.struct_size = sizeof loader;
    loader.min_interface_version = ANTUMBRA_PLUGIN_INTERFACE_MIN;
    loader.max_interface_version = ANTUMBRA_PLUGIN_INTERFACE_CURRENT;
    loader.library_version = antumbra_library_version();

    antumbra_plugin_api api{};
    api.struct_size = sizeof api;
    const antumbra_status st = entry(&loader, &api);
    const std::string ours = version_range(loader.min_interface_version, loader.max_interface_version);
    if (st == ANTUMBRA_ERROR_INCOMPATIBLE) {
        dlclose(lib);
        return context->fail(ANTUMBRA_ERROR_INCOMPATIBLE,
                             "plugin '" + canonical + "' refused every interface version this "
                             "library speaks (" + ours + ")" +
                             (api.interface_version ? "; it speaks " +
                                                          std::to_string(api.interface_version)
                                                    : std::string()));
    }
    if (st != ANTUMBRA_OK) {
        dlclose(lib);
        return context->fail(ANTUMBRA_ERROR_LOAD_FAILED,
                             "plugin '" + canonical + "': " ANTUMBRA_PLUGIN_ENTRY_NAME " failed with " +
                                 antumbra_status_name(st));
    }
    if (api.interface_version < loader.min_interface_version ||
        api.interface_version > loader.max_interface_version) {
        dlclose(lib);
        return context->fail(ANTUMBRA_ERROR_INCOMPATIBLE,
                             "plugin '" + canonical + "' speaks interface version " +
                                 std::to_string(api.interface_version) +
                                 ", this library speaks " + ours + "; refused");
    }
    // A version-1 table ends before get_extension; whatever it left there is not its.
    if (api.interface_version < 2) api.get_extension = nullptr;
    const std::string problem =
        antumbra::core::validate_plugin_api(api, loader.min_interface_version,
                                            loader.max_interface_version);
    if (!problem.empty()) {
        dlclose(lib);
        return context->fail(ANTUMBRA_ERROR_PLUGIN, "plugin '" + canonical + "' refused: " + problem);
    }
    for (auto& p : context->plugins) {
        if (std::strcmp(p->api.name, api.name) == 0) {
            // The message first: api.name points into the library dlclose unmaps.
            const std::string message = "plugin '" + canonical + "' names its technique '" + api.name +
                                        "', already loaded from '" + p->path + "'";
            dlclose(lib);
            return context->fail(ANTUMBRA_ERROR_PLUGIN, message);
        }
    }

    auto plugin = std::make_unique<antumbra_plugin>();
    plugin->context = context;
    plugin->library = lib;
    plugin->path = canonical;
    plugin->api = api;
    *out_plugin = plugin.get();
    context->log(ANTUMBRA_LOG_INFO, "loaded plugin '" + std::string(api.name) + "' from " + canonical);
    context->plugins.push_back(std::move(plugin));
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_plugin_scan(antumbra_context* context, const char* folder,
                                                  uint32_t* out_loaded_count) {
    if (!context) return antumbra::core::null_object("antumbra_plugin_scan", "context");
    std::vector<std::string> folders;
    if (folder) {
        folders.emplace_back(folder);
    } else if (const char* env = getenv("ANTUMBRA_PLUGIN_PATH"); env && *env) {
        std::string list = env;
        size_t start = 0;
        while (start <= list.size()) {
            const size_t colon = list.find(':', start);
            const std::string item = list.substr(start, colon == std::string::npos ? std::string::npos
                                                                                   : colon - start);
            if (!item.empty()) folders.push_back(item);
            if (colon == std::string::npos) break;
            start = colon + 1;
        }
    } else {
        folders.emplace_back(antumbra_default_plugin_folder());
    }
    if (folders.empty())
        return context->fail(ANTUMBRA_ERROR_NOT_FOUND,
                             "antumbra_plugin_scan: ANTUMBRA_PLUGIN_PATH ('" + std::string(getenv("ANTUMBRA_PLUGIN_PATH")) +
                                 "') names no folder");

    std::error_code ec;
    bool any_folder = false;
    for (const std::string& f : folders) {
        if (!fs::is_directory(f, ec)) {
            context->log(ANTUMBRA_LOG_WARNING,
                         "plugin folder '" + f + "' " +
                             (ec && ec != std::errc::no_such_file_or_directory ? "cannot be reached: " + ec.message()
                              : fs::exists(f, ec)                              ? std::string("is not a folder")
                                                                               : std::string("does not exist")));
            continue;
        }
        any_folder = true;
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(f, ec))
            if (entry.is_regular_file(ec) && has_plugin_suffix(entry.path()))
                files.push_back(entry.path().string());
        std::sort(files.begin(), files.end());  // a stable load order
        for (const std::string& file : files) {
            antumbra_plugin* p = nullptr;
            const std::string saved = context->error;
            context->quiet_failures = true;
            const antumbra_status st = antumbra_plugin_load(context, file.c_str(), &p);
            context->quiet_failures = false;
            if (st != ANTUMBRA_OK) {
                context->log(ANTUMBRA_LOG_WARNING, "skipped: " + context->error);
                context->error = saved;  // a skipped file is not this call's failure
            }
        }
    }
    if (out_loaded_count) *out_loaded_count = static_cast<uint32_t>(context->plugins.size());
    if (!any_folder) {
        std::string list;
        for (const auto& f : folders) list += (list.empty() ? "'" : ", '") + f + "'";
        return context->fail(ANTUMBRA_ERROR_NOT_FOUND, "no plugin folder found: looked in " + list);
    }
    return ANTUMBRA_OK;
}

ANTUMBRA_API uint32_t antumbra_plugin_count(const antumbra_context* context) {
    return context ? static_cast<uint32_t>(context->plugins.size()) : 0u;
}

ANTUMBRA_API antumbra_plugin* antumbra_plugin_get(antumbra_context* context, uint32_t index) {
    if (!context || index >= context->plugins.size()) return nullptr;
    return context->plugins[index].get();
}

ANTUMBRA_API antumbra_status antumbra_plugin_find(antumbra_context* context, const char* name,
                                                  antumbra_plugin** out_plugin) {
    if (!context) return antumbra::core::null_object("antumbra_plugin_find", "context");
    if (!name || !out_plugin)
        return context->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                             "antumbra_plugin_find: name and out_plugin must not be NULL");
    for (auto& p : context->plugins) {
        if (std::strcmp(p->api.name, name) == 0) {
            *out_plugin = p.get();
            return ANTUMBRA_OK;
        }
    }
    std::string names;
    for (auto& p : context->plugins) names += (names.empty() ? "" : ", ") + std::string(p->api.name);
    return context->fail(ANTUMBRA_ERROR_NOT_FOUND, std::string("no plugin named '") + name +
                                                       "' is loaded (loaded: " +
                                                       (names.empty() ? "none" : names) + ")");
}

ANTUMBRA_API antumbra_status antumbra_plugin_get_info(const antumbra_plugin* plugin,
                                                      antumbra_technique_info* out_info) {
    if (!plugin) return antumbra::core::null_object("antumbra_plugin_get_info", "plugin");
    antumbra_context* ctx = plugin->context;
    if (!out_info)
        return ctx->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT, "antumbra_plugin_get_info: out_info is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(*ctx, "antumbra_plugin_get_info: out_info",
                                                               out_info->struct_size, sizeof(antumbra_technique_info)))
        return st;
    const antumbra_plugin_api& a = plugin->api;
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    info.interface_version = a.interface_version;
    info.name = a.name;
    info.description = a.description ? a.description : "";
    info.version = a.version ? a.version : "";
    info.path = plugin->path.c_str();
    info.light_types = a.light_types;
    info.output = a.output;
    info.flags = a.flags;
    info.param_count = a.param_count;
    *out_info = info;
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_plugin_get_param_info(const antumbra_plugin* plugin,
                                                            uint32_t index,
                                                            antumbra_param_info* out_info) {
    if (!plugin) return antumbra::core::null_object("antumbra_plugin_get_param_info", "plugin");
    antumbra_context* ctx = plugin->context;
    if (!out_info)
        return ctx->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                         "antumbra_plugin_get_param_info: out_info is NULL");
    if (antumbra_status st = antumbra::core::check_struct_size(*ctx, "antumbra_plugin_get_param_info: out_info",
                                                               out_info->struct_size, sizeof(antumbra_param_info)))
        return st;
    if (index >= plugin->api.param_count)
        return ctx->fail(ANTUMBRA_ERROR_OUT_OF_RANGE,
                         "parameter index " + std::to_string(index) + " out of range: '" +
                             plugin->api.name + "' has " + std::to_string(plugin->api.param_count));
    *out_info = plugin->api.params[index];
    out_info->struct_size = sizeof(antumbra_param_info);
    return ANTUMBRA_OK;
}

ANTUMBRA_API antumbra_status antumbra_plugin_find_param(const antumbra_plugin* plugin,
                                                        const char* name, uint32_t* out_id) {
    if (!plugin) return antumbra::core::null_object("antumbra_plugin_find_param", "plugin");
    antumbra_context* ctx = plugin->context;
    if (!name || !out_id)
        return ctx->fail(ANTUMBRA_ERROR_INVALID_ARGUMENT,
                         "antumbra_plugin_find_param: name and out_id must not be NULL");
    for (uint32_t i = 0; i < plugin->api.param_count; ++i) {
        if (std::strcmp(plugin->api.params[i].name, name) == 0) {
            *out_id = plugin->api.params[i].id;
            return ANTUMBRA_OK;
        }
    }
    return ctx->fail(ANTUMBRA_ERROR_NOT_FOUND, std::string("technique '") + plugin->api.name +
                                                   "' has no parameter named '" + name + "'");
}

}  // extern "C"
