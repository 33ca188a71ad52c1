# The iksph app: `iksph run|check scene.toml` (issue #5). Needs toml++ (>= 3) and CLI11 (>= 2);
# without them the app is skipped with a message and the rest of the project builds.
#
# Two ways in:
#   - from the top-level project: add_subdirectory(app) (target iksph::iksph exists);
#   - standalone: cmake -S app -B build/app (adds the library from .. and the tests in
#     ../tests/app).
# Options:
#   IKSPH_APP_ALL_CONFIGURATIONS (ON): build every configuration of configurations.hpp (today 16:
#     kernel {cubic_spline, wendland_c2} x criterion {mohr_coulomb, rankine} x pair rule and
#     contact {paper, shielded, moving, paper with coulomb contact}), one translation unit each;
#     OFF builds only the 2P-IKSPH default (quick builds).
cmake_minimum_required(VERSION 3.21...3.25)

set(_iksph_app_standalone OFF)
if(NOT TARGET iksph::iksph)
  project(iksph_app LANGUAGES CXX)
  set(_iksph_app_standalone ON)
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/.." iksph_lib)
endif()

find_package(tomlplusplus 3 QUIET CONFIG)
if(NOT tomlplusplus_FOUND)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IKSPH_TOMLPP QUIET IMPORTED_TARGET tomlplusplus>=3)
    if(IKSPH_TOMLPP_FOUND)
      add_library(tomlplusplus::tomlplusplus ALIAS PkgConfig::IKSPH_TOMLPP)
      set(tomlplusplus_FOUND TRUE)
    endif()
  endif()
endif()
find_package(CLI11 2 QUIET CONFIG)

if(NOT tomlplusplus_FOUND OR NOT CLI11_FOUND)
  set(_missing "")
  if(NOT tomlplusplus_FOUND)
    list(APPEND _missing "toml++ 3 (Debian: libtomlplusplus-dev)")
  endif()
  if(NOT CLI11_FOUND)
    list(APPEND _missing "CLI11 2 (Debian: libcli11-dev)")
  endif()
  list(JOIN _missing ", " _missing)
  message(STATUS "iksph app: skipped, missing ${_missing}")
  return()
endif()

option(IKSPH_APP_ALL_CONFIGURATIONS
       "Build every kernel x criterion x pair-rule configuration into the iksph app" ON)
set(IKSPH_APP_CONFIGURATIONS "" CACHE STRING
    "Build only the first N configurations of the table (1: the defaults; 4: cubic spline x Mohr-Coulomb with every pair rule, presets::hydrofrac's included); empty: all, or 1 with IKSPH_APP_ALL_CONFIGURATIONS=OFF")

# The configurations: the product of the axes of configurations.hpp (kernels x criteria x
# pair_rules), read from its three axis<...> lists; one translation unit each (instance_<K>.cpp
# instantiates configuration<K>), so that -j builds them in parallel. dispatch.cpp checks the
# count against the header. OFF: only configuration 0, the defaults.
set(_app_table "${CMAKE_CURRENT_SOURCE_DIR}/configurations.hpp")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_app_table}")
file(READ "${_app_table}" _app_table_text)
set(_app_configurations 1)
foreach(_axis IN ITEMS kernels criteria pair_rules)
  if(NOT _app_table_text MATCHES "using ${_axis} = axis<([^<>;]*)>;")
    message(FATAL_ERROR "${_app_table}: cannot read the list 'using ${_axis} = axis<...>;'")
  endif()
  string(REPLACE "," ";" _entries "${CMAKE_MATCH_1}")
  list(LENGTH _entries _n_entries)
  math(EXPR _app_configurations "${_app_configurations} * ${_n_entries}")
endforeach()
set(_app_all ${_app_configurations})
if(NOT IKSPH_APP_CONFIGURATIONS STREQUAL "")
  if(NOT IKSPH_APP_CONFIGURATIONS MATCHES "^[1-9][0-9]*$" OR
     IKSPH_APP_CONFIGURATIONS GREATER _app_configurations)
    message(FATAL_ERROR "IKSPH_APP_CONFIGURATIONS must be an integer in [1, ${_app_configurations}] "
                        "(got '${IKSPH_APP_CONFIGURATIONS}')")
  endif()
  set(_app_configurations ${IKSPH_APP_CONFIGURATIONS})
elseif(NOT IKSPH_APP_ALL_CONFIGURATIONS)
  set(_app_configurations 1)
endif()
set(_app_instances "")
math(EXPR _last "${_app_configurations} - 1")
foreach(IKSPH_APP_CONFIGURATION RANGE ${_last})
  set(_tu "${CMAKE_CURRENT_BINARY_DIR}/instances/instance_${IKSPH_APP_CONFIGURATION}.cpp")
  configure_file(instance.cpp.in "${_tu}" @ONLY)
  list(APPEND _app_instances "${_tu}")
endforeach()
message(STATUS "iksph app: ${_app_configurations} configuration(s), one translation unit each")
# Whether every configuration is built (tests/app, in another scope, reads it: a cache entry).
if(_app_configurations EQUAL _app_all)
  set(IKSPH_APP_BUILT_ALL ON CACHE INTERNAL "every app configuration is built")
else()
  set(IKSPH_APP_BUILT_ALL OFF CACHE INTERNAL "every app configuration is built")
endif()

add_executable(iksph_app
  main.cpp scene.cpp output.cpp analysis.cpp dispatch.cpp sweep.cpp sweep_run.cpp
  ${_app_instances})
set_target_properties(iksph_app PROPERTIES OUTPUT_NAME iksph)
target_include_directories(iksph_app PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(iksph_app PRIVATE
  IKSPH_APP_CONFIGURATION_COUNT=${_app_configurations}
  IKSPH_APP_TABLE_COUNT=${_app_all})
# `iksph sweep` draws its charts with scripts/plot_sweep.py from here (or $IKSPH_SCRIPTS_DIR).
set_source_files_properties(sweep_run.cpp PROPERTIES COMPILE_DEFINITIONS
  "IKSPH_APP_SCRIPTS_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../scripts\"")
target_link_libraries(iksph_app PRIVATE iksph::iksph tomlplusplus::tomlplusplus CLI11::CLI11)
if(TARGET iksph_warnings)
  target_link_libraries(iksph_app PRIVATE iksph_warnings)
endif()
if(IKSPH_INSTALL)
  install(TARGETS iksph_app RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# The sweep's pieces in C++ (tests/app/test_sweep_parts.cpp, Catch2 with its own main): the JSON
# reader of summary.json, the field paths, the cases of a sweep file. Here, not in tests/app,
# because the toml++ target is visible in this folder only.
if(IKSPH_BUILD_TESTS OR _iksph_app_standalone)
  find_package(Catch2 2 QUIET)
  if(Catch2_FOUND)
    add_executable(iksph_app_unit "${CMAKE_CURRENT_SOURCE_DIR}/../tests/app/test_sweep_parts.cpp"
                                  sweep.cpp)
    target_include_directories(iksph_app_unit PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(iksph_app_unit PRIVATE tomlplusplus::tomlplusplus Catch2::Catch2)
    if(TARGET iksph_warnings)
      target_link_libraries(iksph_app_unit PRIVATE iksph_warnings)
    endif()
    add_test(NAME app/unit/sweep_parts COMMAND iksph_app_unit)
    set_tests_properties(app/unit/sweep_parts PROPERTIES LABELS app)
  endif()
endif()

if(_iksph_app_standalone)
  include(CTest)
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../tests/app" tests_app)
endif()
