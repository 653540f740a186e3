#include "host/antumbra_bridge.hpp"

#include "host/egl_context.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cstdio>
#include <cstring>

namespace antumbra::host {

void check(antumbra_status status, const antumbra_context* context, const std::string& what) {
    if (status == ANTUMBRA_OK) return;
    throw AntumbraError(status, what + " failed: " + antumbra_status_name(status) + ": " +
                                    antumbra_get_error_message(context));
}

Library::Library(uint32_t flags, antumbra_log_level min_level) : min_level_(min_level) {
    antumbra_context_desc desc{};
    desc.struct_size = sizeof desc;
    desc.flags = flags;
    desc.get_proc_address = &EglContext::get_proc_address;
    desc.log = &Library::on_log;
    desc.log_user = this;
    check(antumbra_context_create(&desc, &context_), nullptr, "antumbra_context_create");
}

Library::~Library() { antumbra_context_destroy(context_); }

void Library::on_log(void* user, antumbra_log_level level, const char* message) {
    auto* self = static_cast<Library*>(user);
    self->log_.emplace_back(message);
    if (level >= self->min_level_) std::fprintf(stderr, "antumbra: %s\n", message);
}

void Library::scan_plugins(const char* folder) {
    uint32_t count = 0;
    check(antumbra_plugin_scan(context_, folder, &count), context_, "antumbra_plugin_scan");
}

std::vector<antumbra_plugin*> Library::plugins() const {
    std::vector<antumbra_plugin*> out;
    for (uint32_t i = 0; i < antumbra_plugin_count(context_); ++i) out.push_back(antumbra_plugin_get(context_, i));
    return out;
}

antumbra_plugin* Library::plugin(const std::string& name) const {
    antumbra_plugin* p = nullptr;
    check(antumbra_plugin_find(context_, name.c_str(), &p), context_, "antumbra_plugin_find");
    return p;
}

RegisteredScene::RegisteredScene(antumbra_context* context, const Scene& scene) : context_(context) {
    check(antumbra_scene_create(context, &scene_), context, "antumbra_scene_create");
    try {
        for (const Mesh& m : scene.meshes) {
            antumbra_mesh_desc d{};
            d.struct_size = sizeof d;
            d.vertex_count = uint32_t(m.positions.size() / 3);
            d.positions = m.positions.data();
            d.index_count = uint32_t(m.indices.size());
            d.indices = m.indices.data();
            d.label = m.name.c_str();
            antumbra_mesh mesh{};
            check(antumbra_mesh_create(scene_, &d, &mesh), context, "antumbra_mesh_create");
            meshes_.push_back(mesh);
        }
        for (const Instance& inst : scene.instances) {
            antumbra_instance_desc d{};
            d.struct_size = sizeof d;
            d.flags = inst.flags;
            d.mesh = meshes_.at(inst.mesh);
            std::memcpy(d.model, glm::value_ptr(inst.model), sizeof d.model);
            antumbra_instance h{};
            check(antumbra_instance_create(scene_, &d, &h), context, "antumbra_instance_create");
            instances_.push_back(h);
        }
        for (const antumbra_light_desc& l : scene.lights) add_light(l);
    } catch (...) {
        antumbra_scene_destroy(scene_);
        throw;
    }
}

RegisteredScene::~RegisteredScene() { antumbra_scene_destroy(scene_); }

antumbra_light RegisteredScene::add_light(const antumbra_light_desc& desc) {
    antumbra_light h{};
    check(antumbra_light_create(scene_, &desc, &h), context_, "antumbra_light_create");
    lights_.push_back(h);
    return h;
}

void Library::require_plugins(const std::vector<std::string>& names) const {
    for (const std::string& wanted : names) {
        std::string loaded;
        bool found = false;
        for (antumbra_plugin* p : plugins()) {
            antumbra_technique_info info{};
            info.struct_size = sizeof info;
            check(antumbra_plugin_get_info(p, &info), context_, "antumbra_plugin_get_info");
            found = found || wanted == info.name;
            loaded += (loaded.empty() ? "" : ", ") + std::string(info.name);
        }
        if (!found)
            throw AntumbraError(ANTUMBRA_ERROR_NOT_FOUND, "--technique '" + wanted + "' is not a loaded plugin (loaded: " +
                                                              (loaded.empty() ? "none" : loaded) + ")");
    }
}

std::string describe_plugin(const antumbra_plugin* plugin) {
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    if (antumbra_plugin_get_info(plugin, &info) != ANTUMBRA_OK) return "?";
    std::string s = std::string(info.name) + " " + info.version + ": lights";
    for (uint32_t t = 0; t < ANTUMBRA_LIGHT_TYPE_COUNT; ++t)
        if (info.light_types & ANTUMBRA_LIGHT_BIT(t)) s += std::string(" ") + light_type_name(t);
    s += info.output == ANTUMBRA_OUTPUT_AMBIENT_OCCLUSION ? "; output ambient occlusion" : "; output visibility";
    s += (info.flags & ANTUMBRA_TECHNIQUE_EXACT) ? "; exact" : "; approximate";
    if (info.flags & ANTUMBRA_TECHNIQUE_NEEDS_STENCIL) s += "; needs stencil";
    if (info.flags & ANTUMBRA_TECHNIQUE_NEEDS_NORMALS) s += "; needs normals";
    s += "; " + std::to_string(info.param_count) + " parameter(s)";
    return s;
}

}  // namespace antumbra::host
