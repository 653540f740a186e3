// The state guard's table drives capture, restore, names and the plugins' start state:
// every row is restored, every clip distance (0-7) included, set_default_render_state
// writes the start values, and differences name what changed.
#include <catch2/catch.hpp>

#include "gl/state.hpp"
#include "host/egl_context.hpp"

#include <algorithm>
#include <string>

using antumbra::gl::StateScope;
using antumbra::gl::StateSnapshot;

namespace {
antumbra::host::EglContext& context() {
    static antumbra::host::EglContext egl(false);
    return egl;
}
bool mentions(const std::vector<std::string>& lines, const std::string& what) {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
}
}  // namespace

TEST_CASE("every clip distance the guard captures is restored and started disabled", "[state]") {
    const GladGLContext& gl = context().gl();
    for (GLenum e = GL_CLIP_DISTANCE0; e <= GL_CLIP_DISTANCE7; ++e) gl.Enable(e);
    const StateSnapshot host = StateSnapshot::capture(gl);
    antumbra::gl::set_default_render_state(gl);
    for (GLenum e = GL_CLIP_DISTANCE0; e <= GL_CLIP_DISTANCE7; ++e) {
        INFO("GL_CLIP_DISTANCE" << (e - GL_CLIP_DISTANCE0));
        CHECK(gl.IsEnabled(e) == GL_FALSE);
    }
    const std::vector<std::string> changed = host.differences(StateSnapshot::capture(gl));
    CHECK(mentions(changed, "GL_CLIP_DISTANCE7: 1 -> 0"));
    host.restore(gl);
    for (GLenum e = GL_CLIP_DISTANCE0; e <= GL_CLIP_DISTANCE7; ++e) CHECK(gl.IsEnabled(e) == GL_TRUE);
    CHECK(host.differences(StateSnapshot::capture(gl)).empty());
    for (GLenum e = GL_CLIP_DISTANCE0; e <= GL_CLIP_DISTANCE7; ++e) gl.Disable(e);
}

TEST_CASE("restore puts back what the start state and a plugin's draws change", "[state]") {
    const GladGLContext& gl = context().gl();
    // A host state far from the start values.
    gl.Enable(GL_BLEND);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_FRONT);
    gl.DepthFunc(GL_GEQUAL);
    gl.StencilMaskSeparate(GL_BACK, 0x3C);
    gl.ClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 8);
    gl.ColorMaski(3, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    gl.DepthRangeIndexed(0, 0.25, 0.75);
    gl.Enablei(GL_SCISSOR_TEST, 0);
    GLuint buffers[2];
    gl.CreateBuffers(2, buffers);
    gl.NamedBufferData(buffers[0], 1024, nullptr, GL_STATIC_DRAW);
    gl.NamedBufferData(buffers[1], 1024, nullptr, GL_STATIC_DRAW);
    gl.BindBufferRange(GL_UNIFORM_BUFFER, 2, buffers[0], 256, 512);
    gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[1]);  // the generic point differs from slot 2
    GLuint textures[2];
    gl.CreateTextures(GL_TEXTURE_2D, 1, &textures[0]);
    gl.CreateTextures(GL_TEXTURE_CUBE_MAP, 1, &textures[1]);
    gl.ActiveTexture(GL_TEXTURE5);
    gl.BindTexture(GL_TEXTURE_2D, textures[0]);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, textures[1]);
    gl.ActiveTexture(GL_TEXTURE2);

    const StateSnapshot host = StateSnapshot::capture(gl);
    antumbra::gl::set_default_render_state(gl);
    const std::vector<std::string> changed = host.differences(StateSnapshot::capture(gl));
    for (const char* name : {"GL_CULL_FACE:", "GL_CULL_FACE_MODE:", "GL_DEPTH_FUNC:", "GL_STENCIL_BACK_WRITEMASK:",
                             "GL_CLIP_ORIGIN:", "GL_CLIP_DEPTH_MODE:", "GL_UNPACK_ALIGNMENT:", "GL_BLEND index 0:",
                             "GL_COLOR_WRITEMASK index 3:", "GL_DEPTH_RANGE index 0:", "GL_SCISSOR_TEST index 0:"}) {
        INFO(name);
        CHECK(mentions(changed, name));
    }
    // What a plugin's own draws change beyond the start state.
    gl.BindBufferBase(GL_UNIFORM_BUFFER, 2, 0);
    gl.ActiveTexture(GL_TEXTURE5);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
    gl.ActiveTexture(GL_TEXTURE0);
    const std::vector<std::string> more = host.differences(StateSnapshot::capture(gl));
    CHECK(mentions(more, "GL_UNIFORM_BUFFER_BINDING index 2: 1,256,512 -> 0,0,0"));
    CHECK(mentions(more, "GL_TEXTURE_BINDING_CUBE_MAP unit 5:"));
    CHECK(mentions(more, "GL_ACTIVE_TEXTURE:"));

    host.restore(gl);
    const std::vector<std::string> left = host.differences(StateSnapshot::capture(gl));
    for (const std::string& l : left) FAIL_CHECK("not restored: " << l);
    GLint generic = 0;
    gl.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &generic);
    CHECK(GLuint(generic) == buffers[1]);

    // Back to GL's defaults for the other tests of this binary.
    gl.BindBufferBase(GL_UNIFORM_BUFFER, 2, 0);
    gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
    gl.DeleteBuffers(2, buffers);
    gl.DeleteTextures(2, textures);
    antumbra::gl::set_default_render_state(gl);
    gl.ActiveTexture(GL_TEXTURE0);
}

TEST_CASE("the whole context's state round-trips, and the scopes differ only in size", "[state]") {
    const GladGLContext& gl = context().gl();
    const StateScope all = StateScope::everything(gl);
    CHECK(all.texture_units >= 16);
    CHECK(all.viewports >= 16);
    const StateSnapshot before = StateSnapshot::capture(gl, all);
    before.restore(gl);
    CHECK(before.differences(StateSnapshot::capture(gl, all)).empty());
    CHECK(mentions(before.differences(StateSnapshot::capture(gl)), "snapshots of different scope"));
}
