# antumbra_gl: GL plumbing shared by the library, the plugins and the test hosts.
# Static and hidden: each binary that links it gets a private copy bound to its own
# GladGLContext, so no two binaries ever share GL function pointers.
add_library(antumbra_gl STATIC
    loader.cpp
    state.cpp
    shader.cpp
    profiler.cpp
    deferred_timer.cpp
    targets.cpp
    debug_capture.cpp
    stream_buffer.cpp)
target_include_directories(antumbra_gl PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>)
target_link_libraries(antumbra_gl
    PUBLIC antumbra_headers antumbra_glad glm::glm
    PRIVATE antumbra_warnings)
set_target_properties(antumbra_gl PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
