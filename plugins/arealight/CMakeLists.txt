antumbra_add_plugin(arealight SOURCES arealight.cpp sample_set.cpp resolve.cpp unsure_region.cpp volume_samples.cpp LIBRARIES antumbra_volumes)
