#include "shadow/horizon_band.hpp"

#include "shadow/caster_raster_state.hpp"
#include "shadow/convex.hpp"
#include "shadow/map_target.hpp"
#include "shadow/cube_face_culling.hpp"
#include "shadow/shadow_map_cube.hpp"

#include "plugin/frame_math.hpp"

#include "gl/shader.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::shadow {

const char* const kGlslHorizonBandVariant = "#define SHADOW_HORIZON_BAND 1\n";

namespace {

// Layer k's clip position of a light-relative point: (side_k, normal / tan(half), forward_k)
// as x, y, w, near-clipped as the cube's faces are. Its texel (i, j) is the ray the header
// gives.
const char* const kBandVertex = R"(
uniform vec3 u_forward, u_side, u_normal;
uniform float u_inverse_half_tan;
uniform float u_near;
out vec3 f_position;
void main() {
    f_position = light_relative();
    float w = dot(f_position, u_forward);
    gl_Position = vec4(dot(f_position, u_side), dot(f_position, u_normal) * u_inverse_half_tan, w - u_near, w);
}
)";

// One band row in radians: the slope term of the distance fill steps one row out, the
// band's finest step (a row is the band's smallest texel; its columns are the cube's).
const char* const kBandTexelAngle = R"(
uniform float u_texel_angle;
float texel_angle_along(vec3 w) { return u_texel_angle; }
)";

double half_angle(int cube_resolution) { return kBandHalfTexels * 2.0 / double(cube_resolution); }

// Receiving triangles on one plane.
struct PlaneGroup {
    glm::dvec3 normal;  // unit, towards the light
    double height;      // the light's distance from the plane
    double offset;      // dot(normal, a point of the plane)
    double area = 0.0;
    double farthest = 0.0;  // of its vertices from the light
};

}  // namespace

std::optional<HorizonPlane> nearest_grazing_plane(const antumbra_scene_data& scene, const glm::dvec3& light,
                                                  double range, int cube_resolution) {
    const double sin_half = std::sin(half_angle(cube_resolution));
    // The largest triangles first, so a floor's groups form before any small facet's; a
    // triangle on none of the first kMaxGroups planes is left out (bounded work on a model
    // of many small facets, whose planes could not qualify anyway).
    constexpr size_t kMaxGroups = 16;
    struct Candidate {
        glm::dvec3 normal;
        double height, offset, area, farthest;
    };
    std::vector<Candidate> candidates;
    std::vector<glm::dvec3> world;
    bool any_receives = false;
    for (uint32_t k = 0; k < scene.instance_count; ++k)
        any_receives |= !(scene.instances[k].flags & ANTUMBRA_INSTANCE_NO_RECEIVE);
    for (uint32_t k = 0; k < scene.instance_count; ++k) {
        const antumbra_instance_data& inst = scene.instances[k];
        // As ShadowScene: every instance receives when none is marked as receiving.
        if (any_receives && (inst.flags & ANTUMBRA_INSTANCE_NO_RECEIVE)) continue;
        const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
        if (!mesh.positions || !mesh.indices || mesh.triangle_count == 0) continue;
        if (range > 0.0) {
            glm::dvec3 nearest;
            for (int a = 0; a < 3; ++a) nearest[a] = std::clamp(light[a], inst.world_min[a], inst.world_max[a]);
            if (glm::length(nearest - light) > range) continue;
        }
        const glm::dmat4 model = plugin::to_dmat4(inst.model);
        world.resize(mesh.vertex_count);
        for (uint32_t v = 0; v < mesh.vertex_count; ++v) {
            const float* p = mesh.positions + 3 * size_t(v);
            world[v] = glm::dvec3(model * glm::dvec4(p[0], p[1], p[2], 1.0));
        }
        for (uint32_t t = 0; t < mesh.triangle_count; ++t) {
            const uint32_t* i = mesh.indices + 3 * size_t(t);
            if (i[0] >= mesh.vertex_count || i[1] >= mesh.vertex_count || i[2] >= mesh.vertex_count) continue;
            const glm::dvec3 &a = world[i[0]], &b = world[i[1]], &c = world[i[2]];
            glm::dvec3 n = glm::cross(b - a, c - a);
            const double twice_area = glm::length(n);
            if (!(twice_area > 0.0) || !std::isfinite(twice_area)) continue;
            n /= twice_area;
            double h = glm::dot(n, light - a);
            if (h < 0.0) {
                n = -n;
                h = -h;
            }
            const double farthest =
                std::max({glm::length(a - light), glm::length(b - light), glm::length(c - light)});
            // Some of it must lie within the band's elevation below the light's horizon.
            if (!(h > 0.0) || h >= sin_half * farthest) continue;
            candidates.push_back({n, h, glm::dot(n, a), 0.5 * twice_area, farthest});
        }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.area > y.area; });
    std::vector<PlaneGroup> groups;
    for (const Candidate& c : candidates) {
        PlaneGroup* group = nullptr;
        for (PlaneGroup& g : groups)
            // The same plane: normals within 1e-5 rad, offsets within 1e-6 of the distance
            // (the float positions of one flat mesh, transformed in double).
            if (glm::dot(g.normal, c.normal) > 1.0 - 5e-11 &&
                std::abs(g.offset - c.offset) <= 1e-6 * std::max(1.0, c.farthest)) {
                group = &g;
                break;
            }
        if (!group) {
            if (groups.size() == kMaxGroups) continue;
            groups.push_back({c.normal, c.height, c.offset});
            group = &groups.back();
        }
        group->area += c.area;
        group->farthest = std::max(group->farthest, c.farthest);
    }
    const PlaneGroup* best = nullptr;
    const double min_span = kBandMinSpanTexels * 2.0 / double(cube_resolution);
    for (const PlaneGroup& g : groups) {
        const double extent = std::sqrt(g.area);
        if (g.height >= sin_half * extent) continue;  // not near for its size
        // A facet whose plane happens to pass near the light (a curved model's silhouette) is
        // seen across a few texels at most, which the cube resolves; a receiver the band is for
        // spans many texels of the horizon.
        if (extent < min_span * g.farthest) continue;
        if (!best || g.height / extent < best->height / std::sqrt(best->area)) best = &g;
    }
    if (!best) return std::nullopt;
    return HorizonPlane{best->normal, best->height};
}

