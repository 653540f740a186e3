#include "shadow/reach_fill.hpp"

#include "gl/shader.hpp"

namespace antumbra::shadow {

namespace {

std::string fragment_source() {
    std::string s = plugin::kGlslScreenFrame;
    for (int i = 0; i < kMaxReachFillOutputs; ++i)
        s += "layout(location = " + std::to_string(i) + ") out vec4 o_visibility_" + std::to_string(i) + ";\n";
    s += "void main() {\n"
         "    vec4 v = vec4(is_background(scene_depth(ivec2(gl_FragCoord.xy))) ? 1.0 : 0.0, 0.0, 0.0, 1.0);\n";
    for (int i = 0; i < kMaxReachFillOutputs; ++i) s += "    o_visibility_" + std::to_string(i) + " = v;\n";
    return s + "}\n";
}

}  // namespace

bool ReachFill::draw(const GladGLContext& gl, const antumbra_plugin_frame& frame, std::string& error) {
    if (!program_) {
        program_ = gl::build_program(gl, {{GL_VERTEX_SHADER, gl::kFullscreenVertexShader},
                                          {GL_FRAGMENT_SHADER, fragment_source()}},
                                     "", error);
        if (!program_) return false;
    }
    if (!empty_vao_) empty_vao_ = gl::make_vertex_array(gl);
    frame_.bind(gl, program_.get(), frame);
    gl.UseProgram(program_.get());
    gl.BindVertexArray(empty_vao_.get());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    return true;
}

bool ReachFill::draw_outside(const GladGLContext& gl, const antumbra_plugin_frame& frame, const PixelRect& rect,
                             int& draws, std::string& error) {
    const int32_t* vp = frame.viewport;
    const int vx1 = vp[0] + vp[2], vy1 = vp[1] + vp[3];
    const int rx1 = rect.x + rect.width, ry1 = rect.y + rect.height;
    // Below and above the rectangle across the viewport, then left and right of it.
    const PixelRect bands[4] = {rect.empty() ? PixelRect{vp[0], vp[1], vp[2], vp[3]}
                                             : PixelRect{vp[0], vp[1], vp[2], rect.y - vp[1]},
                                rect.empty() ? PixelRect{} : PixelRect{vp[0], ry1, vp[2], vy1 - ry1},
                                rect.empty() ? PixelRect{} : PixelRect{vp[0], rect.y, rect.x - vp[0], rect.height},
                                rect.empty() ? PixelRect{} : PixelRect{rx1, rect.y, vx1 - rx1, rect.height}};
    for (const PixelRect& band : bands) {
        if (band.empty()) continue;
        gl.ScissorIndexed(0, band.x, band.y, band.width, band.height);
        if (!draw(gl, frame, error)) return false;
        ++draws;
    }
    return true;
}

}  // namespace antumbra::shadow
