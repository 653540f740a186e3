add_executable(antumbra-render render.cpp)
target_link_libraries(antumbra-render PRIVATE antumbra_host antumbra_warnings)
