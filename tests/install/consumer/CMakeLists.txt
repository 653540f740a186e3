# An engine-side project that finds an installed antumbra the way an engine would.
cmake_minimum_required(VERSION 3.25)
project(antumbra_consumer C)
find_package(antumbra 0.1 CONFIG REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE antumbra::antumbra)
target_compile_definitions(consumer PRIVATE EXPECTED_PLUGIN_DIR="${antumbra_PLUGIN_DIR}")
