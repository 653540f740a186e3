# The machinery (triangle lists, silhouette extraction, counting passes) is lib/volumes,
# shared with the hybrid plugin; this plugin runs it over the whole viewport.
antumbra_add_plugin(volumes
    SOURCES volumes.cpp
    LIBRARIES antumbra_volumes)
