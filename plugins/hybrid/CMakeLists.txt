# The hybrid: lib/shadow's 2D map classifies, lib/volumes counts where it is unsure.
antumbra_add_plugin(hybrid
    SOURCES hybrid.cpp light_classifier.cpp path_choice.cpp path_selector.cpp unsure_region.cpp shaders.cpp
    LIBRARIES antumbra_volumes)
