# iksph tests: Catch2 unit and validation groups, header self-containment, packaging consumers.
#
# Conventions (no need to edit this file to add tests):
#   tests/unit/**/*.cpp       -> executable iksph_unit_tests, ctest "unit/<case>", label unit
#   tests/validation/**/*.cpp -> executable iksph_validation_tests, ctest "validation/<case>",
#                                label validation
#   Validation cases tagged [slow] get the label "slow" instead of "validation": `ctest -LE slow`
#   skips them, `ctest -L slow` runs only them. Unit tests are all fast: [slow] means nothing there.
#   (Until the first [slow] case exists, the build prints a harmless CMake warning from Catch2's
#   discovery: "iksph_validation_tests contains no tests!".)
#   tests/<dir>/CMakeLists.txt (any other folder) is added with add_subdirectory.
# The CATCH_CONFIG_MAIN translation unit tests/unit/main.cpp is compiled once and shared.

find_package(Catch2 REQUIRED)

# ctest runs two tests at once on two cores: one OpenMP thread each, waiting passively, so that
# tests never oversubscribe the machine. Tests of thread-count independence set their own counts.
set(_iksph_test_env "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
include(Catch)

add_library(iksph_catch_main OBJECT unit/main.cpp)
target_link_libraries(iksph_catch_main PRIVATE Catch2::Catch2 iksph_warnings)

# iksph_add_catch_group(<target> <folder> <label> [SPLIT_SLOW]): one executable from
# <folder>/**/*.cpp, created only when that folder holds sources.
function(iksph_add_catch_group target folder label)
  cmake_parse_arguments(PARSE_ARGV 3 arg "SPLIT_SLOW" "" "")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  list(REMOVE_ITEM sources "${CMAKE_CURRENT_SOURCE_DIR}/unit/main.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE iksph_catch_main iksph::iksph iksph_warnings
                                          Catch2::Catch2)
  # Shared test helpers may live in tests/ and be included as "support/xyz.hpp".
  # The validation cases shared with the examples are included as "cases/xyz.hpp".
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                                               "${PROJECT_SOURCE_DIR}/examples")
  if(NOT arg_SPLIT_SLOW)
    catch_discover_tests(${target} TEST_PREFIX "${label}/" PROPERTIES LABELS "${label}" ENVIRONMENT "${_iksph_test_env}")
    return()
  endif()
  catch_discover_tests(${target}
    TEST_SPEC "~[slow]"
    TEST_PREFIX "${label}/"
    PROPERTIES LABELS "${label}" ENVIRONMENT "${_iksph_test_env}")
  catch_discover_tests(${target}
    TEST_SPEC "[slow]"
    TEST_PREFIX "${label}/"
    PROPERTIES LABELS "slow" ENVIRONMENT "${_iksph_test_env}")
endfunction()

iksph_add_catch_group(iksph_unit_tests unit unit)
iksph_add_catch_group(iksph_validation_tests validation validation SPLIT_SLOW)

# --- Every public header compiles on its own, twice (include guards) ---------------------------
# One generated translation unit per header, plus one that includes them all: linking them together
# also catches a non-inline definition in a header (multiple definition).
file(GLOB_RECURSE _iksph_headers CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}/include"
     "${PROJECT_SOURCE_DIR}/include/iksph/*.hpp")
list(SORT _iksph_headers)
set(_hsc_dir "${CMAKE_CURRENT_BINARY_DIR}/headers_self_contained")
set(_hsc_sources "")
set(_hsc_all "// Generated: includes every iksph header.\n")
foreach(_header IN LISTS _iksph_headers)
  set(_tu "${_hsc_dir}/${_header}.cpp")
  set(_include "#include <${_header}>\n")
  file(CONFIGURE OUTPUT "${_tu}" CONTENT "// Generated.\n${_include}${_include}")
  list(APPEND _hsc_sources "${_tu}")
  string(APPEND _hsc_all "#include <${_header}>\n")
endforeach()
file(CONFIGURE OUTPUT "${_hsc_dir}/all_headers.cpp" CONTENT "${_hsc_all}")
file(CONFIGURE OUTPUT "${_hsc_dir}/main.cpp" CONTENT "int main() { return 0; }\n")

add_library(iksph_headers_self_contained OBJECT ${_hsc_sources} "${_hsc_dir}/all_headers.cpp")
target_link_libraries(iksph_headers_self_contained PRIVATE iksph::iksph iksph_warnings)
add_executable(iksph_headers_self_contained_check "${_hsc_dir}/main.cpp")
target_link_libraries(iksph_headers_self_contained_check
  PRIVATE iksph_headers_self_contained iksph::iksph)
add_test(NAME compile/headers_self_contained COMMAND iksph_headers_self_contained_check)
set_tests_properties(compile/headers_self_contained PROPERTIES LABELS compile)

# --- Packaging: find_package after install, and add_subdirectory --------------------------------
foreach(_mode IN ITEMS find_package add_subdirectory)
  add_test(NAME package/${_mode}
    COMMAND "${CMAKE_COMMAND}"
      "-DIKSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_${_mode}"
      "-DMODE=${_mode}"
      "-DEXPECTED_VERSION=${PROJECT_VERSION}"
      "-DGENERATOR=${CMAKE_GENERATOR}"
      "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake")
  set_tests_properties(package/${_mode} PROPERTIES LABELS package TIMEOUT 600)
endforeach()

# --- The floors of include/iksph (docs/architecture.md): no include upwards, no cycles ----------
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME package/include_floors
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_includes.py"
            "${PROJECT_SOURCE_DIR}/include")
  set_tests_properties(package/include_floors PROPERTIES LABELS package TIMEOUT 60)
else()
  message(WARNING "iksph: no Python 3 interpreter; the include-floor check is not registered")
endif()

# --- Further groups with their own CMakeLists.txt (e.g. must-not-compile tests) -----------------
file(GLOB _iksph_test_subdirs CONFIGURE_DEPENDS LIST_DIRECTORIES false
     "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
foreach(_cml IN LISTS _iksph_test_subdirs)
  get_filename_component(_dir "${_cml}" DIRECTORY)
  get_filename_component(_name "${_dir}" NAME)
  if(NOT _name MATCHES "^(unit|validation|package)$")
    add_subdirectory("${_dir}")
  endif()
endforeach()
