# The benchmark in --quick mode, and a check of the JSON it writes.
if(TARGET antumbra-bench)
    add_test(NAME bench_quick
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_quick_results.py
                     $<TARGET_FILE:antumbra-bench> ${ANTUMBRA_PLUGIN_DIR} ${PROJECT_BINARY_DIR}/bench-quick)
    # A private reference cache, so the test neither reads stale results of another build
    # nor writes into the user's home.
    set_tests_properties(bench_quick PROPERTIES
        ENVIRONMENT "ANTUMBRA_REFERENCE_CACHE=${PROJECT_BINARY_DIR}/bench-quick/reference-cache")
endif()

# scripts/gpu-bundle --short and scripts/gpu-benchmark --local --short end to end: the GPU
# run's whole path, proven on llvmpipe (a minute or two on two cores).
if(TARGET antumbra-bench)
    add_test(NAME gpu_benchmark_local
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_gpu_benchmark.py
                     ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/gpu-benchmark-test)
    # Its limits are on the work clock (scripts/gpu-benchmark, Run); the wall timeout only
    # backs them up on a loaded machine.
    set_tests_properties(gpu_benchmark_local PROPERTIES TIMEOUT 2400)
endif()

# The planner's scenario, small (tests/bench/check_many_lights.py says what it checks).
if(TARGET antumbra-bench)
    add_test(NAME bench_many_lights
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_many_lights.py
                     $<TARGET_FILE:antumbra-bench> ${ANTUMBRA_PLUGIN_DIR} ${PROJECT_BINARY_DIR}/bench-many-lights)
    set_tests_properties(bench_many_lights PROPERTIES TIMEOUT 900
        ENVIRONMENT "ANTUMBRA_REFERENCE_CACHE=${PROJECT_BINARY_DIR}/bench-many-lights/reference-cache")
endif()

# The planner's MAX_ERROR plan against the reference on every scene of the bench, and the
# check catching a calibration that lies (tests/bench/check_plan_check.py).
if(TARGET antumbra-bench)
    add_test(NAME bench_plan_check
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_plan_check.py
                     $<TARGET_FILE:antumbra-bench> ${ANTUMBRA_PLUGIN_DIR} ${PROJECT_BINARY_DIR}/bench-plan-check)
    set_tests_properties(bench_plan_check PROPERTIES TIMEOUT 900
        ENVIRONMENT "ANTUMBRA_REFERENCE_CACHE=${PROJECT_BINARY_DIR}/bench-plan-check/reference-cache")
endif()
