#include "shadow/shadow_map_2d.hpp"
#include "shadow/caster_raster_state.hpp"

#include "shadow/convex.hpp"
#include "plugin/frame_math.hpp"
#include "shadow/map_target.hpp"

#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace antumbra::shadow {

namespace {

const char* const kCasterVertex = R"(
layout(location = 0) in vec3 a_position;
uniform mat4 u_clip_from_object;   // light view_proj * model, formed in double
void main() { gl_Position = u_clip_from_object * vec4(a_position, 1.0); }
)";
const char* const kCasterFragment = "void main() {}\n";

}  // namespace

bool ShadowMap2D::build_program(const GladGLContext& gl, std::string& error) {
    if (program_) return true;
    program_ = gl::build_program(gl, {{GL_VERTEX_SHADER, kCasterVertex}, {GL_FRAGMENT_SHADER, kCasterFragment}}, "",
                                 error);
    return bool(program_);
}

bool ShadowMap2D::ensure(const GladGLContext& gl, int resolution, DepthFormat format, std::string& error) {
    if (!build_program(gl, error)) return false;
    const DepthFormatInfo& info = depth_format_info(format);
    if (texture_ && resolution == resolution_ && format == format_) return true;
    array_.reset();
    layer_ = -1;
    texture_ = gl::make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(texture_.get(), 1, info.internal_format, resolution, resolution);
    resolution_ = resolution;
    format_ = format;
    return attach(gl, error);
}

bool ShadowMap2D::use_layer(const GladGLContext& gl, std::shared_ptr<ShadowMapArray> array, int layer,
                            std::string& error) {
    if (!build_program(gl, error)) return false;
    texture_.reset();
    GLuint view = 0;
    gl.GenTextures(1, &view);  // a view needs a name that was never bound
    gl.TextureView(view, GL_TEXTURE_2D, array->texture(), depth_format_info(array->format()).internal_format, 0, 1,
                   GLuint(layer), 1);
    texture_ = gl::Texture(gl, view);
    resolution_ = array->resolution();
    format_ = array->format();
    array_ = std::move(array);
    layer_ = layer;
    return attach(gl, error);
}

bool ShadowMap2D::attach(const GladGLContext& gl, std::string& error) {
    const DepthFormatInfo& info = depth_format_info(format_);
    if (!fbo_) fbo_ = gl::make_framebuffer(gl);
    if (!attach_depth_only(gl, fbo_.get(), texture_.get())) {
        texture_.reset();
        array_.reset();
        layer_ = -1;
        error = "the shadow-map framebuffer (" + std::to_string(resolution_) + "^2) is incomplete";
        return false;
    }
    // Outside the map: the cleared depth, nothing there.
    compare_ = make_compare_sampler(gl, info.reversed ? GL_GEQUAL : GL_LEQUAL, GL_CLAMP_TO_BORDER,
                                    info.reversed ? 0.0f : 1.0f);
    return true;
}

ShadowMap2D::Counts ShadowMap2D::render(const GladGLContext& gl, const antumbra_scene_data& scene,
                                        const LightSpace& light, const BiasSettings& bias,
                                        gl::PassProfiler& profiler, const std::vector<bool>* may_cast) {
    Counts counts;
    const bool reversed = light.reversed_depth;
    begin_depth_pass(gl, fbo_.get(), resolution_, reversed);
    // An orthographic map keeps casters nearer than its near plane by clamping their depth
    // to it ("pancaking"): they still lie in front of every receiver.
    const bool ortho = light.projection == LightProjection::orthographic;
    if (ortho) gl.Enable(GL_DEPTH_CLAMP);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.UseProgram(program_.get());
    const GLint u_matrix = gl.GetUniformLocation(program_.get(), "u_clip_from_object");

    const std::vector<Plane> frustum = clip_volume_planes(light.view_proj, true, !ortho, true);
    for (uint32_t i = 0; i < scene.instance_count; ++i) {
        const antumbra_instance_data& inst = scene.instances[i];
        if (!casts_shadow(scene, inst)) continue;
        if ((may_cast && !(*may_cast)[i]) || outside(frustum, world_box(inst))) {
            ++counts.culled;
            continue;
        }
        const antumbra_mesh_data& mesh = scene.meshes[inst.mesh_index];
        apply_caster_raster(gl, caster_raster(bias, mesh.flags), reversed);
        const glm::mat4 m(light.view_proj * plugin::to_dmat4(inst.model));
        gl.UniformMatrix4fv(u_matrix, 1, GL_FALSE, glm::value_ptr(m));
        geometry_.bind(gl, mesh);
        geometry_.draw(gl, mesh, profiler);
        ++counts.drawn;
    }
    return counts;
}

void ShadowMap2D::bind_for_lookup(const GladGLContext& gl, GLuint unit) const {
    gl.BindTextureUnit(unit, texture_.get());
    gl.BindSampler(unit, compare_.get());
}

void ShadowMap2D::bind_array_for_lookup(const GladGLContext& gl, GLuint unit) const {
    gl.BindTextureUnit(unit, array_ ? array_->texture() : 0);
    gl.BindSampler(unit, compare_.get());
}

uint64_t ShadowMap2D::memory_bytes() const {
    if (!texture_) return 0;
    if (array_) return array_->memory_bytes();
    return uint64_t(resolution_) * uint64_t(resolution_) * depth_format_info(format_).bytes_per_texel;
}

}  // namespace antumbra::shadow
