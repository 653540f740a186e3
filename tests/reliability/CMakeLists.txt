# Reliability (issue 17): the crashes, accepted bad input and unclear messages an outside
# tester found, each kept as a test; the CLI bad-input battery; a bounded soak; fuzzing.
antumbra_add_test(antumbra-reliability-tests
    SOURCES test_crashes.cpp test_bad_input.cpp test_planner_input.cpp test_messages.cpp test_soak.cpp
    LIBRARIES antumbra_host antumbra_gl)
target_include_directories(antumbra-reliability-tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/abi)
set_tests_properties(antumbra-reliability-tests PROPERTIES
    ENVIRONMENT "ANTUMBRA_BUILD_PLUGIN_DIR=${ANTUMBRA_PLUGIN_DIR}")
add_dependencies(antumbra-reliability-tests none shadowmap cubemap volumes)

# The command-line programs on bad files and bad flags: exit codes, messages, no output left.
add_test(NAME cli_bad_input
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_battery.py --bin ${ANTUMBRA_BIN_DIR}
                 --models ${PROJECT_SOURCE_DIR}/assets/models --work ${CMAKE_CURRENT_BINARY_DIR}/cli-battery)
set_tests_properties(cli_bad_input PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "ANTUMBRA_PLUGIN_PATH=unset:")
