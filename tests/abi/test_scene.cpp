// Scene input: meshes from CPU arrays and from the host's GL buffers, the topology derived
// once at registration, instances and lights, and the errors each call gives.
#include <catch2/catch.hpp>

#include "gl_fixture.hpp"
#include "host/antumbra_bridge.hpp"
#include "host/default_scene.hpp"
#include "host/gltf_loader.hpp"

#include <cmath>
#include <cstring>
#include <limits>

using namespace antumbra::host;

namespace {

struct SceneFixture {
    SceneFixture() : lib() { REQUIRE(antumbra_scene_create(lib.get(), &scene) == ANTUMBRA_OK); }
    ~SceneFixture() { antumbra_scene_destroy(scene); }
    antumbra_mesh_info info(antumbra_mesh m) {
        antumbra_mesh_info i{};
        i.struct_size = sizeof i;
        REQUIRE(antumbra_mesh_get_info(scene, m, &i) == ANTUMBRA_OK);
        return i;
    }
    antumbra_status add(const Mesh& m, antumbra_mesh* out) {
        antumbra_mesh_desc d{};
        d.struct_size = sizeof d;
        d.vertex_count = uint32_t(m.positions.size() / 3);
        d.positions = m.positions.data();
        d.index_count = uint32_t(m.indices.size());
        d.indices = m.indices.data();
        return antumbra_mesh_create(scene, &d, out);
    }
    EglContext& gl = test_gl();
    Library lib{0, kLogSilent};
    antumbra_scene* scene = nullptr;
};

const float kTriangle[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
const uint32_t kTriangleIndices[] = {0, 1, 2};

}  // namespace

TEST_CASE("mesh registration checks its input", "[scene]") {
    SceneFixture f;
    antumbra_mesh m{};
    antumbra_mesh_desc d{};
    CHECK(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_ERROR_STRUCT_SIZE);
    d.struct_size = sizeof d;
    CHECK(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_ERROR_OUT_OF_RANGE);  // no vertices
    d.vertex_count = 3;
    d.positions = kTriangle;
    d.index_count = 2;
    d.indices = kTriangleIndices;
    CHECK(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_ERROR_OUT_OF_RANGE);  // not a multiple of 3
    CHECK(std::string(antumbra_get_error_message(f.lib.get())).find("multiple of 3") != std::string::npos);
    const uint32_t out_of_range[] = {0, 1, 3};
    d.index_count = 3;
    d.indices = out_of_range;
    CHECK(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    float nan_positions[9];
    std::memcpy(nan_positions, kTriangle, sizeof kTriangle);
    nan_positions[4] = std::numeric_limits<float>::quiet_NaN();
    d.indices = kTriangleIndices;
    d.positions = nan_positions;
    CHECK(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(f.lib.get())).find("NaN") != std::string::npos);
    d.positions = nullptr;
    CHECK(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_ERROR_INVALID_ARGUMENT);  // no source at all
    d.gl_position_buffer = 424242;  // not a buffer
    CHECK(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_ERROR_GL);
    CHECK(test_gl().gl().GetError() == GL_NO_ERROR);  // answered without raising a GL error
    d.positions = kTriangle;
    d.gl_position_buffer = 0;
    REQUIRE(antumbra_mesh_create(f.scene, &d, &m) == ANTUMBRA_OK);
    CHECK(m.id != 0);
    CHECK(f.info(m).triangle_count == 1);
    CHECK(f.info(m).flags & ANTUMBRA_MESH_HAS_BOUNDARY);
}

TEST_CASE("a mesh from the host's GL buffers equals the same mesh from CPU arrays", "[scene]") {
    SceneFixture f;
    const GladGLContext& gl = test_gl().gl();
    Mesh box = make_box(glm::dvec3(1.0, 0.5, 0.25));
    // Interleaved position + normal, 16-bit indices, offsets: a typical engine layout.
    std::vector<float> interleaved;
    for (size_t v = 0; v < box.positions.size() / 3; ++v) {
        interleaved.insert(interleaved.end(), {box.positions[3 * v], box.positions[3 * v + 1], box.positions[3 * v + 2]});
        interleaved.insert(interleaved.end(), {box.normals[3 * v], box.normals[3 * v + 1], box.normals[3 * v + 2]});
    }
    std::vector<uint16_t> idx16(box.indices.begin(), box.indices.end());
    GLuint buffers[2];
    gl.CreateBuffers(2, buffers);
    std::vector<unsigned char> vbytes(64 + interleaved.size() * 4);
    std::memcpy(vbytes.data() + 64, interleaved.data(), interleaved.size() * 4);
    gl.NamedBufferStorage(buffers[0], GLsizeiptr(vbytes.size()), vbytes.data(), 0);
    std::vector<unsigned char> ibytes(8 + idx16.size() * 2);
    std::memcpy(ibytes.data() + 8, idx16.data(), idx16.size() * 2);
    gl.NamedBufferStorage(buffers[1], GLsizeiptr(ibytes.size()), ibytes.data(), 0);

    antumbra_mesh_desc d{};
    d.struct_size = sizeof d;
    d.vertex_count = uint32_t(box.positions.size() / 3);
    d.index_count = uint32_t(box.indices.size());
    d.gl_position_buffer = buffers[0];
    d.gl_position_stride = 24;
    d.gl_position_offset = 64;
    d.gl_index_buffer = buffers[1];
    d.gl_index_type = GL_UNSIGNED_SHORT;
    d.gl_index_offset = 8;
    antumbra_mesh from_gl{}, from_cpu{};
    REQUIRE(antumbra_mesh_create(f.scene, &d, &from_gl) == ANTUMBRA_OK);
    REQUIRE(f.add(box, &from_cpu) == ANTUMBRA_OK);
    const antumbra_mesh_info a = f.info(from_gl), b = f.info(from_cpu);
    CHECK(a.triangle_count == b.triangle_count);
    CHECK(a.edge_count == b.edge_count);
    CHECK(a.flags == b.flags);
    CHECK(std::memcmp(a.bounds_min, b.bounds_min, sizeof a.bounds_min) == 0);
    CHECK(std::memcmp(a.bounds_max, b.bounds_max, sizeof a.bounds_max) == 0);
    CHECK(a.bounds_max[0] == 1.0f);
    // A layout reaching past the end of the host's buffer is refused.
    d.gl_position_offset = 4096;
    antumbra_mesh bad{};
    CHECK(antumbra_mesh_create(f.scene, &d, &bad) == ANTUMBRA_ERROR_GL);
    CHECK(std::string(antumbra_get_error_message(f.lib.get())).find("bytes") != std::string::npos);
    CHECK(gl.GetError() == GL_NO_ERROR);
    gl.DeleteBuffers(2, buffers);
}

TEST_CASE("topology is derived once, with vertices welded by position", "[scene]") {
    SceneFixture f;
    struct Expect {
        const char* file;
        bool closed;
        uint32_t boundary;
        uint32_t nonmanifold;
    };
    // The counts of assets/README.md.
    const Expect expected[] = {{"simple/cube.glb", true, 0, 0},          {"simple/cube_no_bottom.glb", false, 8, 0},
                               {"simple/sphere.glb", true, 0, 0},        {"simple/torus.glb", true, 0, 0},
                               {"simple/teapot.glb", false, 160, 0},     {"simple/suzanne.glb", false, 42, 1},
                               {"simple/sphereWithHole.glb", false, 9, 0}, {"spot/spot.glb", true, 0, 0},
                               {"plane_holes/plane_holes.glb", false, 341, 0}};
    for (const Expect& e : expected) {
        INFO(e.file);
        Scene s;
        load_gltf(asset_path(e.file), s);
        antumbra_mesh m{};
        REQUIRE(f.add(s.meshes.at(0), &m) == ANTUMBRA_OK);
        const antumbra_mesh_info i = f.info(m);
        CHECK(((i.flags & ANTUMBRA_MESH_CLOSED) != 0) == e.closed);
        CHECK(i.boundary_edge_count == e.boundary);
        CHECK(i.nonmanifold_edge_count == e.nonmanifold);
    }
    // The procedural box has split vertices (24 for 8 corners) and is still closed.
    antumbra_mesh box{};
    REQUIRE(f.add(make_box(glm::dvec3(1.0)), &box) == ANTUMBRA_OK);
    CHECK(f.info(box).flags & ANTUMBRA_MESH_CLOSED);
    CHECK(f.info(box).edge_count == 18);
    // Degenerate triangles are counted and left out of the adjacency.
    Mesh degenerate = make_box(glm::dvec3(1.0));
    degenerate.indices.insert(degenerate.indices.end(), {0, 0, 1, 2, 2, 2});
    antumbra_mesh dm{};
    REQUIRE(f.add(degenerate, &dm) == ANTUMBRA_OK);
    CHECK(f.info(dm).degenerate_triangle_count == 2);
    CHECK(f.info(dm).flags & ANTUMBRA_MESH_CLOSED);
    CHECK(f.info(dm).flags & ANTUMBRA_MESH_HAS_DEGENERATE);
    // Two triangles running an edge the same way: inconsistent winding.
    Mesh flipped = make_box(glm::dvec3(1.0));
    std::swap(flipped.indices[0], flipped.indices[1]);
    antumbra_mesh fm{};
    REQUIRE(f.add(flipped, &fm) == ANTUMBRA_OK);
    CHECK(f.info(fm).flags & ANTUMBRA_MESH_INCONSISTENT_WINDING);
    CHECK_FALSE(f.info(fm).flags & ANTUMBRA_MESH_CLOSED);
}

TEST_CASE("instances and lights check their input", "[scene]") {
    SceneFixture f;
    antumbra_mesh m{};
    REQUIRE(f.add(make_box(glm::dvec3(1.0)), &m) == ANTUMBRA_OK);
    antumbra_instance_desc d{};
    d.struct_size = sizeof d;
    d.mesh = m;
    antumbra_instance inst{};
    REQUIRE(antumbra_instance_create(f.scene, &d, &inst) == ANTUMBRA_OK);  // zero matrix = identity
    d.model[0] = std::numeric_limits<double>::quiet_NaN();
    CHECK(antumbra_instance_create(f.scene, &d, &inst) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    std::memset(d.model, 0, sizeof d.model);
    d.model[0] = 1;  // rank 1: singular
    CHECK(antumbra_instance_create(f.scene, &d, &inst) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(antumbra_get_error_message(f.lib.get())).find("singular") != std::string::npos);
    d.model[0] = 0;
    d.mesh.id = 999;
    CHECK(antumbra_instance_create(f.scene, &d, &inst) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK(antumbra_mesh_destroy(f.scene, m) == ANTUMBRA_ERROR_INVALID_STATE);  // still used
    CHECK(antumbra_instance_destroy(f.scene, inst) == ANTUMBRA_OK);
    CHECK(antumbra_instance_destroy(f.scene, inst) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK(antumbra_mesh_destroy(f.scene, m) == ANTUMBRA_OK);
    CHECK(antumbra_scene_gpu_memory(f.scene) == 0);

    antumbra_light_desc l{};
    antumbra_light light{};
    CHECK(antumbra_light_create(f.scene, &l, &light) == ANTUMBRA_ERROR_STRUCT_SIZE);
    l.struct_size = sizeof l;
    CHECK(antumbra_light_create(f.scene, &l, &light) == ANTUMBRA_ERROR_INVALID_ARGUMENT);  // no type
    l.type = ANTUMBRA_LIGHT_DIRECTIONAL;
    CHECK(antumbra_light_create(f.scene, &l, &light) == ANTUMBRA_ERROR_INVALID_ARGUMENT);  // zero direction
    l.direction[1] = -2.0;
    REQUIRE(antumbra_light_create(f.scene, &l, &light) == ANTUMBRA_OK);
    l.type = ANTUMBRA_LIGHT_SPOT;
    l.spot_angle = 2.0;  // beyond pi/2
    CHECK(antumbra_light_update(f.scene, light, &l) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    l.spot_angle = 0.5;
    l.range = -1.0;
    CHECK(antumbra_light_update(f.scene, light, &l) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    l.range = 0.0;
    l.position[0] = std::numeric_limits<double>::infinity();
    CHECK(antumbra_light_update(f.scene, light, &l) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    l.position[0] = 0.0;
    CHECK(antumbra_light_update(f.scene, light, &l) == ANTUMBRA_OK);
    l.type = ANTUMBRA_LIGHT_AREA_RECT;
    CHECK(antumbra_light_update(f.scene, light, &l) == ANTUMBRA_ERROR_OUT_OF_RANGE);  // no size
    l.size[0] = l.size[1] = 1.0;
    l.up[1] = 1.0;  // parallel to the direction (0, -1, 0)
    CHECK(antumbra_light_update(f.scene, light, &l) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    l.up[1] = 0.0;  // zero: the fixed rule picks one
    CHECK(antumbra_light_update(f.scene, light, &l) == ANTUMBRA_OK);
    CHECK(antumbra_light_destroy(f.scene, light) == ANTUMBRA_OK);
    CHECK(antumbra_light_destroy(f.scene, light) == ANTUMBRA_ERROR_INVALID_HANDLE);
}
