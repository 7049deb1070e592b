# The hamstrip command-line tool. File I/O (OpenMesh) lives here and only here.
find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# tools_io: readers and writers shared by the CLI and the tests.
file(GLOB HAMSTRIP_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(hamstrip_io STATIC ${HAMSTRIP_IO_SOURCES})
target_include_directories(hamstrip_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hamstrip_io PUBLIC hamstrip::core PRIVATE OpenMeshCore)
hamstrip_warnings(hamstrip_io)
# glTF output (io/gltf_*.cpp) through tinygltf, whose header API is all that is used.
find_package(TinyGLTF REQUIRED)
target_link_libraries(hamstrip_io PUBLIC nlohmann_json::nlohmann_json PRIVATE TinyGLTF::TinyGLTF)
# Pictures through headless GL (OSMesa) and the cage-to-levels driver behind them.
add_subdirectory(render)

file(GLOB HAMSTRIP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_executable(hamstrip ${HAMSTRIP_CLI_SOURCES})
target_link_libraries(hamstrip PRIVATE hamstrip_io hamstrip::core hamstrip::shapes hamstrip::subdiv CLI11::CLI11 nlohmann_json::nlohmann_json)
hamstrip_warnings(hamstrip)
# `hamstrip bench` runs the peers in-process: meshoptimizer and OpenMesh's StripifierT.
find_package(meshoptimizer REQUIRED)
target_link_libraries(hamstrip PRIVATE meshoptimizer::meshoptimizer OpenMeshCore OpenMeshTools)
target_compile_definitions(hamstrip PRIVATE HAMSTRIP_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(hamstrip PRIVATE hamstrip_render) # `hamstrip render`
install(TARGETS hamstrip)
# tools/examples: programs that need only the installed package (tests/install_example.cmake
# also builds them against a `cmake --install` of this build).
add_subdirectory(examples)
add_subdirectory(python) # the Python module: HAMSTRIP_BUILD_PYTHON, left out of sanitizer builds (docs/python.md)
