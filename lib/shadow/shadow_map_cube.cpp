#include "shadow/shadow_map_cube.hpp"
#include "shadow/caster_raster_state.hpp"

#include "shadow/convex.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/map_target.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <string>

namespace antumbra::shadow {

namespace {

// Shared by every stage that projects: the face's clip position of a light-relative
// point. Negations, a copy and one subtraction: exact, hence the same in any stage.
const char* const kFaceClip = R"(
uniform float u_near;
vec4 face_clip(vec3 p, int face) {
    vec3 c = cube_face_coords(p, face);
    return vec4(c.xy, c.z - u_near, c.z);
}
)";


const char* const kSixPassVertex = R"(
uniform int u_face;
out vec3 f_position;
void main() {
    f_position = light_relative();
    gl_Position = face_clip(f_position, u_face);
}
)";

const char* const kGeometryVertex = R"(
out vec3 v_position;
void main() { v_position = light_relative(); }
)";

// Skipped only when wholly outside one clip plane of the face (clipping would have removed
// every fragment anyway), or when the face is not asked for (it keeps its clear value).
const char* const kOutsideFace = R"(
uniform int u_face_mask;
bool outside_face(vec4 a, vec4 b, vec4 c) {
    return (a.x > a.w && b.x > b.w && c.x > c.w) || (a.x < -a.w && b.x < -b.w && c.x < -c.w) ||
           (a.y > a.w && b.y > b.w && c.y > c.w) || (a.y < -a.w && b.y < -b.w && c.y < -c.w) ||
           (a.z < 0.0 && b.z < 0.0 && c.z < 0.0);
}
in vec3 v_position[];
out vec3 f_position;
void emit_to_face(int face) {
    if (((u_face_mask >> face) & 1) == 0) return;
    vec4 c0 = face_clip(v_position[0], face), c1 = face_clip(v_position[1], face), c2 = face_clip(v_position[2], face);
    if (outside_face(c0, c1, c2)) return;
    gl_Layer = face; gl_Position = c0; f_position = v_position[0]; EmitVertex();
    gl_Layer = face; gl_Position = c1; f_position = v_position[1]; EmitVertex();
    gl_Layer = face; gl_Position = c2; f_position = v_position[2]; EmitVertex();
    EndPrimitive();
}
)";

const char* const kFanoutLayout = R"(
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out;
)";
const char* const kFanoutMain = R"(
void main() {
    for (int face = 0; face < 6; ++face) emit_to_face(face);
}
)";

const char* const kInvocationsLayout = R"(
layout(triangles, invocations = 6) in;
layout(triangle_strip, max_vertices = 3) out;
)";
const char* const kInvocationsMain = R"(
void main() { emit_to_face(gl_InvocationID); }
)";

// The cube's texel in radians along a light-relative direction w: one face texel at w's
// distance along its major axis.
const char* const kCubeTexelAngle = R"(
uniform float u_texel_angle;    // 2 / resolution: one texel at a face's centre, in radians
float texel_angle_along(vec3 w) {
    vec3 a = abs(w);
    return u_texel_angle * max(a.x, max(a.y, a.z));
}
)";

// The pass names of the geometry-shader fills, by the faces they draw (static: the
// profiler keeps the pointer).
const char* geometry_pass_name(CubeFillMethod method, CubeFaceMask faces) {
    static const std::array<std::array<std::string, 64>, 2> kNames = [] {
        std::array<std::array<std::string, 64>, 2> names;
        for (CubeFaceMask m = 0; m < 64; ++m) {
            names[0][m] = "cube_fanout" + cube_face_list(m);
            names[1][m] = "cube_invocations" + cube_face_list(m);
        }
        return names;
    }();
    return kNames[method == CubeFillMethod::geometry_fanout ? 0 : 1][faces & kAllCubeFaces].c_str();
}

}  // namespace

const char* const kGlslLightRelativePosition = R"(
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_from_object;  // translate(-light) * model, formed in double
vec3 light_relative() {
    precise vec3 p = (u_light_from_object * vec4(a_position, 1.0)).xyz;
    return p;
}
)";

