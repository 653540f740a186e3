# Tests of the ssao plugin: closed forms of planes, the ray-traced reference on scenes,
# the halo metric, robustness (docs/ssao.md).
if(TARGET antumbra_host_reference)
    antumbra_add_test(antumbra-ssao-tests
        SOURCES harness.cpp scenes.cpp closed_forms.cpp ../shadow/scenes.cpp
                test_closed_forms.cpp test_scenes.cpp test_tuning.cpp
        LIBRARIES antumbra_host_reference antumbra_test_support)
    target_include_directories(antumbra-ssao-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shadow)
    target_compile_definitions(antumbra-ssao-tests PRIVATE ANTUMBRA_SSAO_PLUGIN="$<TARGET_FILE:ssao>")
    add_dependencies(antumbra-ssao-tests ssao)
    # The newer plugins' hard cases (docs/reliability.md), shared with tests/arealight.
    target_sources(antumbra-ssao-tests PRIVATE test_hard_cases.cpp ../shadow/hard_case_scenes.cpp)
endif()
