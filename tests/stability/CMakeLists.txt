# Stability stress tests (issue #6): one Catch2 executable from tests/stability/*.cpp, built like
# iksph_add_catch_group in tests/CMakeLists.txt on the shared main object iksph_catch_main.
#   ctest -L stability -LE slow the quick ones (label "stability", part of `ctest -LE slow`;
#                               -L is a regular expression, so -L stability alone also matches
#                               stability_slow)
#   ctest -L stability_slow     the 10^5-step runs (Catch tag [slow]; labels "stability_slow" and
#                               "slow", so `ctest -LE slow` skips them)
# IKSPH_STABILITY_CSV=<dir> makes the runs write the CSV that scripts/plot_stability.py plots.
file(GLOB _stability_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT _stability_sources)
  return()
endif()
add_executable(iksph_stability_tests ${_stability_sources})
target_link_libraries(iksph_stability_tests PRIVATE iksph_catch_main iksph::iksph iksph_warnings
                                                    Catch2::Catch2)
# "stability/..." (this folder's helpers), "support/..." and "cases/..." as in the other groups.
target_include_directories(iksph_stability_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests"
                                                         "${PROJECT_SOURCE_DIR}/examples")
catch_discover_tests(iksph_stability_tests
  TEST_SPEC "~[slow]"
  TEST_PREFIX "stability/"
  PROPERTIES LABELS "stability" ENVIRONMENT "${_iksph_test_env}")
catch_discover_tests(iksph_stability_tests
  TEST_SPEC "[slow]"
  TEST_PREFIX "stability/"
  PROPERTIES LABELS "stability_slow;slow" ENVIRONMENT "${_iksph_test_env}" TIMEOUT 1800)
