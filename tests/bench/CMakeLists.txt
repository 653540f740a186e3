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