bool HorizonBandMap::build_program(const GladGLContext& gl, std::string& error) {
    if (program_) return true;
    program_ = gl::build_program(
        gl, {{GL_VERTEX_SHADER, std::string(kGlslLightRelativePosition) + kBandVertex},
             {GL_FRAGMENT_SHADER, std::string(kBandTexelAngle) + kGlslDistanceFragment}},
        "", error);
    return bool(program_);
}

bool HorizonBandMap::ensure(const GladGLContext& gl, int cube_resolution, DepthFormat format, std::string& error) {
    if (!build_program(gl, error)) return false;
    if (texture_ && cube_resolution == columns_ && format == format_) return true;
    const DepthFormatInfo& info = depth_format_info(format);
    texture_ = gl::make_texture(gl, GL_TEXTURE_2D_ARRAY);
    gl.TextureStorage3D(texture_.get(), 1, info.internal_format, cube_resolution, kBandRows, 4);
    if (!fbo_) fbo_ = gl::make_framebuffer(gl);
    gl.NamedFramebufferTextureLayer(fbo_.get(), GL_DEPTH_ATTACHMENT, texture_.get(), 0, 0);
    gl.NamedFramebufferDrawBuffer(fbo_.get(), GL_NONE);
    gl.NamedFramebufferReadBuffer(fbo_.get(), GL_NONE);
    if (gl.CheckNamedFramebufferStatus(fbo_.get(), GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        texture_.reset();
        error = "the horizon-band framebuffer (4 x " + std::to_string(cube_resolution) + " x " +
                std::to_string(kBandRows) + ") is incomplete";
        return false;
    }
    nearest_ = make_nearest_sampler(gl);
    columns_ = cube_resolution;
    format_ = format;
    return true;
}

double HorizonBandMap::half_tan() const { return std::tan(half_angle(columns_)); }

void HorizonBandMap::render(const GladGLContext& gl, const antumbra_scene_data& scene, const glm::dvec3& position,
                            const CubeRange& range, const HorizonPlane& plane, const BiasSettings& bias,
                            const std::vector<const antumbra_instance_data*>& casters, gl::PassProfiler& profiler) {
    // The plane's tangent axes: u along the world axis least aligned with the normal.
    normal_ = glm::normalize(plane.normal);
    const glm::dvec3 a = glm::abs(normal_);
    const glm::dvec3 pick = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                            : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
    u_ = glm::normalize(glm::cross(pick, normal_));
    v_ = glm::cross(normal_, u_);

    const GLuint program = program_.get();
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get());
    gl.ViewportIndexedf(0, 0.0f, 0.0f, float(columns_), float(kBandRows));
    gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl.Disablei(GL_SCISSOR_TEST, 0);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.UseProgram(program);
    auto set = [&](const char* name, double value) {
        gl.ProgramUniform1f(program, gl.GetUniformLocation(program, name), float(value));
    };
    auto set3 = [&](const char* name, const glm::dvec3& v) {
        gl.ProgramUniform3f(program, gl.GetUniformLocation(program, name), float(v.x), float(v.y), float(v.z));
    };
    set("u_near", range.near_plane);
    set("u_far", range.far_plane);
    set("u_curvature", distance_curvature_allowance(columns_));
    set("u_texel_angle", 2.0 * half_angle(columns_) / kBandRows);
    set("u_inverse_half_tan", 1.0 / half_tan());
    set3("u_normal", normal_);
    const GLfloat clear = 1.0f;  // the far distance: nothing there
    static const char* const kLayerNames[4] = {"horizon_band_0", "horizon_band_1", "horizon_band_2",
                                               "horizon_band_3"};
    // Layer k: forward R^k u, side R^k v (R a quarter turn about the normal).
    const glm::dvec3 forward[4] = {u_, v_, -u_, -v_};
    const glm::dvec3 side[4] = {v_, -u_, -v_, u_};
    for (int layer = 0; layer < 4; ++layer) {
        profiler.begin_pass(kLayerNames[layer]);
        gl.NamedFramebufferTextureLayer(fbo_.get(), GL_DEPTH_ATTACHMENT, texture_.get(), 0, layer);
        gl.ClearNamedFramebufferfv(fbo_.get(), GL_DEPTH, 0, &clear);
        set3("u_forward", forward[layer]);
        set3("u_side", side[layer]);
        // An instance wholly outside one plane of the layer's frustum (most of a scene: the
        // band is a few texels thin) draws nothing into it and is skipped, as the cube's
        // faces skip theirs.
        const std::vector<Plane> planes = clip_volume_planes(
            layer_clip_from_world(forward[layer], side[layer], position, range.near_plane), true, true, false);
        CubeLight light;
        light.position = position;
        light.range = range;
        for (const antumbra_instance_data* inst : casters)
            if (cube_face_may_touch(planes, *inst, light))
                draw_distance_caster(gl, program, geometry_, scene, *inst, position, bias, format_, profiler);
        profiler.end_pass();
    }
}

