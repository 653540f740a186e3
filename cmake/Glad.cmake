# Generates the OpenGL 4.5 core loader with glad2 at build time.
# --reproducible keeps glad from downloading the Khronos XML (it uses the copy it ships);
# --mx gives a GladGLContext struct per GL context, so the library, each plugin and the
# host resolve their own function pointers and never bind to each other's.
find_program(GLAD_EXECUTABLE glad PATHS /usr/bin NO_DEFAULT_PATH)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# Extensions we use or probe for at run time (each is checked before use).
set(ANTUMBRA_GL_EXTENSIONS
    GL_KHR_debug
    GL_ARB_depth_clamp
    GL_ARB_clip_control
    GL_ARB_shader_viewport_layer_array
    GL_AMD_vertex_shader_layer
    GL_EXT_texture_filter_anisotropic
    GL_ARB_texture_filter_anisotropic
    GL_EXT_depth_bounds_test
    GL_NV_depth_buffer_float
    GL_ARB_bindless_texture
    GL_ARB_shader_draw_parameters
    GL_ARB_polygon_offset_clamp)
list(JOIN ANTUMBRA_GL_EXTENSIONS "," _glad_extensions)

set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
    OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/glad/gl.h ${GLAD_OUT}/include/KHR/khrplatform.h
    COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5
            --extensions ${_glad_extensions} --out-path ${GLAD_OUT} c --mx
    DEPENDS ${CMAKE_CURRENT_LIST_FILE}
    COMMENT "Generating the GL 4.5 core loader with glad2 (--reproducible --mx)"
    VERBATIM)

# A static, position-independent, hidden-visibility library: every binary that links it
# gets a private copy whose symbols are never exported.
add_library(antumbra_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(antumbra_glad SYSTEM PUBLIC $<BUILD_INTERFACE:${GLAD_OUT}/include>)
set_target_properties(antumbra_glad PROPERTIES
    POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
