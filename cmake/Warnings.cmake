# Strict warnings for the project's own code (not for generated or third-party code).
add_library(antumbra_warnings INTERFACE)
target_compile_options(antumbra_warnings INTERFACE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>
    $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-Wall -Wextra -Wpedantic>)