// Distance is not affine across a triangle in window space, so it is computed per
// fragment (and polygon offset, which applies to rasterised depth only, is emulated).
// Unlike depth, distance curves even over a plane facing the light: around its nearest
// point the slope is zero and a receiver one texel off lies d * 2 / resolution^2 farther
// (diagonally twice that), which u_curvature adds.
//
// The slope is also taken from the triangle's plane, exactly, one texel further out: near
// grazing incidence (a light 1e-3 above a large floor) distance grows like 1 / cos of the
// angle to the plane's normal, so the next texel out lies many times farther than the
// 2x2-quad difference says, and the floor shadows itself in a band over all of it.
const char* const kGlslDistanceFragment = R"(
in vec3 f_position;
uniform float u_far;
uniform float u_offset_factor;  // times the stored value's slope per texel
uniform float u_offset_units;   // in stored units
uniform float u_curvature;      // relative
void main() {
    float len = length(f_position);
    float d = len / u_far;
    float slope = max(abs(dFdx(d)), abs(dFdy(d)));
    vec3 normal = cross(dFdx(f_position), dFdy(f_position));
    if (u_offset_factor > 0.0 && len > 0.0 && dot(normal, normal) > 0.0) {
        vec3 w = f_position / len;
        float cos_phi = abs(dot(normalize(normal), w));                  // ray against the plane's normal
        float texel = texel_angle_along(w);                               // this direction's texel, radians
        float phi_next = min(acos(clamp(cos_phi, 0.0, 1.0)) + texel, 1.5707);
        float next = len * cos_phi / max(cos(phi_next), 1e-7);           // the plane one texel further out
        slope = max(slope, (next - len) / u_far);
    }
    gl_FragDepth = clamp(d * (1.0 + u_curvature) + u_offset_factor * slope + u_offset_units, 0.0, 1.0);
}
)";

const char* const kGlslCubeFaceCoords = R"(
vec3 cube_face_coords(vec3 p, int face) {
    if (face == 0) return vec3(-p.z, -p.y, p.x);
    if (face == 1) return vec3(p.z, -p.y, -p.x);
    if (face == 2) return vec3(p.x, p.z, p.y);
    if (face == 3) return vec3(p.x, -p.z, -p.y);
    if (face == 4) return vec3(p.x, -p.y, p.z);
    return vec3(-p.x, -p.y, -p.z);
}
int cube_face_of(vec3 p) {
    vec3 a = abs(p);
    if (a.x >= a.y && a.x >= a.z) return p.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z) return p.y >= 0.0 ? 2 : 3;
    return p.z >= 0.0 ? 4 : 5;
}
)";

const char* const kGlslCubeDistance = R"(
layout(binding = 3) uniform samplerCube u_cube_distance;  // nearest, no comparison
uniform float u_cube_distance_far;                        // stored value = distance / far
uniform float u_cube_distance_resolution;                 // per face
float cube_caster_distance(vec3 p) { return texture(u_cube_distance, p).r * u_cube_distance_far; }
// A face texel spans 2 / resolution on the face plane at unit distance along its axis.
float cube_texel_footprint(vec3 p) {
    vec3 a = abs(p);
    return 2.0 * max(a.x, max(a.y, a.z)) / u_cube_distance_resolution;
}
)";

CubeLight fit_cube_light(const antumbra_plugin_light& light, const ShadowScene& scene) {
    CubeLight fitted;
    fitted.position = glm::dvec3(light.desc.position[0], light.desc.position[1], light.desc.position[2]);
    fitted.range = fit_point(scene, fitted.position, light.desc.range, 1e-6);
    return fitted;
}

