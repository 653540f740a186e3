antumbra_add_plugin(cubemap SOURCES cubemap.cpp cube_resolve.cpp LIBRARIES antumbra_shadow)
