// lib/shadow's cube-map block used directly, as a technique other than cubemap (the
// hybrid's point lights) uses it: fit, fill, and the raw distance read kGlslCubeDistance
// gives. A light at the origin between a wall (x = 2) and a floor (y = -1.5): the distance
// read along a direction must be the distance to the surface it meets there, within one
// texel footprint, for every fill method; where no caster is, the far distance.
#include <catch2/catch.hpp>

#include "shadow/shadow_map_cube.hpp"

#include "harness.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace antumbra;

namespace {

// One quad (two triangles) per surface, in the library's buffer layout.
struct QuadMesh {
    gl::Buffer positions, indices;
    antumbra_mesh_data data{};
    QuadMesh(const GladGLContext& gl, const std::vector<float>& corners) {
        const uint32_t index[6] = {0, 1, 2, 0, 2, 3};
        positions = gl::make_buffer(gl);
        indices = gl::make_buffer(gl);
        gl.NamedBufferStorage(positions.get(), GLsizeiptr(corners.size() * sizeof(float)), corners.data(), 0);
        gl.NamedBufferStorage(indices.get(), sizeof index, index, 0);
        data.vertex_count = 4;
        data.triangle_count = 2;
        data.position_buffer = positions.get();
        data.index_buffer = indices.get();
        for (int a = 0; a < 3; ++a) {
            data.bounds_min[a] = std::min({corners[a], corners[3 + a], corners[6 + a], corners[9 + a]});
            data.bounds_max[a] = std::max({corners[a], corners[3 + a], corners[6 + a], corners[9 + a]});
        }
    }
};

antumbra_instance_data instance_of(const antumbra_mesh_data& mesh, uint32_t index) {
    antumbra_instance_data inst{};
    inst.mesh_index = index;
    for (int i = 0; i < 4; ++i) inst.model[i * 5] = 1.0;
    for (int a = 0; a < 3; ++a) {
        inst.world_min[a] = mesh.bounds_min[a];
        inst.world_max[a] = mesh.bounds_max[a];
    }
    return inst;
}

const char* const kReadCompute = R"(
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Result { vec2 result[]; };
uniform vec3 u_points[8];
void main() {
    uint i = gl_GlobalInvocationID.x;
    result[i] = vec2(cube_caster_distance(u_points[i]), cube_texel_footprint(u_points[i]));
}
)";

}  // namespace

TEST_CASE("the cube block read directly gives the caster distance along a direction and the texel footprint",
          "[cubemap][block]") {
    const GladGLContext& gl = shadowtest::Gl::get().gl();

    QuadMesh wall(gl, {2, -1, -1, 2, 1, -1, 2, 1, 1, 2, -1, 1});
    QuadMesh floor(gl, {-3, -1.5f, -3, 3, -1.5f, -3, 3, -1.5f, 3, -3, -1.5f, 3});
    const antumbra_mesh_data meshes[2] = {wall.data, floor.data};
    const antumbra_instance_data instances[2] = {instance_of(wall.data, 0), instance_of(floor.data, 1)};
    antumbra_scene_data scene{};
    scene.mesh_count = 2;
    scene.instance_count = 2;
    scene.meshes = meshes;
    scene.instances = instances;

    antumbra_plugin_light light{};
    light.desc.type = ANTUMBRA_LIGHT_POINT;  // at the origin, unlimited range
    const shadow::CubeLight fitted = shadow::fit_cube_light(light, shadow::shadow_scene_from(scene));
    REQUIRE_FALSE(fitted.range.empty);
    const double far_distance = fitted.range.far_plane;
    REQUIRE(far_distance > std::sqrt(3.0 * 3.0 * 2 + 1.5 * 1.5));  // the floor's far corners are inside

    // Light-relative points on the surfaces (and one where nothing is), with their distance.
    struct Probe {
        glm::vec3 point;
        double expected;
    };
    const std::vector<Probe> probes = {
        {{2.0f, 0.0f, 0.0f}, 2.0},                      // +x face centre
        {{2.0f, 0.5f, 0.25f}, std::sqrt(4.3125)},       // off centre on +x
        {{2.0f, -0.99f, 0.99f}, std::sqrt(5.9602)},     // near the wall's corner
        {{0.0f, -1.5f, 0.0f}, 1.5},                     // -y face centre
        {{1.4f, -1.5f, -1.45f}, std::sqrt(6.3125)},     // diagonal, where -y meets +x and -z
        {{-2.5f, -1.5f, 2.5f}, std::sqrt(14.75)},       // -y floor, seen past the -x/+z border
        {{0.0f, 3.0f, 0.0f}, far_distance},             // +y: nothing there
        {{0.0f, 0.3f, -3.0f}, far_distance},            // -z above the floor: nothing there
    };

    std::string error;
    gl::Program reader = gl::build_program(
        gl, {{GL_COMPUTE_SHADER, std::string(shadow::kGlslCubeDistance) + kReadCompute}}, "", error);
    INFO(error);
    REQUIRE(reader);
    std::vector<glm::vec3> points;
    for (const Probe& p : probes) points.push_back(p.point);
    gl.ProgramUniform3fv(reader.get(), gl.GetUniformLocation(reader.get(), "u_points"), GLsizei(points.size()),
                         glm::value_ptr(points[0]));
    gl::Buffer result = gl::make_buffer(gl);
    gl.NamedBufferStorage(result.get(), GLsizeiptr(probes.size() * 2 * sizeof(float)), nullptr,
                          GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);

    constexpr int kResolution = 128;
    shadow::BiasSettings no_bias;
    no_bias.mode = shadow::BiasMode::constant;
    no_bias.constant_texels = 0.0;
    for (const shadow::CubeFillMethod method : {shadow::CubeFillMethod::six_passes,
                                                shadow::CubeFillMethod::geometry_fanout,
                                                shadow::CubeFillMethod::geometry_invocations}) {
        shadow::CubeShadowMap map;
        REQUIRE(map.ensure(gl, kResolution, shadow::DepthFormat::depth32f, error));
        gl::PassProfiler profiler;
        map.render(gl, scene, fitted, no_bias, method, profiler);

        map.bind_for_distance_read(gl, reader.get(), fitted);
        gl.UseProgram(reader.get());
        gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, result.get());
        gl.DispatchCompute(GLuint(probes.size()), 1, 1);
        gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::vector<float> read(probes.size() * 2);
        gl.GetNamedBufferSubData(result.get(), 0, GLsizeiptr(read.size() * sizeof(float)), read.data());

        for (size_t i = 0; i < probes.size(); ++i) {
            const glm::dvec3 p(probes[i].point);
            const glm::dvec3 a = glm::abs(p);
            const double footprint = 2.0 * std::max({a.x, a.y, a.z}) / kResolution;
            INFO("method " << int(method) << ", point " << p.x << " " << p.y << " " << p.z << ": distance "
                           << read[2 * i] << " expected " << probes[i].expected << ", footprint " << read[2 * i + 1]);
            CHECK(read[2 * i + 1] == Approx(footprint).epsilon(1e-5));
            // The nearest texel's centre is half a texel away at most: distance changes over
            // that by half a footprint times tan(angle of incidence), under 2 for these.
            CHECK(std::abs(read[2 * i] - probes[i].expected) <= 2.0 * footprint);
        }
        // Unbind before the map goes away (the context outlives the loop's objects).
        gl.BindTextureUnit(shadow::kUnitCubeDistance, 0);
        gl.BindSampler(shadow::kUnitCubeDistance, 0);
    }
}
