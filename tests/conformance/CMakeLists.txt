# antumbra-conformance PLUGIN.so: the contract any plugin can be run against.
add_executable(antumbra-conformance
    conformance_main.cpp
    fixture.cpp
    elf_exports.cpp
    test_loading.cpp
    test_params.cpp
    test_bad_input.cpp
    test_rendering.cpp
    test_batch.cpp
    convention_host.cpp
    test_host_conventions.cpp)
target_link_libraries(antumbra-conformance PRIVATE antumbra_host Catch2::Catch2 antumbra_warnings ${CMAKE_DL_LIBS})

# Every technique plugin built runs through the suite.
get_property(plugins GLOBAL PROPERTY ANTUMBRA_PLUGINS)
foreach(p IN LISTS plugins)
    add_test(NAME conformance.${p} COMMAND antumbra-conformance $<TARGET_FILE:${p}>)
endforeach()

# And the suite fails each test-only broken plugin, naming the breach.
add_subdirectory(broken)
function(expect_conformance_failure plugin regex)
    add_test(NAME conformance.catches_${plugin}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:antumbra-conformance> -DPLUGIN=$<TARGET_FILE:${plugin}>
                     "-DEXPECT=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
endfunction()
expect_conformance_failure(broken_version "speaks interface version 999, this library speaks 1..2")
expect_conformance_failure(broken_state "GL state changed: GL_CULL_FACE")
expect_conformance_failure(broken_nan "nan == 0")
