# Tests of the ray-traced reference against answers known in closed form, and of the
# metrics, error images and result cache built on it.
antumbra_add_test(antumbra-reference-tests
    SOURCES
        test_scenes.cpp
        test_camera_rays.cpp
        test_hard_shadows.cpp
        test_area_lights.cpp
        test_ambient_occlusion.cpp
        test_large_offset.cpp
        test_metrics.cpp
        test_error_images.cpp
        test_result_cache.cpp
    LIBRARIES antumbra_reference antumbra_test_support glm::glm PkgConfig::STB)
