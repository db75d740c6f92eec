# SPDX-License-Identifier: MIT
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The per-mission metrics and their aggregation: shared by the CLI and the tests that assert on
# the same figures the CLI prints.
add_library(landloc_experiment STATIC experiment.cpp security_report.cpp)
target_include_directories(landloc_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(landloc_experiment PUBLIC landloc_sim landloc_eval nlohmann_json::nlohmann_json)
add_subdirectory(view)  # `landloc view`: the browser viewer, bundled at build time
add_executable(landloc main.cpp faults_command.cpp rates_command.cpp scale_command.cpp output_files.cpp
                       sweep_command.cpp merge_command.cpp sweep_files.cpp holdout_command.cpp)
target_link_libraries(landloc PRIVATE landloc_view landloc_experiment landloc_sim landloc_eval landloc_io landloc_io_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(landloc PRIVATE LANDLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
