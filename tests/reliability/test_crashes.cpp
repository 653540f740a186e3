// The five crashes an outside tester found (issue 17), each as the input that crashed:
// every one must now end in a status and a message, with nothing left behind.
#include <catch2/catch.hpp>

#include "fixture.hpp"
#include "host/gltf_loader.hpp"
#include "gltf_files.hpp"

#include <sys/resource.h>

#include <filesystem>
#include <fstream>

using namespace reliability;
namespace fs = std::filesystem;

namespace {

// A second GL context that shares nothing with test_gl(). Never destroyed: its EGL display
// is the one test_gl() uses, and eglTerminate would take both down.
EglContext& unshared_gl() {
    static EglContext* other = [] {
        auto* c = new EglContext(false);
        test_gl().make_current();
        return c;
    }();
    return *other;
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("antumbra-reliability-" + std::to_string(getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace

TEST_CASE("crash 1: a second file naming a loaded technique is refused, its name read before dlclose",
          "[crash]") {
    test_gl();
    Library lib{0, kLogSilent};
    const fs::path dir = scratch("duplicate");
    const fs::path original = fs::canonical(build_plugin_dir() + "/none.so");
    fs::copy_file(original, dir / "none_again.so");
    antumbra_plugin* first = nullptr;
    antumbra_plugin* second = nullptr;
    REQUIRE(antumbra_plugin_load(lib.get(), original.c_str(), &first) == ANTUMBRA_OK);
    const std::string copy = fs::canonical(dir / "none_again.so").string();
    CHECK(antumbra_plugin_load(lib.get(), copy.c_str(), &second) == ANTUMBRA_ERROR_PLUGIN);
    CHECK(second == nullptr);
    CHECK(last_error(lib.get()) == "plugin '" + copy + "' names its technique 'none', already loaded from '" +
                                       original.string() + "'");
    // The way hosts met it: the build tree and a copy both on the search path.
    Library both{0, kLogSilent};
    uint32_t count = 0;
    REQUIRE(antumbra_plugin_scan(both.get(), original.parent_path().c_str(), &count) == ANTUMBRA_OK);
    const uint32_t from_build = count;
    REQUIRE(antumbra_plugin_scan(both.get(), dir.c_str(), &count) == ANTUMBRA_OK);
    CHECK(count == from_build);
    fs::remove_all(dir);
}

TEST_CASE("crash 2: a glTF index beyond the vertex count is refused before normals are computed", "[crash]") {
    const fs::path dir = scratch("gltf_index");
    const std::string path = (dir / "bad_index.gltf").string();
    write_triangle_gltf(path, {0, 1, 7});
    Scene scene;
    CHECK_THROWS_WITH(load_gltf(path, scene),
                      "glTF '" + path + "': mesh 'triangle': index 2 is 7, POSITION has 3 vertices");
    // And the normal generator itself never reads past the vertices, whoever calls it.
    Mesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    m.indices = {0, 1, 7};
    compute_normals(m);
    CHECK(m.normals.size() == 9);
    fs::remove_all(dir);
}

TEST_CASE("crash 3: a node that is its own child is refused, not recursed into", "[crash]") {
    const fs::path dir = scratch("gltf_cycle");
    const std::string path = (dir / "cycle.gltf").string();
    write_triangle_gltf(path, {0, 1, 2}, R"("nodes": [{"mesh": 0, "children": [1]}, {"children": [0]}])");
    Scene scene;
    CHECK_THROWS_WITH(load_gltf(path, scene), "glTF '" + path + "': node 0 is its own ancestor (a cycle)");
    write_triangle_gltf(path, {0, 1, 2}, R"("nodes": [{"mesh": 0, "children": [0]}])");
    CHECK_THROWS_WITH(load_gltf(path, scene), "glTF '" + path + "': node 0 is its own ancestor (a cycle)");
    fs::remove_all(dir);
}

TEST_CASE("crash 4: a huge vertex_count is checked against the host buffer before anything is allocated",
          "[crash]") {
    EglContext& egl = test_gl();
    Library lib{0, kLogSilent};
    antumbra_scene* scene = nullptr;
    REQUIRE(antumbra_scene_create(lib.get(), &scene) == ANTUMBRA_OK);
    const GladGLContext& gl = egl.gl();
    GLuint buffer = 0;
    gl.CreateBuffers(1, &buffer);
    gl.NamedBufferStorage(buffer, 96, nullptr, 0);
    antumbra_mesh_desc d{};
    d.struct_size = sizeof d;
    d.gl_position_buffer = buffer;
    antumbra_mesh mesh{};
    for (uint32_t count : {0xFFFFFFFFu, 1u << 28}) {
        d.vertex_count = count - count % 3;  // non-indexed: whole triangles
        CHECK(antumbra_mesh_create(scene, &d, &mesh) == ANTUMBRA_ERROR_GL);
        CHECK(last_error(lib.get()) == "antumbra_mesh_create: gl_position_buffer holds 96 bytes, the layout needs " +
                                           std::to_string(uint64_t(d.vertex_count - 1) * 12 + 12) + " from offset 0");
    }
    CHECK(gl.GetError() == GL_NO_ERROR);
    gl.DeleteBuffers(1, &buffer);

#if !defined(__SANITIZE_ADDRESS__)
    // From CPU arrays the copy cannot be sized against anything: an allocation that fails
    // (here under an address-space limit) is OUT_OF_MEMORY, never std::bad_alloc through C.
    // (ASan's allocator aborts on a failed operator new instead of throwing.)
    rlimit old{};
    getrlimit(RLIMIT_AS, &old);
    std::ifstream statm("/proc/self/statm");
    size_t pages = 0;
    statm >> pages;
    rlimit capped = old;
    capped.rlim_cur = pages * size_t(sysconf(_SC_PAGESIZE)) + (size_t(2) << 30);
    REQUIRE(setrlimit(RLIMIT_AS, &capped) == 0);
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    antumbra_mesh_desc cpu{};
    cpu.struct_size = sizeof cpu;
    cpu.vertex_count = 0xFFFFFFFFu;  // a multiple of 3: 0xFFFFFFFF = 3 * 0x55555555
    cpu.positions = positions;
    const antumbra_status st = antumbra_mesh_create(scene, &cpu, &mesh);
    setrlimit(RLIMIT_AS, &old);
    CHECK(st == ANTUMBRA_ERROR_OUT_OF_MEMORY);
    CHECK(last_error(lib.get()) == "antumbra_mesh_create: out of memory");
#endif
    antumbra_scene_destroy(scene);
}

TEST_CASE("crash 5: registering or rendering with no GL context current is refused", "[crash]") {
    BoxScene f;
    antumbra_scene* scene = f.registered->get();
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    antumbra_mesh_desc d{};
    d.struct_size = sizeof d;
    d.vertex_count = 3;
    d.positions = positions;
    antumbra_mesh mesh{};
    antumbra_technique* volumes = f.make("volumes");
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    const antumbra_light light = f.registered->lights()[0];

    f.egl.release_current();
    const antumbra_status registered = antumbra_mesh_create(scene, &d, &mesh);
    const std::string registered_message = last_error(f.lib.get());
    const antumbra_status rendered = antumbra_technique_render(volumes, scene, light, &frame, nullptr);
    const std::string rendered_message = last_error(f.lib.get());
    f.egl.make_current();

    CHECK(registered == ANTUMBRA_ERROR_UNSUPPORTED);
    CHECK(registered_message == "antumbra_mesh_create: no GL context is current on this thread; make the one this "
                                "antumbra context was created on current first");
    CHECK(rendered == ANTUMBRA_ERROR_UNSUPPORTED);
    CHECK(rendered_message == "antumbra_technique_render: no GL context is current on this thread; make the one "
                              "this antumbra context was created on current first");
    // With the context back, the same calls work.
    REQUIRE(antumbra_mesh_create(scene, &d, &mesh) == ANTUMBRA_OK);
    CHECK(antumbra_technique_render(volumes, scene, light, &frame, nullptr) == ANTUMBRA_OK);
    antumbra_technique_destroy(volumes);
}

TEST_CASE("the wrong (unshared) GL context current is refused and left without a GL error", "[crash]") {
    BoxScene f;
    EglContext& other = unshared_gl();
    antumbra_technique* volumes = f.make("volumes");
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    antumbra_mesh_desc d{};
    d.struct_size = sizeof d;
    d.vertex_count = 3;
    d.positions = positions;
    antumbra_mesh mesh{};

    other.make_current();
    const antumbra_status rendered =
        antumbra_technique_render(volumes, f.registered->get(), f.registered->lights()[0], &frame, nullptr);
    const std::string message = last_error(f.lib.get());
    const antumbra_status registered = antumbra_mesh_create(f.registered->get(), &d, &mesh);
    const GLenum other_error = other.gl().GetError();
    f.egl.make_current();

    CHECK(rendered == ANTUMBRA_ERROR_INVALID_STATE);
    CHECK(message == "antumbra_technique_render: the current GL context is not the one this antumbra context was "
                     "created on and shares no objects with it");
    CHECK(registered == ANTUMBRA_ERROR_INVALID_STATE);
    CHECK(other_error == GL_NO_ERROR);
    CHECK(f.egl.gl().GetError() == GL_NO_ERROR);
    antumbra_technique_destroy(volumes);
}
