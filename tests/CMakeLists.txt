# Tests. Catch2 v2's main takes ~16 s to compile, so it lives in one object library that
# every test executable reuses.
find_package(Catch2 REQUIRED CONFIG)

add_library(antumbra_catch_main OBJECT common/catch_main.cpp)
target_link_libraries(antumbra_catch_main PUBLIC Catch2::Catch2)

# Helpers more than one test folder needs (pure CPU: the reference tests use them too).
add_library(antumbra_test_support STATIC common/light_desc.cpp)
target_include_directories(antumbra_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(antumbra_test_support PUBLIC antumbra_headers glm::glm PRIVATE antumbra_warnings)

# antumbra_add_test(NAME SOURCES ... LIBRARIES ... [ARGS ...])
# builds build/bin/NAME and registers it with ctest.
function(antumbra_add_test name)
    cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES;ARGS" ${ARGN})
    add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:antumbra_catch_main>)
    target_link_libraries(${name} PRIVATE Catch2::Catch2 antumbra_warnings ${T_LIBRARIES})
    add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
endfunction()

add_subdirectory(abi)
add_subdirectory(conformance)
add_subdirectory(install)
add_subdirectory(bench)
add_subdirectory(accuracy)
add_subdirectory(samples)

add_subdirectory(fuzz)

foreach(dir IN ITEMS reference shadow volumes ssao hybrid gl_state arealight reliability plan)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
