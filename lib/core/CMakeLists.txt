# libantumbra: the library a host links. Loads plugins, negotiates their interface
# version, holds scenes and derives mesh topology once, checks every call's input before a
# plugin sees it. Exports the antumbra_* C functions and nothing else.
add_library(antumbra SHARED
    context.cpp
    plugin_loader.cpp
    plugin_validation.cpp
    scene.cpp
    mesh_topology.cpp
    technique.cpp
    light_batch.cpp
    light_cache.cpp
    plugin_views.cpp
    frame_validation.cpp
    stencil_budget.cpp
    status.cpp
    input_checks.cpp
    gl_binding.cpp
    cull_geometry.cpp
    light_culling.cpp
    light_cull_api.cpp
    depth_bounds.cpp
    skipped_output.cpp
    plan_model.cpp
    plan_decide.cpp
    plan_penumbra.cpp
    plan_report.cpp
    planner.cpp)
add_library(antumbra::antumbra ALIAS antumbra)
target_compile_definitions(antumbra PRIVATE ANTUMBRA_BUILDING_LIBRARY
    ANTUMBRA_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${ANTUMBRA_INSTALL_PLUGIN_DIR}")
target_include_directories(antumbra PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(nlohmann_json REQUIRED CONFIG)
target_link_libraries(antumbra PRIVATE antumbra_gl antumbra_warnings ${CMAKE_DL_LIBS} glm::glm nlohmann_json::nlohmann_json)
set_target_properties(antumbra PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    EXPORT_NAME antumbra)
target_link_options(antumbra PRIVATE "LINKER:--no-undefined"
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/antumbra.map")
