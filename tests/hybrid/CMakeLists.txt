# Tests of the hybrid plugin, driven through the volumes tests' host, scenes, hard cases
# and reference check (tests/volumes' volumes_test_support), so both exact techniques are
# held to one harness.
add_library(hybrid_test_support STATIC hybrid_frames.cpp)
target_link_libraries(hybrid_test_support PUBLIC volumes_test_support Catch2::Catch2 PRIVATE antumbra_warnings)
target_compile_definitions(hybrid_test_support PRIVATE HYBRID_PLUGIN_PATH="$<TARGET_FILE:hybrid>")
add_dependencies(hybrid_test_support hybrid volumes)

antumbra_add_test(hybrid-models SOURCES test_models.cpp LIBRARIES hybrid_test_support)
antumbra_add_test(hybrid-hard-cases SOURCES test_hard_cases.cpp LIBRARIES hybrid_test_support)
antumbra_add_test(hybrid-classification SOURCES test_classification.cpp LIBRARIES hybrid_test_support)
antumbra_add_test(hybrid-unsure-region SOURCES test_unsure_region.cpp ${PROJECT_SOURCE_DIR}/plugins/hybrid/unsure_region.cpp)
target_include_directories(hybrid-unsure-region PRIVATE ${PROJECT_SOURCE_DIR}/plugins/hybrid)
antumbra_add_test(hybrid-path-choice SOURCES test_path_choice.cpp ${PROJECT_SOURCE_DIR}/plugins/hybrid/path_choice.cpp)
target_include_directories(hybrid-path-choice PRIVATE ${PROJECT_SOURCE_DIR}/plugins/hybrid)
antumbra_add_test(hybrid-path SOURCES test_path.cpp LIBRARIES hybrid_test_support)
antumbra_add_test(hybrid-map-cache SOURCES test_map_cache.cpp LIBRARIES hybrid_test_support)
