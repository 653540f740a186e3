# A host written in C99 that includes only antumbra.h (plus EGL and GL for its own
# context): the proof that the ABI is usable from C.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
add_executable(antumbra-c-host c_host.c)
set_target_properties(antumbra-c-host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(antumbra-c-host PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(antumbra-c-host PRIVATE antumbra OpenGL::EGL OpenGL::OpenGL)
