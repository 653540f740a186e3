# samples/: host programs. host/ is the headless host library the samples and tests share.
add_subdirectory(host)
add_subdirectory(c_host)
add_subdirectory(render)
add_subdirectory(viewer)
add_subdirectory(screen_pass_cost)
if(TARGET antumbra_reference)
    add_subdirectory(bench)
endif()
