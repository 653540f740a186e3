/* Preloaded into every test of the sanitizer build (cmake/Sanitizers.cmake): makes dlclose of
 * the GL driver's libraries a no-op, so they stay mapped until the process exits.
 *
 * Why: Mesa's EGL/GLX vendor libraries dlopen the DRI driver (swrast_dri.so, with llvmpipe and
 * its LLVM) and dlclose it at eglTerminate. Allocations the driver keeps alive past that point
 * are reported by LeakSanitizer at exit with frames in no module ("<unknown module>", or
 * whatever has since been mapped at the driver's old addresses), so no suppression by library
 * name can match them. With the driver kept loaded, its frames resolve to swrast_dri.so and
 * tests/sanitizers/lsan.supp suppresses them by name.
 *
 * Only libraries whose path names a GL driver are kept; every other dlclose (antumbra's plugins,
 * the tests' own probe libraries) goes to the real dlclose, so an unload bug of ours still shows.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <stddef.h>
#include <string.h>

/* Path fragments of the libraries a GL driver is made of (Mesa on Debian 12: the DRI
 * megadriver under .../dri/, the gallium and glapi libraries, the LLVM it JIT-compiles with). */
static const char *const kDriverPathFragments[] = {
    "/dri/", "libgallium", "libglapi", "libLLVM", "libEGL_mesa", "libGLX_mesa",
};

static int is_driver_library(void *handle)
{
    struct link_map *map = NULL;
    if (handle == NULL || dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || map == NULL ||
        map->l_name == NULL)
        return 0;
    for (size_t i = 0; i < sizeof kDriverPathFragments / sizeof kDriverPathFragments[0]; ++i)
        if (strstr(map->l_name, kDriverPathFragments[i]) != NULL)
            return 1;
    return 0;
}

int dlclose(void *handle)
{
    typedef int (*dlclose_fn)(void *);
    static dlclose_fn real_dlclose;
    if (real_dlclose == NULL)
        real_dlclose = (dlclose_fn)dlsym(RTLD_NEXT, "dlclose");
    if (is_driver_library(handle))
        return 0; /* kept loaded on purpose: see above */
    return real_dlclose(handle);
}
