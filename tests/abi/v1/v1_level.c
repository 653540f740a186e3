/* A version-1 plugin: compiled against the frozen copy of the interface-1 headers in
 * tests/abi/v1/include (antumbra 0.1's plugin.h and antumbra.h), in plain C, without
 * lib/plugin. It proves the library still loads and drives plugins built before
 * interface 2: it checks that every struct it is handed has the size it was compiled
 * against, writes its "level" parameter (read by index, as version 1 did) into the red
 * channel inside the viewport, reports one pass, and restores the GL state it touches. */
#include <antumbra/plugin.h>

#include <stdlib.h>
#include <string.h>

#if ANTUMBRA_PLUGIN_INTERFACE_CURRENT != 1
#error "this plugin must be compiled against the frozen version-1 header"
#endif

#define GL_FALSE 0
#define GL_TRUE 1
#define GL_COLOR 0x1800
#define GL_SCISSOR_TEST 0x0C11
#define GL_SCISSOR_BOX 0x0C10
#define GL_COLOR_WRITEMASK 0x0C23
#define GL_RASTERIZER_DISCARD 0x8C89
#define GL_DRAW_FRAMEBUFFER 0x8CA9
#define GL_DRAW_FRAMEBUFFER_BINDING 0x8CA6
#define GL_COLOR_ATTACHMENT0 0x8CE0
#define GL_FRAMEBUFFER_COMPLETE 0x8CD5

typedef unsigned int GLenum;
typedef unsigned int GLuint;
typedef int GLint;
typedef int GLsizei;
typedef unsigned char GLboolean;
typedef float GLfloat;

typedef struct Gl {
    void (*GetIntegerv)(GLenum, GLint*);
    void (*GetIntegeri_v)(GLenum, GLuint, GLint*);
    void (*GetBooleani_v)(GLenum, GLuint, GLboolean*);
    GLboolean (*IsEnabled)(GLenum);
    GLboolean (*IsEnabledi)(GLenum, GLuint);
    void (*Enable)(GLenum);
    void (*Disable)(GLenum);
    void (*Enablei)(GLenum, GLuint);
    void (*Disablei)(GLenum, GLuint);
    void (*ScissorIndexed)(GLuint, GLint, GLint, GLsizei, GLsizei);
    void (*ColorMaski)(GLuint, GLboolean, GLboolean, GLboolean, GLboolean);
    void (*CreateFramebuffers)(GLsizei, GLuint*);
    void (*DeleteFramebuffers)(GLsizei, const GLuint*);
    void (*NamedFramebufferTexture)(GLuint, GLenum, GLuint, GLint);
    GLenum (*CheckNamedFramebufferStatus)(GLuint, GLenum);
    void (*BindFramebuffer)(GLenum, GLuint);
    void (*ClearBufferfv)(GLenum, GLint, const GLfloat*);
} Gl;

typedef struct Instance {
    const antumbra_host* host;
    Gl gl;
    GLuint fbo;
} Instance;

static const antumbra_param_info kParams[] = {
    {sizeof(antumbra_param_info), 1, "level", "The value written as visibility.", ANTUMBRA_PARAM_FLOAT, 0, 0.0, 1.0,
     1.0, 0, NULL, 0, NULL},
};

static antumbra_status fail(const Instance* self, antumbra_status status, const char* message) {
    self->host->set_error(self->host, message);
    return status;
}

static int load(Instance* self) {
    const antumbra_host* h = self->host;
    struct { const char* name; antumbra_proc* slot; } table[] = {
#define ENTRY(fn) {"gl" #fn, (antumbra_proc*)&self->gl.fn}
        ENTRY(GetIntegerv), ENTRY(GetIntegeri_v), ENTRY(GetBooleani_v), ENTRY(IsEnabled), ENTRY(IsEnabledi),
        ENTRY(Enable), ENTRY(Disable), ENTRY(Enablei), ENTRY(Disablei), ENTRY(ScissorIndexed), ENTRY(ColorMaski),
        ENTRY(CreateFramebuffers), ENTRY(DeleteFramebuffers), ENTRY(NamedFramebufferTexture),
        ENTRY(CheckNamedFramebufferStatus), ENTRY(BindFramebuffer), ENTRY(ClearBufferfv),
#undef ENTRY
    };
    size_t i;
    for (i = 0; i < sizeof table / sizeof table[0]; ++i) {
        antumbra_proc p = h->get_proc_address(h->get_proc_address_user, table[i].name);
        if (!p) return 0;
        memcpy(table[i].slot, &p, sizeof p);
    }
    return 1;
}

static antumbra_status create(const antumbra_host* host, void** out_instance) {
    Instance* self = (Instance*)calloc(1, sizeof *self);
    if (!self) return ANTUMBRA_ERROR_OUT_OF_MEMORY;
    self->host = host;
    if (!load(self)) {
        free(self);
        host->set_error(host, "a GL 4.5 entry point is missing");
        return ANTUMBRA_ERROR_UNSUPPORTED;
    }
    *out_instance = self;
    return ANTUMBRA_OK;
}

