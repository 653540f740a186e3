# Fuzzing (docs/reliability.md). In a clang build with ANTUMBRA_BUILD_FUZZERS=ON: the two
# libFuzzer targets. In the ordinary build: a bounded run of both as a test, in a clang
# sanitizer build of its own under build/fuzz (tests/fuzz/run_fuzzers.py).
set(ANTUMBRA_FUZZ_SEEDS
    ${PROJECT_SOURCE_DIR}/assets/models/simple/cube.glb
    ${PROJECT_SOURCE_DIR}/assets/models/simple/cube_no_bottom.glb
    ${PROJECT_SOURCE_DIR}/assets/models/simple/sphereWithHole.glb
    ${PROJECT_SOURCE_DIR}/assets/models/simple/BoxTextured_khronos.glb
    ${PROJECT_SOURCE_DIR}/assets/models/simple/suzanne.glb
    ${PROJECT_SOURCE_DIR}/assets/models/cornell_box/cornell_box.glb
    ${CMAKE_CURRENT_SOURCE_DIR}/seeds/triangle_lights.gltf)

if(ANTUMBRA_BUILD_FUZZERS)
    foreach(target IN ITEMS fuzz_gltf fuzz_abi)
        add_executable(${target} ${target}.cpp)
        target_link_libraries(${target} PRIVATE antumbra_host)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    endforeach()
    get_property(plugins GLOBAL PROPERTY ANTUMBRA_PLUGINS)
    add_custom_target(fuzzers DEPENDS fuzz_gltf fuzz_abi ${plugins})
elseif(NOT ANTUMBRA_SANITIZE)
    add_test(NAME fuzz.bounded
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.py
                     --source ${PROJECT_SOURCE_DIR} --work ${PROJECT_BINARY_DIR}/fuzz --seconds 30 --seed 1
                     --python ${Python3_EXECUTABLE} --seeds ${ANTUMBRA_FUZZ_SEEDS})
    # A clang build of the library, host and plugins comes first (minutes on 2 cores).
    set_tests_properties(fuzz.bounded PROPERTIES TIMEOUT 1500 SKIP_RETURN_CODE 77)
endif()
