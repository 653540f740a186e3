/* Links the installed library through its package config and checks that the library
 * finds the installed plugins by itself. */
#include <antumbra/antumbra.h>

#include <stdio.h>
#include <string.h>

int main(void) {
    const char* folder = antumbra_default_plugin_folder();
    printf("antumbra %u, plugins in %s (package says %s)\n", antumbra_library_version(), folder, EXPECTED_PLUGIN_DIR);
    return strstr(folder, "antumbra/plugins") != NULL ? 0 : 1;
}
