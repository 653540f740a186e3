// antumbra_mesh_update_positions: a deforming mesh. Bad input is refused with nothing
// changed; bounds follow the new positions; and the techniques' caches (shadowmap's map,
// volumes' silhouettes) are re-made: a technique that rendered the old shape renders the
// new one exactly as a fresh technique on a scene registered with the new shape does,
// from CPU memory and from a host GL buffer with a stride and an offset.
#include <catch2/catch.hpp>

#include "gl_fixture.hpp"
#include "host/antumbra_bridge.hpp"
#include "host/gbuffer.hpp"
#include "host/image_io.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>

using namespace antumbra::host;

namespace {

// A directional light travelling from behind the box towards `eye`, so its shadow falls
// where the camera sees it.
antumbra_light_desc light_towards(const glm::dvec3& eye) {
    const glm::dvec3 across = glm::normalize(glm::dvec3(eye.x, 0.0, eye.z));
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.0, -1.0, 0.0) + 0.8 * across);
    antumbra_light_desc l{};
    l.struct_size = sizeof l;
    l.type = ANTUMBRA_LIGHT_DIRECTIONAL;
    for (int k = 0; k < 3; ++k) l.direction[k] = d[k];
    return l;
}

Scene box_scene(bool deformed, const glm::dvec3& eye = glm::dvec3(2.0, 2.0, 2.0)) {
    Scene s;
    s.name = deformed ? "leaning box" : "box";
    s.add_instance(s.add_mesh(make_plane(3.0, 4)), glm::dmat4(1.0), glm::vec3(0.8f));
    Mesh box = make_box(glm::dvec3(0.4, 0.5, 0.3));
    if (deformed)  // lean the top over and stretch it: a skinned pose of the same mesh
        for (size_t v = 0; v < box.positions.size(); v += 3)
            if (box.positions[v + 1] > 0.0f) {
                box.positions[v] += 0.45f;
                box.positions[v + 1] += 0.35f;
            }
    s.add_instance(s.add_mesh(box), glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.5, 0.0)), glm::vec3(0.7f));
    s.lights.push_back(light_towards(eye));
    return s;
}

antumbra_mesh_positions_desc cpu_positions(const Mesh& m) {
    antumbra_mesh_positions_desc d{};
    d.struct_size = sizeof d;
    d.vertex_count = uint32_t(m.positions.size() / 3);
    d.positions = m.positions.data();
    return d;
}

struct Rendered {
    std::vector<float> mask;
    antumbra_stats stats{};
};

Rendered render(const GladGLContext& gl, antumbra_technique* t, const RegisteredScene& scene, const GBuffer& gbuffer,
                const Camera& camera) {
    Rendered r;
    r.stats.struct_size = sizeof r.stats;
    antumbra_frame_desc f = gbuffer.frame(camera);
    REQUIRE(antumbra_technique_prepare(t, scene.get(), scene.lights()[0], &f, &r.stats) == ANTUMBRA_OK);
    REQUIRE(antumbra_technique_render(t, scene.get(), scene.lights()[0], &f, nullptr) == ANTUMBRA_OK);
    r.mask = read_red_float(gl, gbuffer.visibility(), gbuffer.width(), gbuffer.height());
    return r;
}

}  // namespace

