# The Python binding's tests: one ctest running pytest over bindings/python/tests with the
# interpreter the build was configured with (Debian's /usr/bin/python3, whose numpy,
# moderngl and pytest the tests use), pointed at this build's library, plugins and the
# native helpers in tests/python.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)

add_test(NAME python.bindings
         COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/tests -q
                 -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-tmp
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.bindings PROPERTIES
    ENVIRONMENT "ANTUMBRA_LIBRARY=$<TARGET_FILE:antumbra>;ANTUMBRA_PLUGIN_DIR=${ANTUMBRA_PLUGIN_DIR};ANTUMBRA_TEST_PLUGIN_DIR=${ANTUMBRA_TEST_PLUGIN_DIR};ANTUMBRA_ABI_LAYOUT=$<TARGET_FILE:antumbra-abi-layout>;ANTUMBRA_CROSSCHECK_HOST=$<TARGET_FILE:antumbra-python-crosscheck>;ANTUMBRA_TEST_STRICT=1;PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    # Scans with no folder must find this build's plugins through the library's own rule.
    ENVIRONMENT_MODIFICATION "ANTUMBRA_PLUGIN_PATH=unset:"
    TIMEOUT 300)

# The wheel of the whole project built in a scratch folder (scikit-build-core from PyPI),
# installed into a fresh venv and run from / with no environment variable. Minutes long and
# needs PyPI, hence its own test. Not in a sanitizer build: the wheel is a build of its own,
# without sanitizers, and `make test` already runs it.
if(NOT ANTUMBRA_SANITIZE)
add_test(NAME python.wheel
         COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/wheel_test -q
                 -p no:cacheprovider
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.wheel PROPERTIES
    ENVIRONMENT "ANTUMBRA_PLUGIN_DIR=${ANTUMBRA_PLUGIN_DIR};ANTUMBRA_WHEEL_PYTHON=${Python3_EXECUTABLE};PYTHONDONTWRITEBYTECODE=1"
    LABELS "wheel"
    TIMEOUT 2400)
endif()
if(ANTUMBRA_SANITIZE)
    # python3 is not built with ASan: the runtimes go first; Python's own allocations are
    # not ours to judge, so leak checking is off in this one test (docs/reliability.md).
    set_property(TEST python.bindings APPEND PROPERTY ENVIRONMENT
        "LD_PRELOAD=${ANTUMBRA_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:allocator_may_return_null=1")
endif()
