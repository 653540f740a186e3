# antumbra-viewer: a windowed GLFW host with a Dear ImGui interface (its own context, its
# own loader, GLFW's get_proc_address), the way an engine with a window drives the plugins.
find_package(glfw3 3.3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Dear ImGui's GLFW and OpenGL 3 backends, unmodified copies of what libimgui-dev ships as
# examples (third_party/imgui_backends/README.md): their own target, so our warning flags
# do not judge third-party code.
add_library(antumbra_viewer_imgui STATIC
    third_party/imgui_backends/imgui_impl_glfw.cpp
    third_party/imgui_backends/imgui_impl_opengl3.cpp)
target_include_directories(antumbra_viewer_imgui PUBLIC ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(antumbra_viewer_imgui PUBLIC PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
# Not the GL loader Debian's 1.86 header brings (imgui_impl_opengl3_loader.h): it stores 54
# function pointers into an array of 53, a write past a global that UBSan reports (fixed in
# Dear ImGui 1.87). GL's core prototypes instead, resolved by glvnd's libOpenGL against the
# current (GLFW's) context.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
target_compile_definitions(antumbra_viewer_imgui PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM GL_GLEXT_PROTOTYPES)
target_compile_options(antumbra_viewer_imgui PRIVATE -include GL/glcorearb.h)
target_link_libraries(antumbra_viewer_imgui PUBLIC OpenGL::OpenGL)

add_executable(antumbra-viewer
    main.cpp
    options.cpp
    technique_set.cpp
    param_widgets.cpp
    light_rig.cpp
    material_renderer.cpp
    lighting.cpp
    light_masks.cpp
    planned_shadows.cpp
    cost_history.cpp
    demo_tour.cpp
    accuracy_job.cpp)
target_link_libraries(antumbra-viewer PRIVATE antumbra_host antumbra_viewer_imgui glfw Threads::Threads antumbra_warnings)
if(TARGET antumbra_host_reference)
    target_link_libraries(antumbra-viewer PRIVATE antumbra_host_reference)
    target_compile_definitions(antumbra-viewer PRIVATE ANTUMBRA_VIEWER_REFERENCE=1)
endif()
