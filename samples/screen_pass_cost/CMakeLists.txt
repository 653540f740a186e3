# antumbra-screen-pass-cost: what a full-screen pass costs, part by part (docs/screen_pass.md).
add_executable(antumbra-screen-pass-cost main.cpp)
target_link_libraries(antumbra-screen-pass-cost PRIVATE antumbra_host antumbra_shadow antumbra_plugin_support
    antumbra_warnings)
