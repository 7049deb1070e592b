# hamstrip::core: the algorithms, over flat arrays; standard library only.
# src/ is grouped by pipeline stage: mesh/ (connectivity, validation, topology), split/
# (union-find, PartitionEdges + JoinCycles, the diagonal graph), strategies/, strip/ (the walk,
# decoding, cache simulation), levels/ (inheritance across subdivision levels, hier) and support/
# (huge pages, prefetch). Internal headers are included from src/ ("support/prefetch.h").
# Sources are globbed so that each algorithm file can be added without touching this list.
file(GLOB_RECURSE HAMSTRIP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hamstrip_core ${HAMSTRIP_CORE_SOURCES})
add_library(hamstrip::core ALIAS hamstrip_core)
set_target_properties(hamstrip_core PROPERTIES EXPORT_NAME core OUTPUT_NAME hamstrip)
target_include_directories(hamstrip_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(hamstrip_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(hamstrip_core PUBLIC cxx_std_20)
hamstrip_warnings(hamstrip_core)
install(TARGETS hamstrip_core EXPORT hamstripTargets)
# shapes.h belongs to hamstrip::shapes (below), which is not installed.
install(DIRECTORY include/hamstrip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN shapes.h EXCLUDE)

# hamstrip::shapes: the mesh generators (and their own Catmull-Clark refinement) for the tests,
# `hamstrip gen` and the benchmark. Not part of the core and not installed.
add_subdirectory(shapes)
