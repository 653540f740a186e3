// antumbra-python-crosscheck: the C++ side of the Python binding's cross-check.
//
//   antumbra-python-crosscheck CASE_DIR
//     Reads CASE_DIR/case.json (plugin file, parameters, scene, light, camera, targets)
//     and the raw depth (and normals) the Python host rendered, uploads them into textures
//     of its own GL context, runs the same plugin through the C ABI, and writes the raw
//     R32F output texture to CASE_DIR/c_visibility.bin and the statistics to
//     CASE_DIR/c_stats.json. The pytest compares these with what the Python host got.
//   antumbra-python-crosscheck --describe PLUGIN_FILE
//     Prints what the plugin declares, as the C API reports it, as JSON.
#include "host/antumbra_bridge.hpp"
#include "host/egl_context.hpp"

#include "gl/objects.hpp"

#include <antumbra/antumbra.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using antumbra::host::check;
using nlohmann::json;

std::vector<unsigned char> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + path);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

void write_file(const std::string& path, const void* data, size_t size) {
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), std::streamsize(size));
    if (!out) throw std::runtime_error("cannot write " + path);
}

template <size_t N>
void copy_numbers(const json& from, double (&to)[N]) {
    if (from.size() != N) throw std::runtime_error("expected " + std::to_string(N) + " numbers");
    for (size_t i = 0; i < N; ++i) to[i] = from[i].get<double>();
}

antumbra_plugin* load_plugin(const antumbra::host::Library& lib, const std::string& path) {
    antumbra_plugin* plugin = nullptr;
    check(antumbra_plugin_load(lib.get(), path.c_str(), &plugin), lib.get(), "antumbra_plugin_load");
    return plugin;
}

json describe(const antumbra::host::Library& lib, const std::string& path) {
    antumbra_plugin* plugin = load_plugin(lib, path);
    antumbra_technique_info info{};
    info.struct_size = sizeof info;
    check(antumbra_plugin_get_info(plugin, &info), lib.get(), "antumbra_plugin_get_info");
    json out = {{"name", info.name},         {"description", info.description},
                {"version", info.version},   {"path", info.path},
                {"interface_version", info.interface_version},
                {"light_types", info.light_types}, {"output", info.output},
                {"flags", info.flags},       {"params", json::array()}};
    for (uint32_t i = 0; i < info.param_count; ++i) {
        antumbra_param_info p{};
        p.struct_size = sizeof p;
        check(antumbra_plugin_get_param_info(plugin, i, &p), lib.get(), "antumbra_plugin_get_param_info");
        json labels = json::array(), sweep = json::array();
        for (uint32_t k = 0; k < p.enum_count; ++k) labels.push_back(p.enum_labels[k]);
        for (uint32_t k = 0; k < p.sweep_count; ++k) sweep.push_back(p.sweep_values[k]);
        out["params"].push_back({{"id", p.id}, {"name", p.name}, {"description", p.description},
                                 {"type", p.type}, {"flags", p.flags}, {"min", p.min_value},
                                 {"max", p.max_value}, {"default", p.default_value},
                                 {"enum_labels", labels}, {"sweep_values", sweep}});
    }
    return out;
}

antumbra::gl::Texture make_texture(const GladGLContext& gl, GLenum format, int w, int h, GLint filter) {
    antumbra::gl::Texture t = antumbra::gl::make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(t.get(), 1, format, w, h);
    gl.TextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, filter);
    gl.TextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, filter);
    gl.TextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

GLint filter_of(const json& c, const char* key) {
    return c.value(key, std::string("nearest")) == "linear" ? GL_LINEAR : GL_NEAREST;
}

