# The samples run as a user would run them.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND TARGET antumbra-viewer)
    # The viewer driven by scripted input under Xvfb (check_viewer.py says what each checks).
    foreach(mode interface side_by_side record resize drag)
        add_test(NAME viewer_${mode}
                 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer.py
                         $<TARGET_FILE:antumbra-viewer> ${PROJECT_BINARY_DIR}/samples-test/viewer ${mode})
    endforeach()
    # These read the plugins' declarations through the Python binding too; `ambient`
    # skips (77) when no ambient-occlusion plugin is built.
    foreach(mode widgets ambient plan)
        add_test(NAME viewer_${mode}
                 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer.py
                         $<TARGET_FILE:antumbra-viewer> ${PROJECT_BINARY_DIR}/samples-test/viewer ${mode})
        set_tests_properties(viewer_${mode} PROPERTIES ENVIRONMENT "ANTUMBRA_LIBRARY=$<TARGET_FILE:antumbra>"
                             SKIP_RETURN_CODE 77)
        if(ANTUMBRA_SANITIZE)
            # The binding runs in Debian's python3, not built with ASan (check_viewer.py).
            set_property(TEST viewer_${mode} APPEND PROPERTY ENVIRONMENT
                         "ANTUMBRA_SANITIZER_PRELOAD=${ANTUMBRA_SANITIZER_PRELOAD}")
        endif()
    endforeach()
    if(TARGET antumbra_host_reference)
        foreach(mode accuracy gltf)
            add_test(NAME viewer_${mode}
                     COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer.py
                             $<TARGET_FILE:antumbra-viewer> ${PROJECT_BINARY_DIR}/samples-test/viewer ${mode})
        endforeach()
    endif()
endif()
add_test(NAME render_sample
         COMMAND antumbra-render --resolution 160x120 --out ${PROJECT_BINARY_DIR}/samples-test/render)
