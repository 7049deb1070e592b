# ctest: installs the build into a scratch prefix, configures and builds tools/examples against
# it alone (find_package(hamstrip)), and runs the example on the bundled cube cage: proof that
# the installed headers, libraries and CMake package are enough to run the level pipeline.
# Arguments: -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DEXAMPLE_FLAGS=compile and link flags]
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
if(EXISTS "${WORK_DIR}/prefix/include/hamstrip/shapes.h")
  message(FATAL_ERROR "the test-only shapes header was installed")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tools/examples" -B "${WORK_DIR}/build" -G Ninja
                        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix"
                        "-DCMAKE_CXX_FLAGS=${EXAMPLE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXAMPLE_FLAGS}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the example against the install failed:\n${out}\n${err}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the example against the install failed:\n${out}\n${err}")
endif()
# The example must come from the install, not the source tree's headers.
file(READ "${WORK_DIR}/build/CMakeCache.txt" cache)
string(FIND "${cache}" "hamstrip_DIR:PATH=${WORK_DIR}/prefix" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the example did not find the installed package")
endif()
execute_process(COMMAND "${WORK_DIR}/build/hamstrip_levels" "${SOURCE_DIR}/models/cage_cube.obj" 3
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the example failed (${rc}): ${err}")
endif()
foreach(want "level 0: 6 faces, one strip of 12 triangles" "level 1: 24 faces, one strip of 48 triangles"
             "level 2: 96 faces, one strip of 192 triangles" "level 3: 384 faces, one strip of 768 triangles")
  string(FIND "${out}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing '${want}' in the example's output:\n${out}")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "installed-package example:\n${out}")
