# hamstrip::core: the algorithms, over flat arrays; standard library only.
# Sources are globbed so that each algorithm file can be added without touching this list.
file(GLOB HAMSTRIP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hamstrip_core ${HAMSTRIP_CORE_SOURCES})
add_library(hamstrip::core ALIAS hamstrip_core)
set_target_properties(hamstrip_core PROPERTIES EXPORT_NAME core OUTPUT_NAME hamstrip)
target_include_directories(hamstrip_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hamstrip_core PUBLIC cxx_std_20)
hamstrip_warnings(hamstrip_core)
install(TARGETS hamstrip_core EXPORT hamstripTargets)
install(DIRECTORY include/hamstrip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
