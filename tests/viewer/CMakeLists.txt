# SPDX-License-Identifier: MIT
# `landloc view` (issue 17): ctest label `viewer`. The input checks and the page assembly (gtest),
# the viewer's data functions under node's test runner, and the pages in headless Chromium.
add_executable(landloc_view_tests view_inputs_test.cpp)
target_link_libraries(landloc_view_tests PRIVATE landloc_view GTest::gtest GTest::gtest_main)
target_compile_definitions(landloc_view_tests PRIVATE LANDLOC_CLI="$<TARGET_FILE:landloc>")
add_dependencies(landloc_view_tests landloc)  # the bad-input table also runs through the CLI
gtest_discover_tests(landloc_view_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS viewer)

add_test(NAME viewer_js_data
         COMMAND bash -c "command -v node >/dev/null || { echo 'SKIP: viewer_js_data: no node (scripts/setup.sh)'; exit 77; }; exec node --test \"$0\""
                 ${CMAKE_CURRENT_SOURCE_DIR}/data_test.mjs)
# Under the sanitizers the 128-MD mission is left out (it would only be slower; the pages are the same).
if(LANDLOC_SANITIZE)
  set(viewer_cases small)
else()
  set(viewer_cases all)
endif()
add_test(NAME viewer_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:landloc> ${PROJECT_SOURCE_DIR}
                 ${LANDLOC_VIEW_NODE_MODULES} ${CMAKE_CURRENT_BINARY_DIR}/browser ${viewer_cases})
set_tests_properties(viewer_js_data PROPERTIES LABELS "viewer;uninstrumented" SKIP_RETURN_CODE 77 TIMEOUT 60)
# Four pages, one of 128 MDs; about 40 s on the idle machine, minutes while other builds run.
set_tests_properties(viewer_in_chromium PROPERTIES LABELS "viewer;uninstrumented" SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL ON)
