# Tests of the area-light techniques (arealight, pcss) against the ray-traced reference and
# closed forms, on the shadow tests' harness; their hard cases also run the hybrid.
if(TARGET antumbra_host_reference)
    antumbra_add_test(antumbra-arealight-tests
        SOURCES ${PROJECT_SOURCE_DIR}/tests/shadow/harness.cpp ${PROJECT_SOURCE_DIR}/tests/shadow/scenes.cpp
                ${PROJECT_SOURCE_DIR}/tests/shadow/raster_surfaces.cpp
                soft_compare.cpp test_arealight.cpp test_batch_determinism.cpp test_adaptive_viewport.cpp
                test_adaptive_volumes.cpp
                test_caster_cull.cpp test_grazing_faces.cpp test_screen_split.cpp
        LIBRARIES antumbra_host_reference antumbra_shadow antumbra_test_support)
    target_include_directories(antumbra-arealight-tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/shadow)
    target_compile_definitions(antumbra-arealight-tests PRIVATE
        ANTUMBRA_SHADOWMAP_PLUGIN="$<TARGET_FILE:shadowmap>"
        ANTUMBRA_CUBEMAP_PLUGIN="$<TARGET_FILE:cubemap>"
        ANTUMBRA_NONE_PLUGIN="$<TARGET_FILE:none>"
        "ANTUMBRA_EXTRA_TEST_PLUGINS=,\"$<TARGET_FILE:arealight>\",\"$<TARGET_FILE:pcss>\",\"$<TARGET_FILE:volumes>\",\"$<TARGET_FILE:hybrid>\"")
    add_dependencies(antumbra-arealight-tests shadowmap cubemap none arealight pcss volumes hybrid)
    # The newer plugins' hard cases (docs/reliability.md), shared with tests/ssao.
    target_sources(antumbra-arealight-tests PRIVATE test_hard_cases.cpp
                   ${PROJECT_SOURCE_DIR}/tests/shadow/hard_case_scenes.cpp)
endif()
