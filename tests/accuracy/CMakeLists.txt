# Accuracy tests that need the GL host and the reference together.
antumbra_add_test(antumbra-accuracy-tests
    SOURCES test_none_control.cpp
    LIBRARIES antumbra_host_reference)
add_dependencies(antumbra-accuracy-tests none)
