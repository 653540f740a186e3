#include "shadow/caster_spheres.hpp"

#include "shadow/caster_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace antumbra::shadow {

const char* const kGlslCasterReach = R"(
uniform vec4 u_reach_light;           // view-space centre, radius
uniform vec4 u_reach_casters[32];     // view-space centre, radius (kMaxReachCasters)
uniform int u_reach_caster_count;
uniform float u_reach_offset;         // world offset per unit distance from the light

// The hull of p and the light's ball (c, R) is the union over s in [0, 1] of the balls of
// radius s R about p + s (c - p); a caster sphere (b, r) meets it when the convex
// f(s) = |b - p - s (c - p)| - s R falls below r somewhere on [0, 1]. Its minimum: with
// L = |c - p|, t0 the projection of b - p on c - p and h the distance off that line,
// f' = 0 at s = t0 + R h / (L sqrt(L^2 - R^2)), clamped to [0, 1].
bool in_casters_reach(vec3 p) {
    vec3 v = u_reach_light.xyz - p;
    float L = length(v), R = u_reach_light.w;
    if (!(L > R)) return true;  // p within the light's ball: anything may come between
    float slack = u_reach_offset * (L + R);
    for (int j = 0; j < u_reach_caster_count; ++j) {
        vec3 a = u_reach_casters[j].xyz - p;
        float t0 = dot(a, v) / (L * L);
        float h = length(a - t0 * v);
        float s = clamp(t0 + R * h / (L * sqrt(L * L - R * R)), 0.0, 1.0);
        if (length(a - s * v) - s * R < u_reach_casters[j].w + slack) return true;
    }
    return false;
}
)";

void set_caster_reach(const GladGLContext& gl, GLuint program, const antumbra_scene_data& scene,
                      const std::vector<bool>& may_cast, const CasterReach& reach, const glm::dmat4& camera_view) {
    std::vector<Box> boxes;
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        if (!casts_shadow(scene, inst)) continue;
        if (!may_cast.empty() && (i >= may_cast.size() || !may_cast[i])) continue;
        const Box box = world_box(inst);
        if (!box.empty()) boxes.push_back(box);
    }
    if (boxes.size() > size_t(kMaxReachCasters)) {
        Box all;
        for (const Box& b : boxes) all.add(b);
        boxes = {all};
    }
    // A view matrix may scale: distances scale by its largest axis (rigid: 1).
    const glm::dmat3 linear(camera_view);
    const double scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
    std::vector<glm::vec4> spheres;
    for (const Box& b : boxes) {
        const glm::dvec3 c = glm::dvec3(camera_view * glm::dvec4(b.center(), 1.0));
        // Rounded up a little: the test runs in float.
        spheres.emplace_back(glm::vec3(c), float(0.5 * glm::length(b.max - b.min) * scale * 1.001 + 1e-6));
    }
    const glm::dvec3 light = glm::dvec3(camera_view * glm::dvec4(reach.light_centre, 1.0));
    gl.ProgramUniform4f(program, gl.GetUniformLocation(program, "u_reach_light"), float(light.x), float(light.y),
                        float(light.z), float(reach.light_radius * scale * 1.001));
    if (!spheres.empty())
        gl.ProgramUniform4fv(program, gl.GetUniformLocation(program, "u_reach_casters"), GLsizei(spheres.size()),
                             &spheres[0].x);
    gl.ProgramUniform1i(program, gl.GetUniformLocation(program, "u_reach_caster_count"), GLint(spheres.size()));
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_reach_offset"), float(reach.offset_per_distance * 1.5));
}

}  // namespace antumbra::shadow
