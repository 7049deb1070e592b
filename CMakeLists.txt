cmake_minimum_required(VERSION 3.25)
project(hamstrip VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Hamiltonian triangle strips on quad meshes and their Catmull-Clark levels")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAMSTRIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HAMSTRIP_BUILD_TESTS "Build the Catch2 test suite" ON)
option(HAMSTRIP_BUILD_TOOLS "Build the hamstrip command-line tool" ON)
option(HAMSTRIP_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HamstripWarnings)
include(GNUInstallDirs)

if(HAMSTRIP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HAMSTRIP_BUILD_FUZZERS needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  # Coverage instrumentation for every hamstrip source; the fuzz targets add the libFuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HAMSTRIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(lib)
add_subdirectory(subdiv)
if(HAMSTRIP_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(HAMSTRIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HAMSTRIP_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Installed CMake package: find_package(hamstrip) gives hamstrip::core and hamstrip::subdiv.
include(CMakePackageConfigHelpers)
install(EXPORT hamstripTargets NAMESPACE hamstrip:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hamstrip)
configure_package_config_file(cmake/hamstripConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hamstripConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hamstrip)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hamstripConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hamstripConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hamstripConfigVersion.cmake
              cmake/FindOpenSubdiv.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hamstrip)
