# antumbra_host: the headless host shared by samples and tests (outside the library):
# an EGL surfaceless GL 4.5 context, glTF loading, a G-buffer and Blinn-Phong shading
# that consume the visibility mask, PNG output, the built-in default scene.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(antumbra_host STATIC
    egl_context.cpp
    scene.cpp
    gltf_loader.cpp
    default_scene.cpp
    camera.cpp
    gbuffer.cpp
    shading.cpp
    image_io.cpp
    antumbra_bridge.cpp)
target_include_directories(antumbra_host PUBLIC ${PROJECT_SOURCE_DIR}/samples)
target_compile_definitions(antumbra_host PRIVATE
    ANTUMBRA_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets/models"
    ANTUMBRA_INSTALL_ASSET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/antumbra/models")
target_link_libraries(antumbra_host
    PUBLIC antumbra antumbra_gl glm::glm
    PRIVATE antumbra_warnings OpenGL::EGL TinyGLTF::TinyGLTF PkgConfig::STB)

# The host's scene and G-buffer ids as the ray-traced reference takes them (for the
# benchmark and the accuracy tests).
if(TARGET antumbra_reference)
    add_library(antumbra_host_reference STATIC reference_bridge.cpp)
    target_link_libraries(antumbra_host_reference PUBLIC antumbra_host antumbra_reference PRIVATE antumbra_warnings)
endif()
