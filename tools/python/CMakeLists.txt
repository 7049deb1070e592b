# The `hamstrip` Python module (docs/python.md): pybind11 bindings of hamstrip::core,
# hamstrip::subdiv and the tools' mesh reader and glTF writer, numpy arrays in and out.
#
# Built against Debian's /usr/bin/python3 by default, whatever Python comes first on PATH (a
# module built for one interpreter does not load into another); -DHAMSTRIP_PYTHON_EXECUTABLE=...
# picks another one, which then needs pybind11's headers, numpy and pytest of its own.
if(EXISTS /usr/bin/python3)
  set(HAMSTRIP_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the hamstrip module is built for")
else()
  set(HAMSTRIP_PYTHON_EXECUTABLE "" CACHE FILEPATH "the Python the hamstrip module is built for")
endif()
if(HAMSTRIP_PYTHON_EXECUTABLE)
  set(Python3_EXECUTABLE "${HAMSTRIP_PYTHON_EXECUTABLE}")
endif()

# ctest reads tests from folders where testing is enabled, and the top level enables it only
# after tools/ is configured: the tests are added to the top-level folder once it is done.
function(hamstrip_python_tests what source binary python)
  if(what STREQUAL "missing")
    add_test(NAME "python: module not built (pybind11 or Python 3 missing)" COMMAND ${CMAKE_COMMAND} -E false)
    set_tests_properties("python: module not built (pybind11 or Python 3 missing)" PROPERTIES DISABLED TRUE)
    return()
  endif()
  set(env PYTHONPATH=${binary} PYTHONDONTWRITEBYTECODE=1
      HAMSTRIP_CLI=$<TARGET_FILE:hamstrip> HAMSTRIP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      HAMSTRIP_SHARED_MODELS=${PROJECT_SOURCE_DIR}/../shared/models
      HAMSTRIP_INSTALL_CHECK=${CMAKE_COMMAND}|${PROJECT_BINARY_DIR}|${HAMSTRIP_PYTHON_INSTALL_DIR})
  file(GLOB tests CONFIGURE_DEPENDS ${source}/tests/test_*.py)
  foreach(test_file ${tests})
    get_filename_component(topic ${test_file} NAME_WE)
    string(REPLACE "test_" "" topic ${topic})
    add_test(NAME "python: ${topic}"
             COMMAND ${python} -m pytest -q -p no:cacheprovider --rootdir=${source}/tests ${test_file})
    set_tests_properties("python: ${topic}" PROPERTIES ENVIRONMENT "${env}")
  endforeach()
endfunction()
macro(hamstrip_python_defer_tests what)
  cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL hamstrip_python_tests
                            [[${what}]] [[${CMAKE_CURRENT_SOURCE_DIR}]] [[${CMAKE_CURRENT_BINARY_DIR}]]
                            [[${Python3_EXECUTABLE}]])")
endmacro()

# tools/python/bench/overhead.py sets hamstrip.strip() against this program (built on request).
add_executable(hamstrip_core_stages EXCLUDE_FROM_ALL bench/core_stages.cpp ${PROJECT_SOURCE_DIR}/tools/cli/heap_policy.cpp)
target_include_directories(hamstrip_core_stages PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
target_link_libraries(hamstrip_core_stages PRIVATE hamstrip::core)

# A module built with ASan or libFuzzer's instrumentation cannot be loaded into an uninstrumented
# interpreter, so the sanitizer and fuzzer builds leave it out altogether.
if(HAMSTRIP_SANITIZE OR HAMSTRIP_BUILD_FUZZERS)
  message(STATUS "hamstrip: Python module not built: sanitizer or fuzzer build (docs/python.md)")
  return()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# The option is cached only once its prerequisites are there, so that installing pybind11 later
# turns the module on at the next configure instead of leaving a stale OFF behind.
if(DEFINED HAMSTRIP_BUILD_PYTHON AND NOT HAMSTRIP_BUILD_PYTHON)
  message(STATUS "hamstrip: Python module not built (HAMSTRIP_BUILD_PYTHON=OFF)")
  return()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(HAMSTRIP_BUILD_PYTHON)
    message(FATAL_ERROR "HAMSTRIP_BUILD_PYTHON is ON but Python 3 (${HAMSTRIP_PYTHON_EXECUTABLE}) or pybind11 "
                        "was not found: run scripts/setup.sh (pybind11-dev python3-dev python3-numpy python3-pytest)")
  endif()
  message(WARNING "hamstrip: Python module not built: Python 3 with its headers (${HAMSTRIP_PYTHON_EXECUTABLE}) "
                  "or pybind11 not found; scripts/setup.sh installs them")
  if(HAMSTRIP_BUILD_TESTS)
    # Not silent: ctest lists this one as disabled instead of passing without the module's tests.
    hamstrip_python_defer_tests(missing)
  endif()
  return()
endif()
option(HAMSTRIP_BUILD_PYTHON "Build the hamstrip Python module (pybind11)" ON)

# The static libraries go into a shared object, so their code must be position independent.
set_target_properties(hamstrip_core hamstrip_subdiv hamstrip_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

# hamstrip/_hamstrip.*.so beside a copy of hamstrip/__init__.py: the build folder is importable.
file(GLOB HAMSTRIP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Two pieces of the CLI compiled in: its JSON statistics (strip_report.cpp), so that .stats has
# their keys and values, and its heap policy (heap_policy.cpp) for hamstrip.keep_freed_memory().
pybind11_add_module(hamstrip_python MODULE ${HAMSTRIP_PYTHON_SOURCES} ${PROJECT_SOURCE_DIR}/tools/cli/strip_report.cpp
                    ${PROJECT_SOURCE_DIR}/tools/cli/heap_policy.cpp)
set_target_properties(hamstrip_python PROPERTIES OUTPUT_NAME _hamstrip
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hamstrip)
target_include_directories(hamstrip_python PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
target_link_libraries(hamstrip_python PRIVATE hamstrip::core hamstrip::subdiv hamstrip_io nlohmann_json::nlohmann_json)
# Keep the static libraries' symbols out of the module's dynamic symbol table.
target_link_options(hamstrip_python PRIVATE -Wl,--exclude-libs,ALL)
hamstrip_warnings(hamstrip_python)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hamstrip/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/hamstrip/__init__.py
                           ${CMAKE_CURRENT_BINARY_DIR}/hamstrip/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hamstrip/__init__.py)
add_custom_target(hamstrip_python_package ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/hamstrip/__init__.py)

# cmake --install: the package into the prefix's site directory for that interpreter
# (lib/python3.X/dist-packages for Debian's python3, site-packages for others).
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sysconfig; print('dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else 'site-packages')"
                OUTPUT_VARIABLE HAMSTRIP_SITE_NAME OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HAMSTRIP_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${HAMSTRIP_SITE_NAME}"
    CACHE STRING "where cmake --install puts the hamstrip Python package, relative to the prefix")
install(TARGETS hamstrip_python LIBRARY DESTINATION ${HAMSTRIP_PYTHON_INSTALL_DIR}/hamstrip COMPONENT python)
install(FILES hamstrip/__init__.py DESTINATION ${HAMSTRIP_PYTHON_INSTALL_DIR}/hamstrip COMPONENT python)

if(HAMSTRIP_BUILD_TESTS)
  hamstrip_python_defer_tests(module)
endif()
