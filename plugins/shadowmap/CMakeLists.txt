antumbra_add_plugin(shadowmap SOURCES shadowmap.cpp resolve_pass.cpp LIBRARIES antumbra_shadow)