TEST_CASE("mesh position updates are checked, and a refused one changes nothing", "[mesh_update]") {
    test_gl();
    Library lib{0, kLogSilent};
    const Scene host = box_scene(false);
    RegisteredScene scene(lib.get(), host);
    const antumbra_mesh box = scene.meshes()[1];
    antumbra_mesh_info before{};
    before.struct_size = sizeof before;
    REQUIRE(antumbra_mesh_get_info(scene.get(), box, &before) == ANTUMBRA_OK);

    Mesh moved = host.meshes[1];
    antumbra_mesh_positions_desc d = cpu_positions(moved);
    d.vertex_count -= 1;
    CHECK(antumbra_mesh_update_positions(scene.get(), box, &d) == ANTUMBRA_ERROR_OUT_OF_RANGE);
    CHECK_THAT(std::string(antumbra_get_error_message(lib.get())), Catch::Contains("the mesh has 24"));
    moved.positions[7] = std::nanf("");
    d = cpu_positions(moved);
    CHECK(antumbra_mesh_update_positions(scene.get(), box, &d) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    CHECK_THAT(std::string(antumbra_get_error_message(lib.get())), Catch::Contains("position of vertex 2 is NaN"));
    d = cpu_positions(host.meshes[1]);
    CHECK(antumbra_mesh_update_positions(scene.get(), antumbra_mesh{9999}, &d) == ANTUMBRA_ERROR_INVALID_HANDLE);
    CHECK(antumbra_mesh_update_positions(scene.get(), box, nullptr) == ANTUMBRA_ERROR_INVALID_ARGUMENT);
    d.struct_size = 8;
    CHECK(antumbra_mesh_update_positions(scene.get(), box, &d) == ANTUMBRA_ERROR_STRUCT_SIZE);
    d = cpu_positions(host.meshes[1]);
    d.positions = nullptr;
    d.gl_position_buffer = 123456;
    CHECK(antumbra_mesh_update_positions(scene.get(), box, &d) == ANTUMBRA_ERROR_GL);
    CHECK_THAT(std::string(antumbra_get_error_message(lib.get())), Catch::Contains("is not a GL buffer"));

    antumbra_mesh_info after{};
    after.struct_size = sizeof after;
    REQUIRE(antumbra_mesh_get_info(scene.get(), box, &after) == ANTUMBRA_OK);
    CHECK(std::memcmp(&before, &after, sizeof before) == 0);

    // An accepted update moves the bounds and keeps the topology.
    const Scene leaning = box_scene(true);
    d = cpu_positions(leaning.meshes[1]);
    REQUIRE(antumbra_mesh_update_positions(scene.get(), box, &d) == ANTUMBRA_OK);
    REQUIRE(antumbra_mesh_get_info(scene.get(), box, &after) == ANTUMBRA_OK);
    CHECK(after.bounds_max[0] == Approx(0.85f));
    CHECK(after.bounds_max[1] == Approx(0.85f));
    CHECK(after.edge_count == before.edge_count);
    CHECK(after.flags == before.flags);
}

TEST_CASE("after a position update every technique re-renders the new shape exactly", "[mesh_update]") {
    EglContext& egl = test_gl();
    const GladGLContext& gl = egl.gl();
    Library lib{0, kLogSilent};
    lib.scan_plugins(build_plugin_dir().c_str());
    const int size = 96;
    const Camera camera = orbit_camera(box_scene(true).bounds(), 0.7, 0.45, size, size);
    const Scene old_shape = box_scene(false, camera.position()), new_shape = box_scene(true, camera.position());
    // The host draws its own (deformed) geometry; antumbra is told about it by the update.
    GBuffer gbuffer(gl, size, size);
    SceneRenderer(gl, new_shape).draw_gbuffer(gbuffer, camera);

    for (const char* name : {"shadowmap", "volumes"}) {
        for (bool from_gl_buffer : {false, true}) {
            INFO(name << (from_gl_buffer ? ", positions from a GL buffer" : ", positions from CPU memory"));
            RegisteredScene updated(lib.get(), old_shape), registered(lib.get(), new_shape);
            antumbra_technique *t = nullptr, *fresh = nullptr;
            REQUIRE(antumbra_technique_create(lib.get(), lib.plugin(name), &t) == ANTUMBRA_OK);
            REQUIRE(antumbra_technique_create(lib.get(), lib.plugin(name), &fresh) == ANTUMBRA_OK);

            const Rendered stale = render(gl, t, updated, gbuffer, camera);
            CHECK(render(gl, t, updated, gbuffer, camera).stats.cached == 1);  // the cache works ...

            antumbra_mesh_positions_desc d = cpu_positions(new_shape.meshes[1]);
            antumbra::gl::Buffer host_buffer;
            if (from_gl_buffer) {  // the host's vertex buffer: 16-byte stride, 32 bytes in
                std::vector<float> interleaved(8 + new_shape.meshes[1].positions.size() / 3 * 4, -1.0f);
                for (size_t v = 0; v < new_shape.meshes[1].positions.size() / 3; ++v)
                    for (int k = 0; k < 3; ++k) interleaved[8 + v * 4 + k] = new_shape.meshes[1].positions[v * 3 + k];
                host_buffer = antumbra::gl::make_buffer(gl);
                gl.NamedBufferData(host_buffer.get(), GLsizeiptr(interleaved.size() * 4), interleaved.data(),
                                   GL_STATIC_DRAW);
                d.positions = nullptr;
                d.gl_position_buffer = host_buffer.get();
                d.gl_position_stride = 16;
                d.gl_position_offset = 32;
            }
            REQUIRE(antumbra_mesh_update_positions(updated.get(), updated.meshes()[1], &d) == ANTUMBRA_OK);

            const Rendered now = render(gl, t, updated, gbuffer, camera);
            CHECK(now.stats.cached == 0);  // ... and the update invalidated it
            const Rendered expected = render(gl, fresh, registered, gbuffer, camera);
            CHECK(now.mask == expected.mask);
            size_t changed = 0, shadowed = 0;
            for (size_t i = 0; i < now.mask.size(); ++i) {
                changed += now.mask[i] != stale.mask[i];
                shadowed += now.mask[i] < 0.5f;
            }
            INFO(changed << " pixels changed by the update, " << shadowed << " shadowed");
            CHECK(changed > now.mask.size() / 50);
            CHECK(shadowed > 0);
            antumbra_technique_destroy(t);
            antumbra_technique_destroy(fresh);
        }
    }
}
