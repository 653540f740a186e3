antumbra_add_plugin(ssao
    SOURCES ssao.cpp settings.cpp kernels.cpp shaders.cpp
    LIBRARIES antumbra_shadow)
