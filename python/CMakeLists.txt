# The pybind11 module `rcbf` (python/src/*.cpp), importable by /usr/bin/python3 with PYTHONPATH=<build>/python.
# Debian's python3 (3.11, with numpy) is the target interpreter, not a pyenv python3 that may come first on PATH.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the rcbf module")
endif()
if(NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE ${PYTHON_EXECUTABLE} CACHE FILEPATH "Python interpreter of the rcbf module")
endif()
find_package(pybind11 CONFIG REQUIRED)

file(GLOB RCBF_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (the LTO link of the whole library took minutes on the shared 2-core machine).
pybind11_add_module(rcbf_py NO_EXTRAS ${RCBF_PY_SOURCES})
set_target_properties(rcbf_py PROPERTIES OUTPUT_NAME rcbf
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
rcbf_link_row(rcbf_py rcbf_py)  # its row of cmake/layers.txt
# GCC 12 false positive inside pybind11's caster of fixed-size Eigen vectors (eigen/matrix.h: value = Type(...)).
set_source_files_properties(src/bind_walking.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# python/tests/test_*.py: unittest modules, one CTest entry each (label `python`).
if(RCBF_BUILD_TESTS)
  file(GLOB RCBF_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${RCBF_PY_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
      COMMAND ${PYTHON_EXECUTABLE} -m unittest -v ${test_name}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_${test_name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  endforeach()
endif()
