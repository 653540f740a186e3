# The public headers compile warning-free as C99/C11 and C++11..20 (a build failure if not).
foreach(std IN ITEMS 99 11)
    add_library(header_check_c${std} OBJECT header_check.c)
    target_link_libraries(header_check_c${std} PRIVATE antumbra_headers)
    set_target_properties(header_check_c${std} PROPERTIES C_STANDARD ${std} C_EXTENSIONS OFF)
    target_compile_options(header_check_c${std} PRIVATE -Wall -Wextra -pedantic -Werror)
endforeach()
foreach(std IN ITEMS 11 14 17 20)
    add_library(header_check_cxx${std} OBJECT header_check.cpp)
    target_link_libraries(header_check_cxx${std} PRIVATE antumbra_headers)
    set_target_properties(header_check_cxx${std} PROPERTIES CXX_STANDARD ${std} CXX_EXTENSIONS OFF)
    target_compile_options(header_check_cxx${std} PRIVATE -Wall -Wextra -pedantic -Werror)
endforeach()

antumbra_add_test(antumbra-abi-tests
    SOURCES test_context_and_plugins.cpp test_scene.cpp test_technique.cpp test_interface_versions.cpp
            test_plugin_exceptions.cpp test_mesh_update.cpp test_passes.cpp test_light_batch.cpp
    LIBRARIES antumbra_host)
set_tests_properties(antumbra-abi-tests PROPERTIES
    ENVIRONMENT "ANTUMBRA_TEST_PLUGIN_DIR=${ANTUMBRA_TEST_PLUGIN_DIR};ANTUMBRA_BUILD_PLUGIN_DIR=${ANTUMBRA_PLUGIN_DIR}")

# A host in C loads `none` and renders (the ABI is usable from C).
add_test(NAME c_host COMMAND antumbra-c-host)

# `nm -D --defined-only` on every plugin shows one symbol, the entry point.
get_property(plugins GLOBAL PROPERTY ANTUMBRA_PLUGINS)
foreach(p IN LISTS plugins)
    add_test(NAME exports.${p}
             COMMAND ${CMAKE_COMMAND} -DPLUGIN=$<TARGET_FILE:${p}> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
endforeach()

# Test-only plugins for the library's own tests (never installed).
antumbra_add_plugin(probe TEST_ONLY SOURCES plugins/probe.cpp)
antumbra_add_plugin(bad_table TEST_ONLY SOURCES plugins/bad_table.cpp)
antumbra_add_plugin(thrower TEST_ONLY SOURCES plugins/thrower.cpp)
antumbra_add_plugin(pass_order TEST_ONLY SOURCES plugins/pass_order.cpp)
antumbra_add_plugin(batcher TEST_ONLY SOURCES plugins/batcher.cpp)
add_dependencies(antumbra-abi-tests probe bad_table thrower pass_order batcher broken_version broken_nan none shadowmap volumes)

# A plugin of interface version 1, compiled in C against the frozen copy of antumbra 0.1's
# headers (v1/include) and nothing of lib/: the loader must still load and drive it, and
# the conformance suite must pass it.
add_library(v1_level MODULE v1/v1_level.c)
target_include_directories(v1_level BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/v1/include)
target_compile_options(v1_level PRIVATE -Wall -Wextra -pedantic -Werror)
set_target_properties(v1_level PROPERTIES
    PREFIX "" C_STANDARD 99 C_EXTENSIONS OFF
    LIBRARY_OUTPUT_DIRECTORY ${ANTUMBRA_TEST_PLUGIN_DIR}
    C_VISIBILITY_PRESET hidden)
target_link_options(v1_level PRIVATE
    "LINKER:--version-script=${PROJECT_SOURCE_DIR}/plugins/plugin.map" "LINKER:--no-undefined")
add_dependencies(antumbra-abi-tests v1_level)
add_test(NAME conformance.v1_level COMMAND antumbra-conformance $<TARGET_FILE:v1_level>)
add_subdirectory(growth)