static void destroy(void* instance) {
    Instance* self = (Instance*)instance;
    if (self->fbo) self->gl.DeleteFramebuffers(1, &self->fbo);
    free(self);
}

static antumbra_status set_param(void* instance, uint32_t id, double value) {
    (void)instance;
    (void)id;
    (void)value;
    return ANTUMBRA_OK;
}

/* The sizes this plugin was compiled against: the library must hand exactly these. */
static antumbra_status check_call(const Instance* self, const antumbra_call* call) {
    if (call->frame->struct_size != sizeof(antumbra_frame_desc))
        return fail(self, ANTUMBRA_ERROR_PLUGIN, "frame->struct_size is not the version-1 antumbra_frame_desc's");
    if (!call->light || call->light->desc.struct_size != sizeof(antumbra_light_desc) ||
        call->light->desc.type != ANTUMBRA_LIGHT_DIRECTIONAL)
        return fail(self, ANTUMBRA_ERROR_PLUGIN, "light->desc is not a version-1 directional antumbra_light_desc");
    if (call->stats && call->stats->struct_size != sizeof(antumbra_stats))
        return fail(self, ANTUMBRA_ERROR_PLUGIN, "stats->struct_size is not the version-1 antumbra_stats's");
    return ANTUMBRA_OK;
}

static antumbra_status prepare(void* instance, const antumbra_call* call) {
    return check_call((const Instance*)instance, call);
}

static antumbra_status render(void* instance, const antumbra_call* call) {
    Instance* self = (Instance*)instance;
    const Gl* gl = &self->gl;
    antumbra_status st = check_call(self, call);
    const int32_t* vp = call->frame->viewport;
    GLint fbo = 0, box[4];
    GLboolean mask[4], scissor, discard;
    GLfloat level[4];
    if (st != ANTUMBRA_OK) return st;
    if (!self->fbo) gl->CreateFramebuffers(1, &self->fbo);
    gl->NamedFramebufferTexture(self->fbo, GL_COLOR_ATTACHMENT0, call->frame->output_texture, 0);
    if (gl->CheckNamedFramebufferStatus(self->fbo, GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return fail(self, ANTUMBRA_ERROR_GL, "the output framebuffer is incomplete");

    gl->GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    gl->GetIntegeri_v(GL_SCISSOR_BOX, 0, box);
    gl->GetBooleani_v(GL_COLOR_WRITEMASK, 0, mask);
    scissor = gl->IsEnabledi(GL_SCISSOR_TEST, 0);
    discard = gl->IsEnabled(GL_RASTERIZER_DISCARD);

    gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, self->fbo);
    gl->Enablei(GL_SCISSOR_TEST, 0);
    gl->ScissorIndexed(0, vp[0], vp[1], vp[2], vp[3]);
    gl->ColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl->Disable(GL_RASTERIZER_DISCARD);
    level[0] = level[1] = level[2] = level[3] = (GLfloat)call->params[0];
    gl->ClearBufferfv(GL_COLOR, 0, level);

    if (discard) gl->Enable(GL_RASTERIZER_DISCARD);
    gl->ColorMaski(0, mask[0], mask[1], mask[2], mask[3]);
    gl->ScissorIndexed(0, box[0], box[1], box[2], box[3]);
    if (!scissor) gl->Disablei(GL_SCISSOR_TEST, 0);
    gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)fbo);

    if (call->stats) {
        antumbra_pass_stats* p = &call->stats->passes[0];
        call->stats->pass_count = 1;
        call->stats->draw_calls = 1;
        strncpy(p->name, "clear", sizeof p->name - 1);
        p->draw_calls = 1;
    }
    return ANTUMBRA_OK;
}

ANTUMBRA_PLUGIN_EXPORT antumbra_status antumbra_plugin_entry(const antumbra_loader_info* loader,
                                                             antumbra_plugin_api* api);
ANTUMBRA_PLUGIN_EXPORT antumbra_status antumbra_plugin_entry(const antumbra_loader_info* loader,
                                                             antumbra_plugin_api* api) {
    uint32_t size;
    if (!loader || !api || api->struct_size < sizeof *api) return ANTUMBRA_ERROR_INVALID_ARGUMENT;
    if (loader->min_interface_version > 1 || loader->max_interface_version < 1) {
        api->interface_version = 1;
        return ANTUMBRA_ERROR_INCOMPATIBLE;
    }
    size = api->struct_size;
    memset(api, 0, sizeof *api);
    api->struct_size = size;
    api->interface_version = 1;
    api->name = "v1_level";
    api->description = "Test plugin built against the version-1 header: writes its level parameter.";
    api->version = "0.1.0";
    api->light_types = ANTUMBRA_LIGHT_BIT(ANTUMBRA_LIGHT_DIRECTIONAL);
    api->output = ANTUMBRA_OUTPUT_VISIBILITY;
    api->flags = 0;
    api->param_count = 1;
    api->params = kParams;
    api->create = create;
    api->destroy = destroy;
    api->set_param = set_param;
    api->prepare = prepare;
    api->render = render;
    return ANTUMBRA_OK;
}
