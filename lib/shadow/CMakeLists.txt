# antumbra_shadow: what every shadow-map technique shares (light-space fitting in double,
# bias, filters and their GLSL, the 2D caster pass). Static and hidden, linked privately
# by the plugins that use it, like antumbra_gl.
add_library(antumbra_shadow STATIC
    shadow_scene.cpp
    convex.cpp
    light_space.cpp
    depth_format.cpp
    bias.cpp
    caster_raster_state.cpp
    filter.cpp
    params.cpp
    glsl.cpp
    caster_geometry.cpp
    shadow_map_2d.cpp
    shadow_map_cube.cpp
    cube_map_array.cpp
    cube_batch_maps.cpp
    horizon_band.cpp
    cube_face_culling.cpp
    map_export.cpp
    map_target.cpp
    map_inputs.cpp
    caster_reach.cpp
    screen_programs.cpp
    screen_pass.cpp
    batch_resolve.cpp
    reach_rect.cpp
    reach_fill.cpp
    light_fit.cpp
    shadow_map_array.cpp
    layered_maps.cpp
    array_lookup.cpp
    area_light.cpp
    caster_cull.cpp
    caster_spheres.cpp
    area_technique.cpp
    tile_light_culling.cpp)
target_include_directories(antumbra_shadow PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>)
target_link_libraries(antumbra_shadow
    PUBLIC antumbra_plugin_support glm::glm
    PRIVATE antumbra_warnings)
set_target_properties(antumbra_shadow PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
