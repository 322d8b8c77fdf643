find_package(GTest REQUIRED)
include(GoogleTest)
# One GoogleTest program a `test` row of cmake/layers.txt (tests/<layer>/*.cpp), linking its layer, the layers it
# includes and the reference it checks against, nothing else.
rcbf_add_layer_tests()
if(TARGET test_apps)
  add_dependencies(test_apps rcbf_cli)
endif()

# The citations of docs/rabbit.md name sections it has, and no file points outside the repository.
add_test(NAME docs_citations COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-doc-citations ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_citations PROPERTIES LABELS docs)

# The include graph against the layer table, and the CMake targets' declared dependencies against it.
# (a Python 3 script, standard library only: Debian's /usr/bin/python3 when there is one)
find_program(RCBF_SCRIPT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(RCBF_SCRIPT_PYTHON NAMES python3 REQUIRED)
add_test(NAME check_layers
  COMMAND ${RCBF_SCRIPT_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/check-layers --root ${CMAKE_SOURCE_DIR}
    --declared ${CMAKE_BINARY_DIR}/layers-declared.txt --docs ${CMAKE_SOURCE_DIR}/DEVELOPERS.md)
set_tests_properties(check_layers PROPERTIES LABELS layers)
# The script fails where it must (forbidden includes, unneeded or undeclared dependencies, ...) on temp copies.
add_test(NAME check_layers_fails
  COMMAND ${RCBF_SCRIPT_PYTHON} -m unittest -v test_check_layers
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(check_layers_fails PROPERTIES LABELS layers)

# The viewer pages (viewer.html, report.html) in headless Chromium through Selenium, and walk.mp4
# (tests/apps/test_viewer.py; it exits 77, reported as skipped, only where no browser is installed, saying so).
add_test(NAME viewer_browser COMMAND ${RCBF_SCRIPT_PYTHON} ${CMAKE_SOURCE_DIR}/tests/apps/test_viewer.py)
set_tests_properties(viewer_browser PROPERTIES LABELS apps SKIP_RETURN_CODE 77 TIMEOUT 600
  ENVIRONMENT "RCBF_CLI=$<TARGET_FILE:rcbf_cli>")
