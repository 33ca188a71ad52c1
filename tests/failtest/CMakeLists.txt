# Must-not-compile tests: each <case>.cpp puts a wrong type in one slot of a stepper
# configuration. Its first line, "// expect: <text>", names the diagnostic the build must print
# (the check_config message naming the concept), or "// expect: success" for the control case
# that proves the harness itself compiles a correct configuration.
#
# Each case is an EXCLUDE_FROM_ALL object library built by its ctest (label "compile"):
#   compile/<case>: cmake --build <build dir> --target iksph_failtest_<case>
# A failing case passes when the output contains the expected text and no "Built target" line
# (so a case that compiles by accident fails, whatever its output). The cases share the build
# tree, so they hold one RESOURCE_LOCK and never build concurrently.

file(GLOB _iksph_fail_cases CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(SORT _iksph_fail_cases)
foreach(_src IN LISTS _iksph_fail_cases)
  get_filename_component(_case "${_src}" NAME_WE)
  file(STRINGS "${_src}" _expect LIMIT_COUNT 1 REGEX "^// expect: ")
  if(NOT _expect)
    message(FATAL_ERROR "iksph failtest: ${_src} has no leading '// expect: <text>' line")
  endif()
  string(REGEX REPLACE "^// expect: " "" _expect "${_expect}")
  set(_target iksph_failtest_${_case})
  add_library(${_target} OBJECT EXCLUDE_FROM_ALL "${_src}")
  target_link_libraries(${_target} PRIVATE iksph::iksph)
  add_test(NAME compile/${_case}
    COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target ${_target} --config $<CONFIG>)
  set_tests_properties(compile/${_case} PROPERTIES
    LABELS compile
    RESOURCE_LOCK iksph_build_tree
    TIMEOUT 300)
  if(NOT _expect STREQUAL "success")
    # Match the text literally: escape the regular-expression metacharacters.
    string(REGEX REPLACE "([][.*+?^$()|\\\\])" "\\\\\\1" _regex "${_expect}")
    set_tests_properties(compile/${_case} PROPERTIES
      PASS_REGULAR_EXPRESSION "${_regex}"
      FAIL_REGULAR_EXPRESSION "Built target ${_target}")
  endif()
endforeach()
