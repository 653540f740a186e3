# Tests of the volumes plugin, driven through the library like any host would.
add_library(volumes_test_support STATIC harness.cpp cpu_visibility.cpp scenes.cpp hard_cases.cpp reference_check.cpp)
target_link_libraries(volumes_test_support PUBLIC antumbra_host antumbra_host_reference antumbra_test_support PRIVATE antumbra_warnings)
target_include_directories(volumes_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(volumes_test_support PRIVATE VOLUMES_PLUGIN_PATH="$<TARGET_FILE:volumes>")
add_dependencies(volumes_test_support volumes)

antumbra_add_test(volumes-counting SOURCES test_counting.cpp LIBRARIES volumes_test_support)
antumbra_add_test(volumes-hard-cases SOURCES test_hard_cases.cpp LIBRARIES volumes_test_support)
antumbra_add_test(volumes-models SOURCES test_models.cpp LIBRARIES volumes_test_support)
antumbra_add_test(volumes-stencil-and-state SOURCES test_stencil_and_state.cpp LIBRARIES volumes_test_support)
antumbra_add_test(volumes-frame-geometry SOURCES test_frame_geometry.cpp
    LIBRARIES antumbra_volumes_geometry antumbra_host)

# volumes-cost: the cost figures of docs/volumes.md (a tool, not a test: timings never
# decide a test's outcome).
add_executable(volumes-cost cost/measure_cost.cpp)
target_link_libraries(volumes-cost PRIVATE antumbra_host antumbra_warnings)
add_dependencies(volumes-cost volumes none)
