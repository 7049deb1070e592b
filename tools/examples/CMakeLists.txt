# Example programs that use only the installed package. Built in-tree with the project, and
# standalone against an install (tests/install_example.cmake configures this folder alone).
cmake_minimum_required(VERSION 3.25)
project(hamstrip_examples LANGUAGES CXX)
if(NOT TARGET hamstrip::subdiv)
  find_package(hamstrip REQUIRED)
endif()
add_executable(hamstrip_levels levels.cpp)
target_compile_features(hamstrip_levels PRIVATE cxx_std_20)
target_link_libraries(hamstrip_levels PRIVATE hamstrip::subdiv)
