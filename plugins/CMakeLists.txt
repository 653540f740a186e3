# One MODULE library per technique, written to build/plugins/<name>.so, exporting only
# antumbra_plugin_entry (hidden visibility plus a version script).
function(antumbra_add_plugin name)
    cmake_parse_arguments(P "TEST_ONLY" "" "SOURCES;LIBRARIES" ${ARGN})
    add_library(${name} MODULE ${P_SOURCES})
    target_link_libraries(${name} PRIVATE antumbra_plugin_sdk ${P_LIBRARIES})
    if(P_TEST_ONLY)
        set(out ${ANTUMBRA_TEST_PLUGIN_DIR})
    else()
        set(out ${ANTUMBRA_PLUGIN_DIR})
    endif()
    set_target_properties(${name} PROPERTIES
        PREFIX ""
        LIBRARY_OUTPUT_DIRECTORY ${out}
        C_VISIBILITY_PRESET hidden
        CXX_VISIBILITY_PRESET hidden
        VISIBILITY_INLINES_HIDDEN ON)
    target_link_options(${name} PRIVATE
        "LINKER:--version-script=${PROJECT_SOURCE_DIR}/plugins/plugin.map"
        "LINKER:--no-undefined")
    if(NOT P_TEST_ONLY)
        set_property(GLOBAL APPEND PROPERTY ANTUMBRA_PLUGINS ${name})
        install(TARGETS ${name} LIBRARY DESTINATION ${ANTUMBRA_INSTALL_PLUGIN_DIR})
    endif()
endfunction()

add_subdirectory(none)
add_subdirectory(shadowmap)
add_subdirectory(cubemap)
add_subdirectory(volumes)
add_subdirectory(ssao)
