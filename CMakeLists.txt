cmake_minimum_required(VERSION 3.25)
project(antumbra VERSION 0.1.0
        DESCRIPTION "Real-time shadow techniques as plugins behind a stable C ABI"
        LANGUAGES C CXX)

# Options default ON only when antumbra is the top-level project (glfw's rule), so an
# engine that adds it as a subdirectory gets the library and plugins alone.
option(ANTUMBRA_BUILD_SAMPLES "Build the headless host, demo and benchmark" ${PROJECT_IS_TOP_LEVEL})
option(ANTUMBRA_BUILD_TESTS "Build the tests and the conformance suite" ${PROJECT_IS_TOP_LEVEL})
option(ANTUMBRA_BUILD_REFERENCE "Build the Embree ray-traced reference" ${PROJECT_IS_TOP_LEVEL})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)

# The layout after a build: executables in build/bin, the library in build/lib, one
# module per technique in build/plugins (the library finds that folder by itself).
set(ANTUMBRA_BIN_DIR ${PROJECT_BINARY_DIR}/bin)
set(ANTUMBRA_LIB_DIR ${PROJECT_BINARY_DIR}/lib)
set(ANTUMBRA_PLUGIN_DIR ${PROJECT_BINARY_DIR}/plugins)
set(ANTUMBRA_TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test-plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${ANTUMBRA_BIN_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${ANTUMBRA_LIB_DIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/archive)
set(ANTUMBRA_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/antumbra/plugins)

find_package(glm REQUIRED CONFIG)
find_package(Threads REQUIRED)
if(ANTUMBRA_BUILD_SAMPLES OR ANTUMBRA_BUILD_TESTS)
    # The report step and the Python tests; the Makefile passes Debian's /usr/bin/python3.
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

include(cmake/Glad.cmake)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

# The public C headers, usable by every target of the build.
add_library(antumbra_headers INTERFACE)
target_include_directories(antumbra_headers INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)

add_subdirectory(lib)
add_subdirectory(plugins)

if(ANTUMBRA_BUILD_SAMPLES OR ANTUMBRA_BUILD_TESTS)
    add_subdirectory(samples)
endif()

if(ANTUMBRA_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
    add_subdirectory(bindings/python)
endif()

# A fuzzing build (tests/fuzz/run_fuzzers.py) needs only the fuzz targets, not the tests.
if(ANTUMBRA_BUILD_FUZZERS AND NOT ANTUMBRA_BUILD_TESTS)
    add_subdirectory(tests/fuzz)
endif()

include(cmake/Install.cmake)
antumbra_keep_drivers_loaded_in_executables(${PROJECT_SOURCE_DIR})
