# The state guard (lib/gl/state.cpp): what it costs per call (a measuring tool, not a
# test), and a test that capture/restore/defaults cover every entry of its table.
add_executable(antumbra-state-cost measure_state_cost.cpp)
target_link_libraries(antumbra-state-cost PRIVATE antumbra_host antumbra_gl antumbra_warnings)
antumbra_add_test(antumbra-gl-state-tests SOURCES test_state_table.cpp LIBRARIES antumbra_host antumbra_gl)
# lib/gl's stream buffer (the per-light layer data of arealight and pcss).
antumbra_add_test(antumbra-stream-buffer-tests SOURCES test_stream_buffer.cpp LIBRARIES antumbra_host antumbra_gl)