bool CubeShadowMap::build_programs(const GladGLContext& gl, std::string& error) {
    if (programs_[0]) return true;
    programs_[0] = gl::build_program(
        gl, {{GL_VERTEX_SHADER, std::string(kGlslCubeFaceCoords) + kFaceClip + kGlslLightRelativePosition + kSixPassVertex},
             {GL_FRAGMENT_SHADER, std::string(kCubeTexelAngle) + kGlslDistanceFragment}},
        "", error);
    if (!programs_[0]) return false;
    const std::string vertex = std::string(kGlslLightRelativePosition) + kGeometryVertex;
    const std::string fanout = std::string(kFanoutLayout) + kGlslCubeFaceCoords + kFaceClip + kOutsideFace + kFanoutMain;
    const std::string invocations = std::string(kInvocationsLayout) + kGlslCubeFaceCoords + kFaceClip + kOutsideFace + kInvocationsMain;
    programs_[1] = gl::build_program(gl, {{GL_VERTEX_SHADER, vertex}, {GL_GEOMETRY_SHADER, fanout},
                                          {GL_FRAGMENT_SHADER, std::string(kCubeTexelAngle) + kGlslDistanceFragment}},
                                     "", error);
    if (programs_[1])
        programs_[2] = gl::build_program(gl, {{GL_VERTEX_SHADER, vertex}, {GL_GEOMETRY_SHADER, invocations},
                                              {GL_FRAGMENT_SHADER, std::string(kCubeTexelAngle) + kGlslDistanceFragment}},
                                         "", error);
    if (!programs_[1] || !programs_[2]) {
        for (auto& p : programs_) p.reset();
        return false;
    }
    return true;
}

bool CubeShadowMap::ensure(const GladGLContext& gl, int resolution, DepthFormat format, std::string& error) {
    if (!build_programs(gl, error)) return false;
    if (texture_ && resolution == resolution_ && format == format_) return true;
    const DepthFormatInfo& info = depth_format_info(format);
    array_.reset();
    layer_ = -1;
    texture_ = gl::make_texture(gl, GL_TEXTURE_CUBE_MAP);
    gl.TextureStorage2D(texture_.get(), 1, info.internal_format, resolution, resolution);
    resolution_ = resolution;
    format_ = format;
    return make_views(gl, texture_.get(), 0, error);
}

bool CubeShadowMap::use_layer(const GladGLContext& gl, std::shared_ptr<CubeMapArray> array, int layer,
                              bool keep_texels, std::string& error) {
    if (!build_programs(gl, error)) return false;
    const int first_face = 6 * layer;
    if (keep_texels && texture_)
        gl.CopyImageSubData(texture_.get(), GL_TEXTURE_CUBE_MAP, 0, 0, 0, 0, array->texture(),
                            GL_TEXTURE_CUBE_MAP_ARRAY, 0, 0, 0, first_face, resolution_, resolution_, 6);
    // A view needs a name that was never bound.
    GLuint view = 0;
    gl.GenTextures(1, &view);
    gl.TextureView(view, GL_TEXTURE_CUBE_MAP, array->texture(), depth_format_info(array->format()).internal_format, 0,
                   1, GLuint(first_face), 6);
    texture_ = gl::Texture(gl, view);
    resolution_ = array->resolution();
    format_ = array->format();
    const GLuint storage = array->texture();
    array_ = std::move(array);
    layer_ = layer;
    return make_views(gl, storage, first_face, error);
}

bool CubeShadowMap::make_views(const GladGLContext& gl, GLuint storage, int first_face, std::string& error) {
    const DepthFormatInfo& info = depth_format_info(format_);
    if (!fbo_) fbo_ = gl::make_framebuffer(gl);
    if (!attach_depth_only(gl, fbo_.get(), texture_.get())) {
        texture_.reset();
        face_array_.reset();
        array_.reset();
        layer_ = -1;
        error = "the cube-map framebuffer (6 x " + std::to_string(resolution_) + "^2) is incomplete";
        return false;
    }
    // The six faces as layers (a name never bound, as glTextureView requires).
    GLuint view = 0;
    gl.GenTextures(1, &view);
    gl.TextureView(view, GL_TEXTURE_2D_ARRAY, storage, info.internal_format, 0, 1, GLuint(first_face), 6);
    face_array_ = gl::Texture(gl, view);
    if (!nearest_) nearest_ = make_nearest_sampler(gl);
    return true;
}

