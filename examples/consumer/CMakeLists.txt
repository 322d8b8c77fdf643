# A program of your own on the installed rcbf: `cmake -S examples/consumer -B B -DCMAKE_PREFIX_PATH=<prefix>`.
# Built against a fresh install by the CTest test install_consumer (cmake/install.cmake).
cmake_minimum_required(VERSION 3.20)
project(rcbf_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(rcbf CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rcbf::qp rcbf::control)
