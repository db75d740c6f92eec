# SPDX-License-Identifier: MIT
# `landloc view`: the C++ side (reads and checks a run or replay output, writes the page) and the
# browser viewer (src/*.js, viewer.css, page.html), bundled with three.js from npm at build time
# into a generated C++ source, so the landloc binary alone writes a page that opens offline.
find_program(LANDLOC_NPM npm)
find_program(LANDLOC_NODE node)
set(view_src ${CMAKE_CURRENT_SOURCE_DIR})
set(view_work ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(view_assets ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp)
file(GLOB view_js CONFIGURE_DEPENDS ${view_src}/src/*.js)
if(LANDLOC_BUILD_TESTS)
  set(view_omit_dev OFF)  # the browser test's puppeteer-core too
else()
  set(view_omit_dev ON)
endif()
add_custom_command(
  OUTPUT ${view_assets}
  COMMAND ${CMAKE_COMMAND} -DSRC=${view_src} -DWORK=${view_work} -DOUT=${view_assets} -DNPM=${LANDLOC_NPM}
          -DNODE=${LANDLOC_NODE} -DOMIT_DEV=${view_omit_dev} -P ${view_src}/bundle.cmake
  DEPENDS ${view_src}/bundle.cmake ${view_src}/package.json ${view_src}/package-lock.json ${view_src}/page.html
          ${view_src}/viewer.css ${view_js}
  COMMENT "landloc view: bundling three.js and the viewer (npm ci on the first build)"
  VERBATIM)
add_library(landloc_view STATIC view_command.cpp view_inputs.cpp view_page.cpp ${view_assets})
target_include_directories(landloc_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(landloc_view PUBLIC nlohmann_json::nlohmann_json)
# For the browser test: where node_modules (puppeteer-core) was installed.
set(LANDLOC_VIEW_NODE_MODULES ${view_work}/node_modules CACHE INTERNAL "node_modules of the viewer build")
