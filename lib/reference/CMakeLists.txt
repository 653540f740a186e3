# antumbra_reference: the ray-traced ground truth (Embree 3) and the error metrics that
# compare a technique's visibility image with it. Pure CPU code, nothing of OpenGL, so it
# runs on machines without a GPU and cannot share a bug with the techniques it judges.
find_package(embree 3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
# Debian's libstb-dev ships the stb implementations compiled in libstb.a; GLOBAL because
# the tests decode the PNGs written here with the same library.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

add_library(antumbra_reference STATIC
    abi_conversion.cpp
    camera_rays.cpp
    light_model.cpp
    sampling.cpp
    robust_offset.cpp
    embree_scene.cpp
    ray_queries.cpp
    light_visibility.cpp
    ambient_accessibility.cpp
    row_scheduler.cpp
    progress_line.cpp
    tracer.cpp
    metrics.cpp
    halo_metric.cpp
    error_images.cpp
    content_hash.cpp
    result_cache.cpp)
add_library(antumbra::reference ALIAS antumbra_reference)
target_include_directories(antumbra_reference PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(antumbra_reference
    PUBLIC antumbra_headers glm::glm
    PRIVATE embree Threads::Threads PkgConfig::STB antumbra_warnings)
