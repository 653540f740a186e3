# The grown-host-struct test: a copy of antumbra.h whose antumbra_frame_desc has grown
# (fields a future library version might add), a library and a host built from the
# unchanged sources against it, and every plugin of build/plugins loaded unchanged.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

set(future_include ${CMAKE_CURRENT_BINARY_DIR}/include)
set(public_header ${PROJECT_SOURCE_DIR}/include/antumbra/antumbra.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${public_header})
file(READ ${public_header} header)
# Each growable struct the plugins once saw gains fields at its end, as a future minor
# version may add them (struct_size tells the library which layout a host was built with).
macro(grow name fields)
    string(FIND "${header}" "} ${name};" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "antumbra.h: no '} ${name};' to grow")
    endif()
    string(REPLACE "} ${name};" "    /* Simulated fields of a future version (tests/abi/growth). */\n    ${fields}\n} ${name};"
           header "${header}")
endmacro()
grow(antumbra_frame_desc "double future_exposure; uint32_t future_flags[5];")
grow(antumbra_light_desc "double future_radius;")
grow(antumbra_stats "uint64_t future_counter;")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/antumbra.h.new "${header}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/antumbra.h.new ${future_include}/antumbra/antumbra.h COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/include/antumbra/plugin.h ${future_include}/antumbra/plugin.h COPYONLY)

get_target_property(core_sources antumbra SOURCES)
list(TRANSFORM core_sources PREPEND ${PROJECT_SOURCE_DIR}/lib/core/)
add_library(antumbra_future SHARED ${core_sources})
target_include_directories(antumbra_future BEFORE PUBLIC ${future_include})
target_compile_definitions(antumbra_future PRIVATE ANTUMBRA_BUILDING_LIBRARY ANTUMBRA_INSTALL_PLUGIN_DIR="")
target_link_libraries(antumbra_future PRIVATE antumbra_gl antumbra_warnings ${CMAKE_DL_LIBS} glm::glm)
set_target_properties(antumbra_future PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

get_target_property(host_sources antumbra_host SOURCES)
list(TRANSFORM host_sources PREPEND ${PROJECT_SOURCE_DIR}/samples/host/)
add_library(antumbra_host_future STATIC ${host_sources})
target_include_directories(antumbra_host_future BEFORE PUBLIC ${future_include})
target_include_directories(antumbra_host_future PUBLIC ${PROJECT_SOURCE_DIR}/samples)
target_compile_definitions(antumbra_host_future PRIVATE ANTUMBRA_SOURCE_ASSET_DIR="" ANTUMBRA_INSTALL_ASSET_DIR="")
target_link_libraries(antumbra_host_future PUBLIC antumbra_future antumbra_gl glm::glm
    PRIVATE antumbra_warnings OpenGL::EGL TinyGLTF::TinyGLTF PkgConfig::STB)

add_executable(frame_growth_host frame_growth_host.cpp)
target_link_libraries(frame_growth_host PRIVATE antumbra_host antumbra_warnings)
add_executable(frame_growth_host_future frame_growth_host.cpp)
target_compile_definitions(frame_growth_host_future PRIVATE ANTUMBRA_SIMULATED_FUTURE)
target_link_libraries(frame_growth_host_future PRIVATE antumbra_host_future antumbra_warnings)
set_target_properties(frame_growth_host frame_growth_host_future PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME abi.grown_frame_desc
         COMMAND ${CMAKE_COMMAND} -DNORMAL=$<TARGET_FILE:frame_growth_host>
                 -DFUTURE=$<TARGET_FILE:frame_growth_host_future> -DPLUGINS=${ANTUMBRA_PLUGIN_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out -P ${CMAKE_CURRENT_SOURCE_DIR}/frame_growth.cmake)
