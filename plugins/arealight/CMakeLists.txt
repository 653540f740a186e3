antumbra_add_plugin(arealight SOURCES arealight.cpp sample_set.cpp resolve.cpp LIBRARIES antumbra_shadow)
