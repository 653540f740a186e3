# Tests of light culling (lib/core/light_culling, cull_geometry) and of the planner.
antumbra_add_test(antumbra-cull-geometry-tests
    SOURCES test_cull_geometry.cpp ${PROJECT_SOURCE_DIR}/lib/core/cull_geometry.cpp
    LIBRARIES antumbra_headers glm::glm)
target_include_directories(antumbra-cull-geometry-tests PRIVATE ${PROJECT_SOURCE_DIR}/lib)

antumbra_add_test(antumbra-culling-tests
    SOURCES ../shadow/harness.cpp test_light_culling.cpp
    LIBRARIES antumbra_host antumbra_shadow antumbra_test_support)
target_include_directories(antumbra-culling-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shadow)
target_compile_definitions(antumbra-culling-tests PRIVATE
    ANTUMBRA_SHADOWMAP_PLUGIN="$<TARGET_FILE:shadowmap>"
    ANTUMBRA_CUBEMAP_PLUGIN="$<TARGET_FILE:cubemap>"
    ANTUMBRA_NONE_PLUGIN="$<TARGET_FILE:none>"
    ANTUMBRA_VOLUMES_PLUGIN="$<TARGET_FILE:volumes>")
add_dependencies(antumbra-culling-tests shadowmap cubemap none volumes)
