# antumbra-viewer: a windowed GLFW host (its own context, its own loader, GLFW's
# get_proc_address), the way an engine with a window drives the plugins.
find_package(glfw3 3.3 REQUIRED CONFIG)
add_executable(antumbra-viewer viewer.cpp)
target_link_libraries(antumbra-viewer PRIVATE antumbra_host glfw antumbra_warnings)
