# Packaging test driver, run by ctest (package/find_package, package/add_subdirectory).
#
#   cmake -DIKSPH_SOURCE_DIR=<repo> -DWORK_DIR=<scratch> -DMODE=find_package|add_subdirectory
#         -DEXPECTED_VERSION=<x.y.z> [-DGENERATOR=<gen>] [-DCXX_COMPILER=<c++>]
#         -P run_consumer.cmake
#
# find_package:     configure a fresh build of the repo (tests, benchmarks, examples off),
#                   install it to WORK_DIR/prefix, then configure, build and run
#                   tests/package/find_package with CMAKE_PREFIX_PATH=WORK_DIR/prefix; also check
#                   that a request for the next minor version is refused (SameMinorVersion).
# add_subdirectory: configure, build and run tests/package/add_subdirectory against the repo.
# The consumer must print "iksph <EXPECTED_VERSION>" and exit 0. WORK_DIR is wiped first and
# removed on success; on failure it is kept for inspection.

foreach(_var IN ITEMS IKSPH_SOURCE_DIR WORK_DIR MODE EXPECTED_VERSION)
  if(NOT DEFINED ${_var} OR "${${_var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${_var}=... is required")
  endif()
endforeach()
if(NOT MODE MATCHES "^(find_package|add_subdirectory)$")
  message(FATAL_ERROR "run_consumer.cmake: MODE is find_package or add_subdirectory, not '${MODE}'")
endif()

set(_config Release)
set(_common_args "-DCMAKE_BUILD_TYPE=${_config}")
if(GENERATOR)
  list(APPEND _common_args -G "${GENERATOR}")
endif()
if(CXX_COMPILER)
  list(APPEND _common_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()

# _iksph_step(<description> <command...>): run a command, fail with its output if it fails.
# Its merged stdout/stderr is left in _step_output.
function(_iksph_step what)
  message(STATUS "${MODE}: ${what}")
  execute_process(COMMAND ${ARGN}
                  RESULT_VARIABLE _rc
                  OUTPUT_VARIABLE _out
                  ERROR_VARIABLE _out)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${MODE}: ${what} failed (${_rc}):\n${_out}\n"
                        "Scratch directory kept for inspection: ${WORK_DIR}")
  endif()
  set(_step_output "${_out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(_consumer_src "${IKSPH_SOURCE_DIR}/tests/package/${MODE}")
set(_consumer_build "${WORK_DIR}/consumer")

if(MODE STREQUAL "find_package")
  set(_prefix "${WORK_DIR}/prefix")
  _iksph_step("configure iksph" "${CMAKE_COMMAND}" -S "${IKSPH_SOURCE_DIR}" -B "${WORK_DIR}/iksph"
    ${_common_args}
    -DIKSPH_BUILD_TESTS=OFF -DIKSPH_BUILD_BENCHMARKS=OFF -DIKSPH_BUILD_EXAMPLES=OFF
    -DIKSPH_BUILD_APP=OFF  # the library is what a consumer finds; the app has its own tests
    -DIKSPH_INSTALL=ON "-DCMAKE_INSTALL_PREFIX=${_prefix}")
  _iksph_step("build iksph" "${CMAKE_COMMAND}" --build "${WORK_DIR}/iksph" --config ${_config})
  _iksph_step("install iksph" "${CMAKE_COMMAND}" --install "${WORK_DIR}/iksph" --config ${_config}
    --prefix "${_prefix}")
  foreach(_f IN ITEMS include/iksph/version.hpp
                      share/cmake/iksph/iksphConfig.cmake
                      share/cmake/iksph/iksphConfigVersion.cmake
                      share/cmake/iksph/iksphTargets.cmake)
    if(NOT EXISTS "${_prefix}/${_f}")
      message(FATAL_ERROR "${MODE}: the install lacks ${_f} (prefix ${_prefix})")
    endif()
  endforeach()

  string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _major_minor "${EXPECTED_VERSION}")
  set(_major ${CMAKE_MATCH_1})
  math(EXPR _next_minor "${CMAKE_MATCH_2} + 1")
  set(_consumer_args ${_common_args} "-DCMAKE_PREFIX_PATH=${_prefix}"
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)

  # The version file must refuse a newer minor version.
  message(STATUS "${MODE}: find_package(iksph ${_major}.${_next_minor}) must fail")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${_consumer_src}" -B "${WORK_DIR}/refused"
                    ${_consumer_args} "-DIKSPH_REQUESTED_VERSION=${_major}.${_next_minor}"
                  RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    message(FATAL_ERROR "${MODE}: find_package(iksph ${_major}.${_next_minor}) accepted "
                        "iksph ${EXPECTED_VERSION}")
  endif()

  _iksph_step("configure consumer" "${CMAKE_COMMAND}" -S "${_consumer_src}" -B "${_consumer_build}"
    ${_consumer_args} "-DIKSPH_REQUESTED_VERSION=${_major_minor}")
  # It must have found the package just installed, not another one on the machine.
  file(STRINGS "${_consumer_build}/CMakeCache.txt" _iksph_dir REGEX "^iksph_DIR:")
  string(REGEX REPLACE "^iksph_DIR:[A-Z]+=" "" _iksph_dir "${_iksph_dir}")
  file(REAL_PATH "${_iksph_dir}" _iksph_dir)
  file(REAL_PATH "${_prefix}/share/cmake/iksph" _expected_dir)
  if(NOT _iksph_dir STREQUAL _expected_dir)
    message(FATAL_ERROR "${MODE}: the consumer found iksph in '${_iksph_dir}', "
                        "not in the fresh install '${_expected_dir}'")
  endif()
else()
  _iksph_step("configure consumer" "${CMAKE_COMMAND}" -S "${_consumer_src}" -B "${_consumer_build}"
    ${_common_args} "-DIKSPH_SOURCE_DIR=${IKSPH_SOURCE_DIR}")
endif()

_iksph_step("build consumer" "${CMAKE_COMMAND}" --build "${_consumer_build}" --config ${_config})

file(GLOB_RECURSE _exe LIST_DIRECTORIES false
     "${_consumer_build}/iksph_consumer" "${_consumer_build}/iksph_consumer.exe")
list(FILTER _exe EXCLUDE REGEX "/iksph_build/")
list(LENGTH _exe _n)
if(NOT _n EQUAL 1)
  message(FATAL_ERROR "${MODE}: expected one iksph_consumer executable, found: '${_exe}'")
endif()
_iksph_step("run consumer" "${_exe}")
string(STRIP "${_step_output}" _printed)
message(STATUS "${MODE}: consumer printed '${_printed}'")
if(NOT _printed STREQUAL "iksph ${EXPECTED_VERSION}")
  message(FATAL_ERROR "${MODE}: expected 'iksph ${EXPECTED_VERSION}', got '${_printed}'")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "${MODE}: passed")
