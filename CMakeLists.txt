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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(mujoco REQUIRED)
find_package(ALGLIB REQUIRED)

# Version recorded in every result file: the project version (configure time) and the git revision (every build).
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/rcbf/version.hpp @ONLY)
set(RCBF_GIT_CPP ${CMAKE_BINARY_DIR}/generated/version_git.cpp)
add_custom_target(rcbf_git_describe
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${RCBF_GIT_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${RCBF_GIT_CPP}
  COMMENT "git describe")
add_library(rcbf_version STATIC ${RCBF_GIT_CPP})
add_dependencies(rcbf_version rcbf_git_describe)
target_include_directories(rcbf_version PUBLIC ${CMAKE_BINARY_DIR}/generated)

include(cmake/rcbf_layer.cmake)

# The library, one target a layer; each layer links only the layers below it.
rcbf_layer(qp      DEPS Eigen3::Eigen)
# sqrt without the errno path, so that GCC can vectorise it (the solver never takes the root of a negative number;
# the results are the same, sqrt is correctly rounded either way).
set_source_files_properties(src/qp/solver.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
rcbf_layer(model   DEPS rcbf_qp yaml-cpp)
rcbf_layer(hybrid  DEPS rcbf_model SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
rcbf_layer(control DEPS rcbf_hybrid)
rcbf_layer(walking DEPS rcbf_control rcbf_version NLopt::nlopt nlohmann_json::nlohmann_json mujoco::mujoco)
add_library(rcbf INTERFACE)
target_link_libraries(rcbf INTERFACE rcbf_walking)

# References used only by tests, benchmarks and cross-checks (never by the controllers).
# src/reference: the ALGLIB QP adapter and the MuJoCo model of RABBIT.
rcbf_layer(reference DEPS rcbf ${ALGLIB_LIB} mujoco::mujoco)
target_include_directories(rcbf_reference ${RCBF_reference_SCOPE} ${ALGLIB_INCLUDE_DIRS})

# The command-line tool: every apps/rcbf/cmd_*.cpp registers its own subcommand.
file(GLOB RCBF_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/rcbf/*.cpp)
add_executable(rcbf_cli ${RCBF_CMD_SOURCES})
set_target_properties(rcbf_cli PROPERTIES OUTPUT_NAME rcbf RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(rcbf_cli PRIVATE rcbf rcbf_reference CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(rcbf_cli PRIVATE RCBF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(RCBF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RCBF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RCBF_BUILD_PYTHON AND EXISTS ${CMAKE_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
