# SPDX-License-Identifier: MIT
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(landloc main.cpp experiment.cpp faults_command.cpp output_files.cpp)
target_link_libraries(landloc PRIVATE landloc_sim landloc_eval landloc_io landloc_io_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(landloc PRIVATE LANDLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
