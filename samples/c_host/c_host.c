/*
 * A complete antumbra host in C99: an EGL surfaceless OpenGL 4.5 context, the host's own
 * depth and output textures, one plane and one box registered as the scene, the `none`
 * plugin loaded from the default folder, one render, and a check of what it wrote.
 * Exit status 0 when every covered pixel reads 1 (lit), as `none` promises.
 *
 *   antumbra-c-host [PLUGIN_FOLDER]
 */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <antumbra/antumbra.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SIZE 64

static antumbra_proc get_proc(void* user, const char* name) {
    (void)user;
    return (antumbra_proc)eglGetProcAddress(name);
}

static void on_log(void* user, antumbra_log_level level, const char* message) {
    (void)user;
    if (level >= ANTUMBRA_LOG_WARNING) fprintf(stderr, "antumbra: %s\n", message);
}

static int fail(antumbra_context* ctx, antumbra_status st, const char* what) {
    fprintf(stderr, "%s failed: %s: %s\n", what, antumbra_status_name(st), antumbra_get_error_message(ctx));
    return 1;
}

static int make_gl_context(void) {
    static const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLDisplay dpy = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL)
                                 : EGL_NO_DISPLAY;
    EGLContext ctx;
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL) || !eglBindAPI(EGL_OPENGL_API)) return 0;
    ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    return ctx != EGL_NO_CONTEXT && eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx);
}

/* A depth texture as a host's G-buffer pass would leave it: here simply cleared to a plane
 * at mid depth, which is all `none` needs (it ignores depth). */
static GLuint make_depth_texture(void) {
    GLuint tex, fbo;
    glCreateTextures(GL_TEXTURE_2D, 1, &tex);
    glTextureStorage2D(tex, 1, GL_DEPTH24_STENCIL8, SIZE, SIZE);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_DEPTH_STENCIL_ATTACHMENT, tex, 0);
    glClearNamedFramebufferfi(fbo, GL_DEPTH_STENCIL, 0, 0.5f, 0);
    glDeleteFramebuffers(1, &fbo);
    return tex;
}

int main(int argc, char** argv) {
    antumbra_context_desc cdesc;
    antumbra_context* ctx = NULL;
    antumbra_scene* scene = NULL;
    antumbra_plugin* plugin = NULL;
    antumbra_technique* tech = NULL;
    antumbra_mesh mesh;
    antumbra_instance_desc idesc;
    antumbra_instance inst;
    antumbra_light_desc ldesc;
    antumbra_light light;
    antumbra_frame_desc frame;
    antumbra_mesh_desc mdesc;
    antumbra_status st;
    GLuint depth, output;
    static float pixels[SIZE * SIZE];
    int i, lit = 0;
    /* A unit quad at y = 0 facing up. */
    static const float positions[] = {-1, 0, -1, -1, 0, 1, 1, 0, 1, 1, 0, -1};
    static const uint32_t indices[] = {0, 1, 2, 0, 2, 3};

    if (!make_gl_context()) {
        fprintf(stderr, "no EGL OpenGL 4.5 core context\n");
        return 1;
    }

    memset(&cdesc, 0, sizeof cdesc);
    cdesc.struct_size = sizeof cdesc;
    cdesc.get_proc_address = get_proc;
    cdesc.log = on_log;
    if ((st = antumbra_context_create(&cdesc, &ctx)) != ANTUMBRA_OK) return fail(NULL, st, "antumbra_context_create");
    if ((st = antumbra_plugin_scan(ctx, argc > 1 ? argv[1] : NULL, NULL)) != ANTUMBRA_OK)
        return fail(ctx, st, "antumbra_plugin_scan");
    if ((st = antumbra_plugin_find(ctx, "none", &plugin)) != ANTUMBRA_OK) return fail(ctx, st, "antumbra_plugin_find");
    if ((st = antumbra_technique_create(ctx, plugin, &tech)) != ANTUMBRA_OK)
        return fail(ctx, st, "antumbra_technique_create");

    if ((st = antumbra_scene_create(ctx, &scene)) != ANTUMBRA_OK) return fail(ctx, st, "antumbra_scene_create");
    memset(&mdesc, 0, sizeof mdesc);
    mdesc.struct_size = sizeof mdesc;
    mdesc.vertex_count = 4;
    mdesc.positions = positions;
    mdesc.index_count = 6;
    mdesc.indices = indices;
    mdesc.label = "quad";
    if ((st = antumbra_mesh_create(scene, &mdesc, &mesh)) != ANTUMBRA_OK) return fail(ctx, st, "antumbra_mesh_create");
    memset(&idesc, 0, sizeof idesc); /* an all-zero model matrix means identity */
    idesc.struct_size = sizeof idesc;
    idesc.mesh = mesh;
    if ((st = antumbra_instance_create(scene, &idesc, &inst)) != ANTUMBRA_OK)
        return fail(ctx, st, "antumbra_instance_create");
    memset(&ldesc, 0, sizeof ldesc);
    ldesc.struct_size = sizeof ldesc;
    ldesc.type = ANTUMBRA_LIGHT_DIRECTIONAL;
    ldesc.direction[1] = -1.0;
    if ((st = antumbra_light_create(scene, &ldesc, &light)) != ANTUMBRA_OK)
        return fail(ctx, st, "antumbra_light_create");

    depth = make_depth_texture();
    glCreateTextures(GL_TEXTURE_2D, 1, &output);
    glTextureStorage2D(output, 1, GL_R32F, SIZE, SIZE);

    memset(&frame, 0, sizeof frame);
    frame.struct_size = sizeof frame;
    for (i = 0; i < 16; ++i) frame.view[i] = frame.projection[i] = (i % 5 == 0) ? 1.0 : 0.0;
    frame.projection[10] = -1.0; /* an orthographic camera looking down -z */
    frame.viewport[2] = SIZE;
    frame.viewport[3] = SIZE;
    frame.depth_texture = depth;
    frame.output_texture = output;
    if ((st = antumbra_technique_render(tech, scene, light, &frame, NULL)) != ANTUMBRA_OK)
        return fail(ctx, st, "antumbra_technique_render");

    glGetTextureImage(output, 0, GL_RED, GL_FLOAT, (GLsizei)sizeof pixels, pixels);
    for (i = 0; i < SIZE * SIZE; ++i) lit += pixels[i] == 1.0f;
    printf("c host: '%s' wrote %d of %d pixels lit\n", "none", lit, SIZE * SIZE);

    antumbra_context_destroy(ctx); /* also destroys the technique and the scene */
    glDeleteTextures(1, &depth);
    glDeleteTextures(1, &output);
    return lit == SIZE * SIZE ? 0 : 1;
}
