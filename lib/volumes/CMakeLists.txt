# antumbra_volumes_geometry: the CPU math of a shadow-volume frame (depth convention, eye
# region, automatic choice), a library of its own so tests check it without a GL context.
add_library(antumbra_volumes_geometry STATIC frame_geometry.cpp)
target_include_directories(antumbra_volumes_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>)
target_link_libraries(antumbra_volumes_geometry PUBLIC antumbra_shadow glm::glm PRIVATE antumbra_warnings)
set_target_properties(antumbra_volumes_geometry PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# antumbra_volumes: stencil shadow volumes as a building block (triangle lists, silhouette
# extraction with multiplicities, per-triangle and silhouette volumes, z-pass / z-fail /
# automatic counting, caps, infinite or finite extrusion, the light-reach and resolve
# passes), linked privately by the volumes and hybrid plugins.
add_library(antumbra_volumes STATIC
    cast_triangles.cpp
    silhouettes.cpp
    shaders.cpp
    programs.cpp
    volume_renderer.cpp)
target_link_libraries(antumbra_volumes
    PUBLIC antumbra_volumes_geometry antumbra_shadow
    PRIVATE antumbra_warnings)
set_target_properties(antumbra_volumes PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
