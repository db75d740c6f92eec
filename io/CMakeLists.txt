# SPDX-License-Identifier: MIT
# Crazyflie uSD event log (data/README §4): reader, writer, CRC-32.
add_library(landloc_io STATIC
  crc32.cpp
  usd_var_type.cpp
  usd_log.cpp
  usd_log_reader.cpp
  usd_log_writer.cpp
  sim_usd_log.cpp
)
target_include_directories(landloc_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(landloc_io PUBLIC landloc_sim)  # sim_usd_log: simulated drones as uSD logs
