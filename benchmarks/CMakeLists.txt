# iksph benchmarks: one Google Benchmark executable per benchmarks/*.cpp, each also a tiny ctest.
#
# Conventions (no need to edit this file):
#   benchmarks/<name>.cpp -> target iksph_benchmark_<name>, binary <build>/benchmarks/<name>,
#   linked with benchmark::benchmark_main (so no BENCHMARK_MAIN() needed), and ctest
#   "benchmark/<name>" (label benchmark) that runs it with --benchmark_min_time=0.01 so it keeps
#   building and running.
#   A line "// ctest-filter: <regex>" in the file restricts that smoke run to the matching
#   benchmarks (--benchmark_filter=<regex>), e.g. to the smallest sizes.
#   IKSPH_BENCHMARK_FILTER (cache) overrides the filter for every benchmark when set.

find_package(benchmark REQUIRED)

set(IKSPH_BENCHMARK_FILTER "" CACHE STRING
    "If set, the --benchmark_filter of every benchmark smoke test")

file(GLOB _iksph_benchmarks CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_source IN LISTS _iksph_benchmarks)
  get_filename_component(_name "${_source}" NAME_WE)
  set(_target iksph_benchmark_${_name})
  add_executable(${_target} "${_source}")
  set_target_properties(${_target} PROPERTIES OUTPUT_NAME ${_name})
  target_link_libraries(${_target} PRIVATE iksph::iksph iksph_warnings benchmark::benchmark_main)

  set(_filter "${IKSPH_BENCHMARK_FILTER}")
  if(_filter STREQUAL "")
    file(STRINGS "${_source}" _filter_line REGEX "^// ctest-filter:" LIMIT_COUNT 1)
    string(REGEX REPLACE "^// ctest-filter:[ \t]*" "" _filter "${_filter_line}")
    string(STRIP "${_filter}" _filter)
  endif()
  set(_args --benchmark_min_time=0.01)
  if(NOT _filter STREQUAL "")
    list(APPEND _args "--benchmark_filter=${_filter}")
  endif()
  add_test(NAME benchmark/${_name} COMMAND ${_target} ${_args})
  # A benchmark that calls SkipWithError (a failed self-check) still exits 0: fail on its text.
  set_tests_properties(benchmark/${_name} PROPERTIES LABELS benchmark
                       FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endforeach()
