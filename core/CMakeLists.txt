# SPDX-License-Identifier: MIT
# core/ is firmware code: C++17, no exceptions, no RTTI, no heap after init.
add_library(landloc_core STATIC
  uwb/frame.cpp
  uwb/node.cpp
  uwb/messaging.cpp
  uwb/send_frame.cpp
  uwb/frame_auth.cpp
  security/aes128.cpp
  security/cmac.cpp
  uwb/ranging/twr_types.cpp
  uwb/ranging/twr_payloads.cpp
  uwb/ranging/twr_initiator.cpp
  uwb/ranging/twr_responder.cpp
)
file(GLOB_RECURSE LANDLOC_CORE_ESTIMATION CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/estimation/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/swarm/*.cpp)
target_sources(landloc_core PRIVATE ${LANDLOC_CORE_ESTIMATION})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(landloc_core PUBLIC Eigen3::Eigen)
target_include_directories(landloc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_target_properties(landloc_core PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(landloc_core PRIVATE -fno-exceptions -fno-rtti -Wdouble-promotion)
