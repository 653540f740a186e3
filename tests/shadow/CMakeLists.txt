# Tests of the shadow-map techniques (shadowmap, cubemap) and of lib/shadow.
antumbra_add_test(antumbra-shadow-tests
    SOURCES harness.cpp analytic.cpp test_shadowmap_bias.cpp test_shadowmap_filter.cpp
            test_shadowmap_spot.cpp test_shadowmap_robust.cpp
            test_cubemap.cpp test_cube_block.cpp test_cube_face_culling.cpp test_shadow_map_export.cpp test_light_cache.cpp
            test_still_frame.cpp test_reach_bound.cpp test_screen_split.cpp test_caster_culling.cpp test_plan_memo.cpp test_layered_maps.cpp
            test_tile_light_culling.cpp test_cube_batch.cpp
    LIBRARIES antumbra_host antumbra_shadow antumbra_test_support)
target_compile_definitions(antumbra-shadow-tests PRIVATE
    ANTUMBRA_SHADOWMAP_PLUGIN="$<TARGET_FILE:shadowmap>"
    ANTUMBRA_CUBEMAP_PLUGIN="$<TARGET_FILE:cubemap>"
    ANTUMBRA_NONE_PLUGIN="$<TARGET_FILE:none>")
add_dependencies(antumbra-shadow-tests shadowmap cubemap none)

# Against the ray-traced reference (when it is built).
if(TARGET antumbra_host_reference)
    antumbra_add_test(antumbra-shadow-accuracy-tests
        SOURCES harness.cpp scenes.cpp raster_surfaces.cpp accuracy.cpp test_accuracy.cpp test_near_light.cpp near_light_breakdown.cpp
        LIBRARIES antumbra_host_reference antumbra_shadow antumbra_test_support)
    target_compile_definitions(antumbra-shadow-accuracy-tests PRIVATE
        ANTUMBRA_SHADOWMAP_PLUGIN="$<TARGET_FILE:shadowmap>"
        ANTUMBRA_CUBEMAP_PLUGIN="$<TARGET_FILE:cubemap>"
        ANTUMBRA_NONE_PLUGIN="$<TARGET_FILE:none>"
        ANTUMBRA_VOLUMES_PLUGIN="$<TARGET_FILE:volumes>")
    add_dependencies(antumbra-shadow-accuracy-tests shadowmap cubemap none volumes)
endif()
