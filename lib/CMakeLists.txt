# lib/: the core library (libantumbra), GL plumbing and the plugin base shared by every
# plugin, the shadow-map code shared by the map techniques, the shadow volumes shared by
# the volume techniques, and the ray-traced reference.
add_subdirectory(gl)
add_subdirectory(core)
add_subdirectory(plugin)
add_subdirectory(shadow)
add_subdirectory(volumes)
if(ANTUMBRA_BUILD_REFERENCE)
    add_subdirectory(reference)
endif()
