# ANTUMBRA_SANITIZE=ON builds everything (library, plugins, samples, tests) with
# AddressSanitizer + UndefinedBehaviorSanitizer; `make sanitize` configures build-sanitize
# with it and runs the whole suite there, LeakSanitizer included (docs/reliability.md).
option(ANTUMBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ANTUMBRA_SANITIZE)
    # Build type "Sanitize": -O1 with line tables. Compiling under UBSan at -O2 takes many
    # times longer (Catch2 test files: minutes each on 2 cores) and finds nothing more.
    set(CMAKE_C_FLAGS_SANITIZE "-O1 -g1" CACHE STRING "" FORCE)
    set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1" CACHE STRING "" FORCE)
    # Any finding fails its test: UBSan aborts instead of printing and going on.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
    add_compile_definitions(ANTUMBRA_SANITIZE=1)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        # clang links its runtimes statically into executables by default, which leaves the
        # library and plugins (linked with --no-undefined) unable to link: use the shared
        # runtimes, found through an rpath.
        execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                        OUTPUT_VARIABLE clang_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
        get_filename_component(clang_runtime_dir "${clang_asan}" DIRECTORY)
        add_link_options(-shared-libsan "LINKER:-rpath,${clang_runtime_dir}")
    endif()
    # An interpreter that is not built with ASan (Python) must load the runtimes first.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        set(runtimes libclang_rt.asan-x86_64.so)
    else()
        set(runtimes libasan.so libubsan.so)
    endif()
    foreach(runtime IN LISTS runtimes)
        execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime}
                        OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
        file(REAL_PATH "${path}" path)
        list(APPEND ANTUMBRA_SANITIZER_PRELOAD ${path})
    endforeach()
    list(JOIN ANTUMBRA_SANITIZER_PRELOAD ":" ANTUMBRA_SANITIZER_PRELOAD)
endif()

# ANTUMBRA_BUILD_FUZZERS=ON (clang only) adds the libFuzzer targets of tests/fuzz and
# coverage instrumentation everywhere; tests/fuzz/run_fuzzers.cmake makes such a build.
option(ANTUMBRA_BUILD_FUZZERS "Build the libFuzzer targets (needs clang and ANTUMBRA_SANITIZE)" OFF)
if(ANTUMBRA_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT ANTUMBRA_SANITIZE)
        message(FATAL_ERROR "ANTUMBRA_BUILD_FUZZERS needs CMAKE_CXX_COMPILER=clang++ and ANTUMBRA_SANITIZE=ON")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
