cmake_minimum_required(VERSION 3.20)
project(rcbf VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(RCBF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RCBF_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RCBF_BUILD_PYTHON "Build the pybind11 module" ON)
# Sanitizer builds (docs/reliability.md): `make sanitize` (address,undefined) and `make tsan` (thread) configure
# their own build folders with RCBF_SANITIZE; every report is fatal (-fno-sanitize-recover=all).
set(RCBF_SANITIZE "" CACHE STRING "sanitizers for every target, e.g. address,undefined or thread (empty: none)")
# libFuzzer targets (`make fuzz`, clang only): fuzz/ built as fuzzers; without it fuzz/ gives the corpus replays.
option(RCBF_FUZZ "Build the libFuzzer targets of fuzz/ (clang; with RCBF_SANITIZE=address,undefined)" OFF)
if(RCBF_SANITIZE)
  add_compile_options(-fsanitize=${RCBF_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RCBF_SANITIZE})
endif()
if(RCBF_FUZZ)
  # Coverage feedback for libFuzzer in every library; the fuzz targets link the fuzzer's main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(mujoco REQUIRED)
find_package(ALGLIB REQUIRED)
# OpenMPI (Debian's libopenmpi-dev): `mpirun -np K rcbf campaign` (apps/rcbf/mpi_campaign.hpp, docs/cluster.md).
find_package(MPI REQUIRED COMPONENTS CXX)
# urdfdom (Debian's liburdfdom-dev, its config in lib/<arch>/urdfdom/cmake): the URDF model reader (docs/model.md).
find_package(urdfdom REQUIRED CONFIG)

# Version recorded in every result file: the project version (configure time) and the git revision (every build).
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/rcbf/version.hpp @ONLY)
set(RCBF_GIT_CPP ${CMAKE_BINARY_DIR}/generated/version_git.cpp)
add_custom_target(rcbf_git_describe
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${RCBF_GIT_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${RCBF_GIT_CPP}
  COMMENT "git describe")
add_library(rcbf_version STATIC ${RCBF_GIT_CPP})
add_dependencies(rcbf_version rcbf_git_describe)
target_include_directories(rcbf_version PUBLIC $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)

# ALGLIB's CMake file defines variables only: one imported target for the table.
add_library(ALGLIB::alglib INTERFACE IMPORTED)
set_target_properties(ALGLIB::alglib PROPERTIES INTERFACE_LINK_LIBRARIES "${ALGLIB_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${ALGLIB_INCLUDE_DIRS}")

# The library, one target a layer (walking: four sub-layers), the examples and the references used only by tests,
# benchmarks and cross-checks (ALGLIB's QP for the solver, MuJoCo for the dynamics): every `lib` row of the layer
# table cmake/layers.txt, linking exactly the rows and external libraries its row lists.
include(cmake/rcbf_layer.cmake)
rcbf_read_layers(${CMAKE_SOURCE_DIR}/cmake/layers.txt)
rcbf_add_layer_libraries()
# sqrt without the errno path, so that GCC can vectorise it (the solver never takes the root of a negative number;
# the results are the same, sqrt is correctly rounded either way).
set_source_files_properties(src/qp/solver.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# The whole library, for a program of your own.
add_library(rcbf INTERFACE)
target_link_libraries(rcbf INTERFACE rcbf_walking_batch rcbf_walking_bounds rcbf_examples)

# The command-line tool: every apps/rcbf/cmd_*.cpp registers its own subcommand.
file(GLOB RCBF_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/rcbf/*.cpp)
add_executable(rcbf_cli ${RCBF_CMD_SOURCES})
set_target_properties(rcbf_cli PROPERTIES OUTPUT_NAME rcbf RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
rcbf_link_row(rcbf_cli rcbf_cli)

if(RCBF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets of every reader of user files and of the QP (docs/reliability.md): libFuzzer programs with
# RCBF_FUZZ, else (with the tests) one replay program a target that feeds it its committed corpus, a CTest test.
if(RCBF_FUZZ OR RCBF_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(RCBF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RCBF_BUILD_PYTHON AND EXISTS ${CMAKE_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

# `cmake --install`: the layers as rcbf::NAME, the program and its data, the Python module (cmake/install.cmake).
include(cmake/install.cmake)

# What CMake declared for every target of the table, for scripts/check-layers (the CTest test check_layers).
rcbf_write_declared(${CMAKE_BINARY_DIR}/layers-declared.txt)
