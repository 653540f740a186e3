# Plugins that break one rule each, built for the tests and never installed: the proof
# that the conformance suite can fail.
antumbra_add_plugin(broken_version TEST_ONLY SOURCES broken_version.cpp)
antumbra_add_plugin(broken_state TEST_ONLY SOURCES broken_state.cpp)
antumbra_add_plugin(broken_nan TEST_ONLY SOURCES broken_nan.cpp)
