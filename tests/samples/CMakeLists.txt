# The samples run as a user would run them.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND TARGET antumbra-viewer)
    add_test(NAME viewer_under_xvfb
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer.py
                     $<TARGET_FILE:antumbra-viewer> ${PROJECT_BINARY_DIR}/samples-test/viewer.png)
endif()
add_test(NAME render_sample
         COMMAND antumbra-render --resolution 160x120 --out ${PROJECT_BINARY_DIR}/samples-test/render)
