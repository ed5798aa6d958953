# A program outside the project that uses the installed package, as a user's project would.
cmake_minimum_required(VERSION 3.25)
project(shadelab_consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(shadelab CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE shadelab::shadelab)
