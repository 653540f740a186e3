# The CPU math of a shadow-volume frame (depth convention, eye region, automatic choice) is
# a static library of its own so the tests can check it without a GL context. It builds on
# the frame math every shadow technique shares (lib/shadow).
add_library(antumbra_volumes_geometry STATIC frame_geometry.cpp)
target_include_directories(antumbra_volumes_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(antumbra_volumes_geometry PUBLIC antumbra_shadow glm::glm PRIVATE antumbra_warnings)
set_target_properties(antumbra_volumes_geometry PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

antumbra_add_plugin(volumes
    SOURCES volumes.cpp shaders.cpp programs.cpp cast_triangles.cpp silhouettes.cpp
    LIBRARIES antumbra_volumes_geometry)
