# SPDX-License-Identifier: MIT
# Crazyflie uSD event log (data/README §4): reader, writer, CRC-32.
add_library(landloc_io STATIC
  crc32.cpp
  usd_var_type.cpp
  usd_log.cpp
  usd_log_reader.cpp
  usd_log_writer.cpp
)
target_include_directories(landloc_io PUBLIC ${PROJECT_SOURCE_DIR})

# Simulated drones as uSD logs: the one part of io/ that needs sim/ (kept apart so the log reader
# stays free of it, e.g. for the MCU build's generators).
add_library(landloc_io_sim STATIC sim_log/sim_usd_log.cpp)
target_link_libraries(landloc_io_sim PUBLIC landloc_io landloc_sim)