void CubeShadowMap::bind_array_for_lookup(const GladGLContext& gl, GLuint unit) const {
    gl.BindTextureUnit(unit, array_ ? array_->texture() : 0);
    gl.BindSampler(unit, nearest_.get());
}

void draw_distance_caster(const GladGLContext& gl, GLuint program, CasterGeometry& geometry,
                          const antumbra_scene_data& scene, const antumbra_instance_data& inst,
                          const glm::dvec3& light_position, const BiasSettings& bias, DepthFormat format,
                          gl::PassProfiler& profiler) {
    const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
    const CasterRaster raster = caster_raster(bias, mesh.flags);
    // The offset is applied in the shader (distance, not window depth), so only the culling here.
    apply_caster_culling(gl, raster);
    const double step = depth_format_info(format).resolution;
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_offset_factor"), float(raster.offset_factor));
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_offset_units"), float(raster.offset_units * step));
    glm::dmat4 light_from_world(1.0);
    light_from_world[3] = glm::dvec4(-light_position, 1.0);
    const glm::mat4 m(light_from_world * plugin::to_dmat4(inst.model));
    gl.ProgramUniformMatrix4fv(program, gl.GetUniformLocation(program, "u_light_from_object"), 1, GL_FALSE,
                               glm::value_ptr(m));
    geometry.bind(gl, mesh);
    geometry.draw(gl, mesh, profiler);
}

void CubeShadowMap::draw_instance(const GladGLContext& gl, GLuint program, const antumbra_scene_data& scene,
                                  const antumbra_instance_data& inst, const CubeLight& light,
                                  const BiasSettings& bias, gl::PassProfiler& profiler) {
    draw_distance_caster(gl, program, geometry_, scene, inst, light.position, bias, format_, profiler);
}

void CubeShadowMap::render(const GladGLContext& gl, const antumbra_scene_data& scene, const CubeLight& light,
                           const BiasSettings& bias, CubeFillMethod method, gl::PassProfiler& profiler,
                           CubeFaceMask faces, const std::vector<bool>* may_cast, const HorizonPlane* band) {
    render_faces(gl, scene, light, bias, method, profiler, faces, may_cast);
    band_drawn_ = false;
    std::string error;
    if (band && band_.ensure(gl, resolution_, format_, error)) {
        band_.render(gl, scene, light.position, light.range, *band, bias, drawn_casters(scene, light, may_cast),
                     profiler);
        band_drawn_ = true;
    } else {
        band_.release();  // only lights near a receiver pay for its texels
    }
}

// Instances entirely beyond the far distance would only write 1 over 1: skipped by every
// method alike, and by the band.
std::vector<const antumbra_instance_data*> CubeShadowMap::drawn_casters(const antumbra_scene_data& scene,
                                                                       const CubeLight& light,
                                                                       const std::vector<bool>* may_cast) {
    std::vector<const antumbra_instance_data*> casters = cube_casters(scene, light);
    if (may_cast)
        casters.erase(std::remove_if(casters.begin(), casters.end(),
                                     [&](const antumbra_instance_data* inst) {
                                         return !(*may_cast)[size_t(inst - scene.instances)];
                                     }),
                      casters.end());
    return casters;
}

void CubeShadowMap::set_band_for_lookup(const GladGLContext& gl, GLuint program) const {
    if (band_drawn_) band_.bind_for_lookup(gl, program);
}