int run_case(const antumbra::host::EglContext& egl, const std::string& dir) {
    const GladGLContext& gl = egl.gl();
    std::ifstream in(dir + "/case.json");
    if (!in) throw std::runtime_error("cannot open " + dir + "/case.json");
    const json c = json::parse(in);
    const int w = c.at("width").get<int>(), h = c.at("height").get<int>();

    antumbra::host::Library lib;
    antumbra_plugin* plugin = load_plugin(lib, c.at("plugin").get<std::string>());
    antumbra_technique* technique = nullptr;
    check(antumbra_technique_create(lib.get(), plugin, &technique), lib.get(), "antumbra_technique_create");
    for (const json& p : c.at("params"))
        check(antumbra_technique_set_param(technique, p.at(0).get<uint32_t>(), p.at(1).get<double>()), lib.get(),
              "antumbra_technique_set_param");

    antumbra_scene* scene = nullptr;
    check(antumbra_scene_create(lib.get(), &scene), lib.get(), "antumbra_scene_create");
    std::vector<antumbra_mesh> meshes;
    for (const json& m : c.at("meshes")) {
        const std::vector<float> positions = m.at("positions").get<std::vector<float>>();
        const std::vector<uint32_t> indices = m.at("indices").get<std::vector<uint32_t>>();
        antumbra_mesh_desc d{};
        d.struct_size = sizeof d;
        d.vertex_count = uint32_t(positions.size() / 3);
        d.positions = positions.data();
        d.index_count = uint32_t(indices.size());
        d.indices = indices.empty() ? nullptr : indices.data();
        antumbra_mesh mesh{};
        check(antumbra_mesh_create(scene, &d, &mesh), lib.get(), "antumbra_mesh_create");
        meshes.push_back(mesh);
    }
    for (const json& i : c.at("instances")) {
        antumbra_instance_desc d{};
        d.struct_size = sizeof d;
        d.flags = i.at("flags").get<uint32_t>();
        d.mesh = meshes.at(i.at("mesh").get<size_t>());
        copy_numbers(i.at("model"), d.model);
        antumbra_instance inst{};
        check(antumbra_instance_create(scene, &d, &inst), lib.get(), "antumbra_instance_create");
    }
    antumbra_light light{};
    if (!c.at("light").is_null()) {
        const json& l = c.at("light");
        antumbra_light_desc d{};
        d.struct_size = sizeof d;
        d.type = l.at("type").get<uint32_t>();
        d.flags = l.at("flags").get<uint32_t>();
        copy_numbers(l.at("position"), d.position);
        copy_numbers(l.at("direction"), d.direction);
        copy_numbers(l.at("up"), d.up);
        d.range = l.at("range").get<double>();
        d.spot_angle = l.at("spot_angle").get<double>();
        copy_numbers(l.at("size"), d.size);
        check(antumbra_light_create(scene, &d, &light), lib.get(), "antumbra_light_create");
    }

    // The host's targets, holding exactly the bytes the Python host's targets held.
    const std::string depth_format = c.at("depth_format").get<std::string>();
    const bool packed = depth_format == "D24S8";
    if (!packed && depth_format != "D32F") throw std::runtime_error("unknown depth_format " + depth_format);
    antumbra::gl::Texture depth =
        make_texture(gl, packed ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT32F, w, h, filter_of(c, "depth_filter"));
    const std::vector<unsigned char> depth_bytes = read_file(dir + "/depth.bin");
    if (depth_bytes.size() != size_t(w) * size_t(h) * 4) throw std::runtime_error("depth.bin has the wrong size");
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.TextureSubImage2D(depth.get(), 0, 0, 0, w, h, packed ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT,
                         packed ? GL_UNSIGNED_INT_24_8 : GL_FLOAT, depth_bytes.data());
    antumbra::gl::Texture normals;
    if (c.value("normals", false)) {
        normals = make_texture(gl, GL_RGBA16F, w, h, filter_of(c, "normal_filter"));
        const std::vector<unsigned char> normal_bytes = read_file(dir + "/normals.bin");
        if (normal_bytes.size() != size_t(w) * size_t(h) * 8) throw std::runtime_error("normals.bin has the wrong size");
        gl.TextureSubImage2D(normals.get(), 0, 0, 0, w, h, GL_RGBA, GL_HALF_FLOAT, normal_bytes.data());
    }
    antumbra::gl::Texture output = make_texture(gl, GL_R32F, w, h, GL_NEAREST);
    const float clear = c.at("output_clear").get<float>();
    gl.ClearTexImage(output.get(), 0, GL_RED, GL_FLOAT, &clear);

    antumbra_frame_desc frame{};
    frame.struct_size = sizeof frame;
    frame.depth_range = c.at("depth_range").get<uint32_t>();
    copy_numbers(c.at("view"), frame.view);
    copy_numbers(c.at("projection"), frame.projection);
    for (int k = 0; k < 4; ++k) frame.viewport[k] = c.at("viewport").at(size_t(k)).get<int32_t>();
    frame.depth_texture = depth.get();
    frame.normal_texture = normals.get();
    frame.normal_encoding = ANTUMBRA_NORMALS_SIGNED;
    frame.stencil_mask = c.at("stencil_mask").get<uint32_t>();
    frame.depth_stencil = {packed ? depth.get() : 0u, ANTUMBRA_GL_TEXTURE_2D};
    frame.output_texture = output.get();

    antumbra_stats stats{};
    stats.struct_size = sizeof stats;
    check(antumbra_technique_render(technique, scene, light, &frame, &stats), lib.get(), "antumbra_technique_render");

    std::vector<float> pixels(size_t(w) * size_t(h));
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.GetTextureImage(output.get(), 0, GL_RED, GL_FLOAT, GLsizei(pixels.size() * 4), pixels.data());
    write_file(dir + "/c_visibility.bin", pixels.data(), pixels.size() * 4);

    json passes = json::array();
    for (uint32_t p = 0; p < stats.pass_count && p < ANTUMBRA_MAX_PASSES; ++p)
        passes.push_back({{"name", stats.passes[p].name},
                          {"draw_calls", stats.passes[p].draw_calls},
                          {"primitives", stats.passes[p].primitives}});
    const json out = {{"pass_count", stats.pass_count}, {"draw_calls", stats.draw_calls}, {"passes", passes}};
    std::ofstream(dir + "/c_stats.json") << out.dump(2) << "\n";
    antumbra_scene_destroy(scene);
    antumbra_technique_destroy(technique);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        if (argc == 3 && std::strcmp(argv[1], "--describe") == 0) {
            antumbra::host::EglContext egl(false);
            antumbra::host::Library lib;
            std::cout << describe(lib, argv[2]).dump(2) << "\n";
            return 0;
        }
        if (argc != 2) {
            std::fprintf(stderr, "usage: %s CASE_DIR | --describe PLUGIN_FILE\n", argv[0]);
            return 2;
        }
        antumbra::host::EglContext egl(false);
        return run_case(egl, argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "antumbra-python-crosscheck: %s\n", e.what());
        return 1;
    }
}
