# hamstrip::subdiv: the OpenSubdiv integration. OpenSubdiv names appear only in this folder.
find_package(OpenSubdiv REQUIRED)
file(GLOB HAMSTRIP_SUBDIV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hamstrip_subdiv ${HAMSTRIP_SUBDIV_SOURCES})
add_library(hamstrip::subdiv ALIAS hamstrip_subdiv)
set_target_properties(hamstrip_subdiv PROPERTIES EXPORT_NAME subdiv OUTPUT_NAME hamstrip_subdiv)
target_include_directories(hamstrip_subdiv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hamstrip_subdiv PUBLIC hamstrip::core PRIVATE OpenSubdiv::osdCPU)
hamstrip_warnings(hamstrip_subdiv)
install(TARGETS hamstrip_subdiv EXPORT hamstripTargets)
install(DIRECTORY include/hamstrip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
