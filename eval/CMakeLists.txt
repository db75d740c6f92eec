# SPDX-License-Identifier: MIT
# Metrics of the paper's §V (l-RMSE, shift vector, c-RMSE, landing error, formation, round period,
# power) and statistics over repetitions; host C++20.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(landloc_eval STATIC
  trajectory.cpp
  statistics.cpp
  localization_metrics.cpp
  control_metrics.cpp
  landing_metrics.cpp
  formation_metrics.cpp
  onboard_metrics.cpp
  log_replay.cpp
  log_flying_state.cpp
  range_residuals.cpp
  replay_holdout.cpp
  dead_reckoning.cpp
  flow_residuals.cpp
  heading_drift.cpp
  frame_metrics.cpp
  sweep_grid.cpp
)
target_include_directories(landloc_eval PUBLIC ${PROJECT_SOURCE_DIR})
find_package(yaml-cpp REQUIRED)
target_link_libraries(landloc_eval PUBLIC Eigen3::Eigen landloc_core landloc_io landloc_sim PRIVATE yaml-cpp)
if(LANDLOC_PCH)
  target_precompile_headers(landloc_eval PRIVATE <Eigen/Core> <vector> <string> <cmath>)
endif()
