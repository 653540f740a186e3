# Native helpers of the Python binding's tests (bindings/python/tests): the C view of the
# ABI's layout, the C++ host the Python host is compared with, and a test-only plugin
# that echoes what it is handed.
find_package(nlohmann_json REQUIRED CONFIG)

# C99 and only the public header: the layout as a C compiler sees it.
add_executable(antumbra-abi-layout abi_layout.c)
target_link_libraries(antumbra-abi-layout PRIVATE antumbra_headers)
set_target_properties(antumbra-abi-layout PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(antumbra-abi-layout PRIVATE -Wall -Wextra -pedantic -Werror)

add_executable(antumbra-python-crosscheck crosscheck_host.cpp)
target_link_libraries(antumbra-python-crosscheck PRIVATE antumbra_host antumbra_warnings nlohmann_json::nlohmann_json)

antumbra_add_plugin(scene_echo TEST_ONLY SOURCES plugins/scene_echo.cpp LIBRARIES nlohmann_json::nlohmann_json)
