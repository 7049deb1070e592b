# Catch2 v2 suite. tests/main.cpp holds only the Catch main; every other file is a topic.
find_package(Catch2 2 REQUIRED)
find_package(meshoptimizer REQUIRED) # meshopt_crosscheck_test: the FIFO simulator against meshopt
include(Catch)
file(GLOB HAMSTRIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(hamstrip_tests main.cpp ${HAMSTRIP_TEST_SOURCES})
# main.cpp is Catch's own session and reporters, not hamstrip code: it needs no optimisation,
# and the sanitizer build leaves it uninstrumented (it was that build's slowest file: 212 s).
if(HAMSTRIP_SANITIZE)
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "-O1;-g0;-fno-sanitize=all")
  # The longest subdivision tests refine one level less under the sanitizers (subdivision_test.cpp).
  target_compile_definitions(hamstrip_tests PRIVATE HAMSTRIP_TESTS_SANITIZED=1)
else()
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "-O1")
endif()
target_link_libraries(hamstrip_tests PRIVATE hamstrip::core hamstrip::shapes hamstrip::subdiv hamstrip_io Catch2::Catch2 meshoptimizer::meshoptimizer)
# band_field_test checks an internal piece of the core (lib/src/strategies/strategy_bands.h) directly.
target_include_directories(hamstrip_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_definitions(hamstrip_tests PRIVATE
  HAMSTRIP_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models"
  HAMSTRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAMSTRIP_CLI="$<TARGET_FILE:hamstrip>")
add_dependencies(hamstrip_tests hamstrip)
# gltf_test, gl_id_test: the glTF writer/reader, OSMesa drawing and the cage-to-levels driver.
target_link_libraries(hamstrip_tests PRIVATE hamstrip_render)
catch_discover_tests(hamstrip_tests)
# The installed package is enough: install, build tools/examples against it alone, run it.
# A sanitizer build's static libraries need the sanitizer runtimes in the example's link too.
set(HAMSTRIP_EXAMPLE_FLAGS "")
if(HAMSTRIP_SANITIZE)
  set(HAMSTRIP_EXAMPLE_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME "install: the example builds and runs against cmake --install alone"
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DEXAMPLE_FLAGS=${HAMSTRIP_EXAMPLE_FLAGS}"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-example -P ${CMAKE_CURRENT_SOURCE_DIR}/install_example.cmake)
