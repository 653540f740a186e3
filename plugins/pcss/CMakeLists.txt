antumbra_add_plugin(pcss SOURCES pcss.cpp pcss_resolve.cpp LIBRARIES antumbra_shadow)
