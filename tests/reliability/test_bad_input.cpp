// Input the library used to accept as OK (issue 17): overflowing viewports and buffer
// offsets, values whose squares overflow, matrices judged by an underflowing determinant,
// handles of another scene, an empty index accessor.
#include <catch2/catch.hpp>

#include "fixture.hpp"
#include "gltf_files.hpp"
#include "host/gltf_loader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <filesystem>
#include <limits>

using namespace reliability;
namespace fs = std::filesystem;

namespace {

antumbra_instance_desc instance_of(antumbra_mesh mesh, const glm::dmat4& model) {
    antumbra_instance_desc d{};
    d.struct_size = sizeof d;
    d.mesh = mesh;
    std::memcpy(d.model, glm::value_ptr(model), sizeof d.model);
    return d;
}

antumbra_mesh triangle(antumbra_scene* scene) {
    static const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    antumbra_mesh_desc d{};
    d.struct_size = sizeof d;
    d.vertex_count = 3;
    d.positions = positions;
    antumbra_mesh m{};
    REQUIRE(antumbra_mesh_create(scene, &d, &m) == ANTUMBRA_OK);
    return m;
}

}  // namespace

TEST_CASE("a viewport whose end overflows int32 is refused, not wrapped", "[bad-input]") {
    BoxScene f;
    antumbra_technique* t = f.make("shadowmap");
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    frame.viewport[0] = 2147483600;
    frame.viewport[2] = 100;
    CHECK(antumbra_technique_render(t, f.registered->get(), f.registered->lights()[0], &frame, nullptr) ==
          ANTUMBRA_ERROR_MISSING_TARGET);
    CHECK(last_error(f.lib.get()) == "antumbra_technique_render: frame->depth_texture is 64x64, smaller than the "
                                     "viewport needs (2147483700x64)");
    antumbra_technique_destroy(t);
}

TEST_CASE("host buffer offsets that wrap with the size are refused without a GL error", "[bad-input]") {
    EglContext& egl = test_gl();
    Library lib{0, kLogSilent};
    antumbra_scene* scene = nullptr;
    REQUIRE(antumbra_scene_create(lib.get(), &scene) == ANTUMBRA_OK);
    const GladGLContext& gl = egl.gl();
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint32_t indices[3] = {0, 1, 2};
    GLuint buffers[2] = {};
    gl.CreateBuffers(2, buffers);
    gl.NamedBufferStorage(buffers[0], sizeof positions, positions, 0);
    gl.NamedBufferStorage(buffers[1], sizeof indices, indices, 0);
    antumbra_mesh_desc d{};
    d.struct_size = sizeof d;
    d.vertex_count = 3;
    d.gl_position_buffer = buffers[0];
    d.gl_position_offset = std::numeric_limits<uint64_t>::max() - 8;  // + 36 wraps to 27
    antumbra_mesh m{};
    CHECK(antumbra_mesh_create(scene, &d, &m) == ANTUMBRA_ERROR_GL);
    CHECK(last_error(lib.get()) == "antumbra_mesh_create: gl_position_buffer holds 36 bytes, the layout needs 36 "
                                   "from offset 18446744073709551607");
    d.gl_position_offset = 0;
    d.gl_index_buffer = buffers[1];
    d.index_count = 3;
    d.gl_index_offset = std::numeric_limits<uint64_t>::max() - 4;
    CHECK(antumbra_mesh_create(scene, &d, &m) == ANTUMBRA_ERROR_GL);
    CHECK(last_error(lib.get()) == "antumbra_mesh_create: gl_index_buffer holds 12 bytes, the layout needs 12 "
                                   "from offset 18446744073709551611");
    CHECK(gl.GetError() == GL_NO_ERROR);
    d.gl_index_offset = 0;
    CHECK(antumbra_mesh_create(scene, &d, &m) == ANTUMBRA_OK);
    gl.DeleteBuffers(2, buffers);
    antumbra_scene_destroy(scene);
}

TEST_CASE("a direction of length 1e300 means the same as its unit vector", "[bad-input]") {
    BoxScene f;
    antumbra_technique* t = f.make("shadowmap");
    antumbra_light_desc unit = f.scene.lights[0];
    antumbra_light_desc huge = unit;
    for (int k = 0; k < 3; ++k) huge.direction[k] = unit.direction[k] * 1e300;
    antumbra_light_desc tiny = unit;
    for (int k = 0; k < 3; ++k) tiny.direction[k] = unit.direction[k] * 1e-300;
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    REQUIRE(antumbra_technique_render(t, f.registered->get(), f.registered->lights()[0], &frame, nullptr) == ANTUMBRA_OK);
    const std::vector<float> expected = f.mask();
    size_t shadowed = 0;
    for (float v : expected) shadowed += v < 0.5f;
    REQUIRE(shadowed > 0);  // the box does shadow the plane
    for (const antumbra_light_desc& d : {huge, tiny}) {
        const antumbra_light l = f.registered->add_light(d);
        REQUIRE(antumbra_technique_render(t, f.registered->get(), l, &frame, nullptr) == ANTUMBRA_OK);
        CHECK(f.mask() == expected);
    }
    antumbra_technique_destroy(t);
}

