# ANTUMBRA_SANITIZE=ON builds everything (library, plugins, samples, tests) with
# AddressSanitizer + UndefinedBehaviorSanitizer; `make sanitize` configures build-sanitize
# with it and runs the whole suite there, LeakSanitizer included (docs/reliability.md).
option(ANTUMBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ANTUMBRA_SANITIZE)
    # Every executable of this build links a small library that keeps the GL driver loaded
    # until exit (tests/sanitizers/keep_drivers_loaded.c: Mesa dlcloses it at eglTerminate,
    # and LeakSanitizer then sees its still-referenced allocations as leaks from no module).
    # Made before the sanitizer flags below, so it is plain C: it only forwards dlclose.
    add_library(antumbra_keep_drivers_loaded SHARED
                ${PROJECT_SOURCE_DIR}/tests/sanitizers/keep_drivers_loaded.c)
    target_link_libraries(antumbra_keep_drivers_loaded PRIVATE ${CMAKE_DL_LIBS})
    # Build type "Sanitize": -O1 with line tables. Compiling under UBSan at -O2 takes many
    # times longer (Catch2 test files: minutes each on 2 cores) and finds nothing more.
    set(CMAKE_C_FLAGS_SANITIZE "-O1 -g1" CACHE STRING "" FORCE)
    set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1" CACHE STRING "" FORCE)
    # Any finding fails its test: UBSan aborts instead of printing and going on.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
    add_compile_definitions(ANTUMBRA_SANITIZE=1)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        # GCC 12 with -fsanitize=address at -O1 warns "may be used uninitialized" inside
        # libstdc++'s <regex> (std::function moves, via Catch2's main): a known false
        # positive of the instrumented code; the Release build keeps the warning.
        add_compile_options(-Wno-maybe-uninitialized)
    endif()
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

# Called once at the end of the top-level CMakeLists: links antumbra_keep_drivers_loaded into
# every executable of the build (tests, samples, fuzzers), so a test run by a Python script
# gets it as surely as one run by ctest, with no LD_PRELOAD into the interpreter.
function(antumbra_keep_drivers_loaded_in_executables directory)
    if(NOT ANTUMBRA_SANITIZE)
        return()
    endif()
    get_property(targets DIRECTORY ${directory} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
        get_target_property(type ${target} TYPE)
        if(type STREQUAL "EXECUTABLE")
            target_link_libraries(${target} PRIVATE antumbra_keep_drivers_loaded)
        endif()
    endforeach()
    get_property(subdirectories DIRECTORY ${directory} PROPERTY SUBDIRECTORIES)
    foreach(subdirectory IN LISTS subdirectories)
        antumbra_keep_drivers_loaded_in_executables(${subdirectory})
    endforeach()
endfunction()

# ANTUMBRA_BUILD_FUZZERS=ON (clang only) adds the libFuzzer targets of tests/fuzz and
# coverage instrumentation everywhere; tests/fuzz/run_fuzzers.cmake makes such a build.
option(ANTUMBRA_BUILD_FUZZERS "Build the libFuzzer targets (needs clang and ANTUMBRA_SANITIZE)" OFF)
if(ANTUMBRA_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT ANTUMBRA_SANITIZE)
        message(FATAL_ERROR "ANTUMBRA_BUILD_FUZZERS needs CMAKE_CXX_COMPILER=clang++ and ANTUMBRA_SANITIZE=ON")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