void CubeShadowMap::render_faces(const GladGLContext& gl, const antumbra_scene_data& scene, const CubeLight& light,
                                 const BiasSettings& bias, CubeFillMethod method, gl::PassProfiler& profiler,
                                 CubeFaceMask faces, const std::vector<bool>* may_cast) {
    const GLuint program = programs_[size_t(method)].get();
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get());
    gl.ViewportIndexedf(0, 0.0f, 0.0f, float(resolution_), float(resolution_));
    gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.UseProgram(program);
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_near"), float(light.range.near_plane));
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_far"), float(light.range.far_plane));
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_curvature"), float(curvature_allowance()));
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_texel_angle"), float(2.0 / double(resolution_)));
    const GLfloat clear = 1.0f;  // the far distance: nothing there

    const std::vector<const antumbra_instance_data*> casters = drawn_casters(scene, light, may_cast);
    faces &= kAllCubeFaces;

    if (method == CubeFillMethod::six_passes) {
        static const char* const kFaceNames[6] = {"cube_face_+x", "cube_face_-x", "cube_face_+y",
                                                  "cube_face_-y", "cube_face_+z", "cube_face_-z"};
        for (int face = 0; face < 6; ++face) {
            const bool drawn = faces & (1u << face);
            if (drawn) profiler.begin_pass(kFaceNames[face]);
            gl.NamedFramebufferTextureLayer(fbo_.get(), GL_DEPTH_ATTACHMENT, texture_.get(), 0, face);
            gl.ClearNamedFramebufferfv(fbo_.get(), GL_DEPTH, 0, &clear);
            if (!drawn) continue;
            gl.ProgramUniform1i(program, gl.GetUniformLocation(program, "u_face"), face);
            const std::vector<Plane> planes = cube_face_planes(face, light);
            for (const antumbra_instance_data* inst : casters) {
                if (!cube_face_may_touch(planes, *inst, light)) continue;
                draw_instance(gl, program, scene, *inst, light, bias, profiler);
            }
            profiler.end_pass();
        }
        // Leave the whole cube attached (layered), as the other methods expect.
        gl.NamedFramebufferTexture(fbo_.get(), GL_DEPTH_ATTACHMENT, texture_.get(), 0);
        return;
    }
    gl.ClearNamedFramebufferfv(fbo_.get(), GL_DEPTH, 0, &clear);
    if (!faces) return;
    profiler.begin_pass(geometry_pass_name(method, faces));
    gl.ProgramUniform1i(program, gl.GetUniformLocation(program, "u_face_mask"), int(faces));
    // With faces left out, an instance that touches none of the others is not drawn at all:
    // the geometry shader would emit none of its triangles (each lies outside a plane of
    // every face asked for).
    std::vector<std::vector<Plane>> asked;
    if (faces != kAllCubeFaces)
        for (int face = 0; face < 6; ++face)
            if (faces & (1u << face)) asked.push_back(cube_face_planes(face, light));
    for (const antumbra_instance_data* inst : casters) {
        const bool touches = asked.empty() || std::any_of(asked.begin(), asked.end(), [&](const auto& planes) {
                                 return cube_face_may_touch(planes, *inst, light);
                             });
        if (touches) draw_instance(gl, program, scene, *inst, light, bias, profiler);
    }
    profiler.end_pass();
}

void CubeShadowMap::bind_for_lookup(const GladGLContext& gl, GLuint unit) const {
    gl.BindTextureUnit(unit, texture_.get());
    gl.BindSampler(unit, nearest_.get());
}

void CubeShadowMap::bind_for_distance_read(const GladGLContext& gl, GLuint program, const CubeLight& light) const {
    gl.BindTextureUnit(kUnitCubeDistance, texture_.get());
    gl.BindSampler(kUnitCubeDistance, nearest_.get());
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_cube_distance_far"), float(light.range.far_plane));
    gl.ProgramUniform1f(program, gl.GetUniformLocation(program, "u_cube_distance_resolution"), float(resolution_));
}

double distance_curvature_allowance(int resolution) { return 4.0 / (double(resolution) * double(resolution)); }

double CubeShadowMap::curvature_allowance() const { return distance_curvature_allowance(resolution_); }

glm::dvec2 CubeShadowMap::stored_distance_constant_bias() const {
    BiasSettings constant;
    constant.mode = BiasMode::constant;
    const double units = caster_raster(constant, 0).offset_units * depth_format_info(format_).resolution;
    return {1.0 + double(float(curvature_allowance())), units};
}

uint64_t CubeShadowMap::memory_bytes() const {
    if (!texture_) return 0;
    if (array_) return array_->memory_bytes() + band_.memory_bytes();
    return 6ull * uint64_t(resolution_) * uint64_t(resolution_) * depth_format_info(format_).bytes_per_texel +
           band_.memory_bytes();
}

}  // namespace antumbra::shadow
