# antumbra-bench: the main job (`make demo`): error against the reference and cost per
# technique and setting, with a report.
find_package(nlohmann_json REQUIRED CONFIG)
add_executable(antumbra-bench
    main.cpp
    options.cpp
    sweep.cpp
    measure.cpp
    accuracy.cpp
    results.cpp
    progress.cpp
    scaling.cpp
    batch.cpp
    many_lights.cpp
    plan_check.cpp
    light_penumbra.cpp)
target_compile_definitions(antumbra-bench PRIVATE
    ANTUMBRA_PYTHON="${Python3_EXECUTABLE}"
    ANTUMBRA_REPORT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/report.py"
    ANTUMBRA_MODEL_DIR="${PROJECT_SOURCE_DIR}/assets/models")
target_link_libraries(antumbra-bench PRIVATE antumbra_host antumbra_host_reference nlohmann_json::nlohmann_json
    antumbra_warnings)