glm::dmat4 HorizonBandMap::layer_clip_from_world(const glm::dvec3& forward, const glm::dvec3& side,
                                                 const glm::dvec3& light, double near_plane) const {
    // Rows: kBandVertex's clip x, y, z, w of a world point (glm is column-major: m[col][row]).
    const glm::dvec3 rows[4] = {side, normal_ / half_tan(), forward, forward};
    const double offsets[4] = {0.0, 0.0, -near_plane, 0.0};
    glm::dmat4 m(0.0);
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c];
        m[3][r] = -glm::dot(rows[r], light) + offsets[r];
    }
    return m;
}

void HorizonBandMap::bind_for_lookup(const GladGLContext& gl, GLuint program) const {
    gl.BindTextureUnit(kUnitHorizonBand, texture_.get());
    gl.BindSampler(kUnitHorizonBand, nearest_.get());
    plugin::set_uniform(gl, program, "u_band_normal", normal_);
    plugin::set_uniform(gl, program, "u_band_u", u_);
    plugin::set_uniform(gl, program, "u_band_v", v_);
    plugin::set_uniform(gl, program, "u_band_half_tan", half_tan());
    plugin::set_uniform(gl, program, "u_band_columns", double(columns_));
}

uint64_t HorizonBandMap::memory_bytes() const {
    if (!texture_) return 0;
    return 4ull * uint64_t(columns_) * uint64_t(kBandRows) * depth_format_info(format_).bytes_per_texel;
}

}  // namespace antumbra::shadow
