# antumbra_plugin_support: what every technique plugin is built from (negotiation, GL
# loading, state capture/restore around each call, the output framebuffer, statistics,
# the screen frame, plugin-owned render targets and the second depth layer).
add_library(antumbra_plugin_support STATIC
    technique_base.cpp
    params.cpp
    negotiation.cpp
    passes.cpp
    frame_math.cpp
    screen_frame.cpp
    screen_frame_glsl.cpp
    screen_split.cpp
    scene_geometry.cpp
    render_target.cpp
    second_depth_layer.cpp)
target_link_libraries(antumbra_plugin_support
    PUBLIC antumbra_gl
    PRIVATE antumbra_warnings)
set_target_properties(antumbra_plugin_support PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# Everything a plugin links (privately).
add_library(antumbra_plugin_sdk INTERFACE)
target_link_libraries(antumbra_plugin_sdk INTERFACE antumbra_plugin_support antumbra_warnings)
