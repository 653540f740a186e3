# Tests of the ray-traced reference against answers known in closed form.
antumbra_add_test(antumbra-reference-tests
    SOURCES
        test_scenes.cpp
        test_camera_rays.cpp
        test_hard_shadows.cpp
        test_area_lights.cpp
        test_ambient_occlusion.cpp
        test_large_offset.cpp
    LIBRARIES antumbra_reference glm::glm)
