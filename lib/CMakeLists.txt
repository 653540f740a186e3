# lib/: the core library (libantumbra), GL plumbing and the plugin base shared by every
# plugin, and the ray-traced reference.
add_subdirectory(gl)
add_subdirectory(core)
add_subdirectory(plugin)
add_subdirectory(shadow)
if(ANTUMBRA_BUILD_REFERENCE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reference/CMakeLists.txt)
    add_subdirectory(reference)
endif()