TEST_CASE("coordinates beyond ANTUMBRA_MAX_WORLD_COORDINATE are refused with the range named", "[bad-input]") {
    BoxScene f;
    antumbra_scene* scene = f.registered->get();
    antumbra_light_desc point = f.scene.lights[1];
    point.position[0] = 1e308;
    antumbra_light l{};
    CHECK(antumbra_light_create(scene, &point, &l) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK(last_error(f.lib.get()) ==
          "antumbra_light_create: position 1e+308 is beyond the +-1e+15 of ANTUMBRA_MAX_WORLD_COORDINATE");
    point.position[0] = 2e15;
    CHECK(antumbra_light_create(scene, &point, &l) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    point.position[0] = ANTUMBRA_MAX_WORLD_COORDINATE;  // the limit itself is accepted
    CHECK(antumbra_light_create(scene, &point, &l) == ANTUMBRA_OK);

    const antumbra_mesh m = triangle(scene);
    antumbra_instance inst{};
    antumbra_instance_desc d = instance_of(m, glm::scale(glm::dmat4(1.0), glm::dvec3(1e300)));
    CHECK(antumbra_instance_create(scene, &d, &inst) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK(last_error(f.lib.get()) == "antumbra_instance_create: the instance's world bounds reach 1e+300, beyond "
                                     "the +-1e+15 of ANTUMBRA_MAX_WORLD_COORDINATE");
    d = instance_of(m, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -1e16)));
    CHECK(antumbra_instance_create(scene, &d, &inst) == ANTUMBRA_ERROR_OUT_OF_RANGE);
}

TEST_CASE("singularity is judged scale-free: tiny and huge scales are invertible", "[bad-input]") {
    BoxScene f;
    antumbra_scene* scene = f.registered->get();
    const antumbra_mesh m = triangle(scene);
    antumbra_instance inst{};
    for (double s : {1e-110, 1e-300, 1e-20, 1e10}) {
        antumbra_instance_desc d = instance_of(m, glm::scale(glm::dmat4(1.0), glm::dvec3(s)));
        INFO("scale " << s);
        CHECK(antumbra_instance_create(scene, &d, &inst) == ANTUMBRA_OK);
    }
    // Per-axis: a flattened decal is invertible too.
    antumbra_instance_desc flat = instance_of(m, glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1e-200, 1.0)));
    CHECK(antumbra_instance_create(scene, &flat, &inst) == ANTUMBRA_OK);
    // Dependent columns are singular at any scale.
    glm::dmat4 dependent(1e-110);
    dependent[3][3] = 1.0;
    dependent[1] = dependent[0];
    antumbra_instance_desc d = instance_of(m, dependent);
    CHECK(antumbra_instance_create(scene, &d, &inst) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_instance_create: model matrix is singular");
    d = instance_of(m, glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 0.0, 1.0)));
    CHECK(antumbra_instance_create(scene, &d, &inst) == ANTUMBRA_ERROR_INVALID_ARGUMENT);

    // A camera of any scale renders; a view matrix scaled by 1e-110 is still a view.
    antumbra_technique* t = f.make("none");
    antumbra_frame_desc frame = f.gbuffer.frame(f.camera);
    for (int i = 0; i < 16; ++i) frame.view[i] *= (i % 4 == 3) ? 1.0 : 1e-110;
    frame.view[15] = 1.0;
    CHECK(antumbra_technique_render(t, scene, f.registered->lights()[0], &frame, nullptr) == ANTUMBRA_OK);
    frame.projection[0] = frame.projection[5] = 0.0;
    CHECK(antumbra_technique_render(t, scene, f.registered->lights()[0], &frame, nullptr) ==
          ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(last_error(f.lib.get()) == "antumbra_technique_render: frame->projection is singular");
    antumbra_technique_destroy(t);
}

TEST_CASE("a mesh handle of scene A is not a handle of scene B", "[bad-input]") {
    test_gl();
    Library lib{0, kLogSilent};
    antumbra_scene* a = nullptr;
    antumbra_scene* b = nullptr;
    REQUIRE(antumbra_scene_create(lib.get(), &a) == ANTUMBRA_OK);
    REQUIRE(antumbra_scene_create(lib.get(), &b) == ANTUMBRA_OK);
    const antumbra_mesh in_a = triangle(a);
    const antumbra_mesh in_b = triangle(b);
    CHECK(in_a.id != in_b.id);
    antumbra_instance_desc d = instance_of(in_a, glm::dmat4(1.0));
    antumbra_instance inst{};
    CHECK(antumbra_instance_create(b, &d, &inst) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK(last_error(lib.get()) ==
          "antumbra_instance_create: mesh " + std::to_string(in_a.id) + " is not a mesh of this scene");
    CHECK(antumbra_mesh_destroy(b, in_a) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK(antumbra_instance_create(a, &d, &inst) == ANTUMBRA_OK);
    antumbra_scene_destroy(a);
    antumbra_scene_destroy(b);
}

TEST_CASE("an empty index accessor is refused, not registered as a non-indexed triangle", "[bad-input]") {
    const fs::path dir = fs::temp_directory_path() / ("antumbra-reliability-empty-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const std::string path = (dir / "empty_indices.gltf").string();
    write_triangle_gltf(path, {});
    Scene scene;
    CHECK_THROWS_WITH(load_gltf(path, scene), "glTF '" + path + "': accessor 1 has count 0 (glTF needs >= 1)");
    fs::remove_all(dir);
}
