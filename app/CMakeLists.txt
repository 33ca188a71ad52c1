# The iksph app: `iksph run|check scene.toml` (issue #5). Needs toml++ (>= 3) and CLI11 (>= 2);
# without them the app is skipped with a message and the rest of the project builds.
#
# Two ways in:
#   - from the top-level project: add_subdirectory(app) (target iksph::iksph exists);
#   - standalone: cmake -S app -B build/app (adds the library from .. and the tests in
#     ../tests/app).
# Options:
#   IKSPH_APP_ALL_CONFIGURATIONS (ON): build all 8 configurations (kernel {cubic_spline,
#     wendland_c2} x criterion {mohr_coulomb, rankine} x pair rule {paper, shielded}), one
#     translation unit each; OFF builds only the 2P-IKSPH default (quick builds).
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

set(_app_kernels "iksph::cubic_spline<2>")
set(_app_criteria "iksph::mohr_coulomb<>")
set(_app_rules "iksph::paper_pair_rule<>")
if(IKSPH_APP_ALL_CONFIGURATIONS)
  list(APPEND _app_kernels "iksph::wendland_c2<2>")
  list(APPEND _app_criteria "iksph::rankine<>")
  list(APPEND _app_rules "iksph::shielded_pair_rule<>" "iksph::extrapolated_pair_rule<double, true>")
endif()
set(_app_instances "")
set(_n 0)
foreach(IKSPH_APP_KERNEL IN LISTS _app_kernels)
  foreach(IKSPH_APP_CRITERION IN LISTS _app_criteria)
    foreach(IKSPH_APP_RULE IN LISTS _app_rules)
      set(_tu "${CMAKE_CURRENT_BINARY_DIR}/instances/instance_${_n}.cpp")
      configure_file(instance.cpp.in "${_tu}" @ONLY)
      list(APPEND _app_instances "${_tu}")
      math(EXPR _n "${_n} + 1")
    endforeach()
  endforeach()
endforeach()

add_executable(iksph_app
  main.cpp scene.cpp output.cpp dispatch.cpp ${_app_instances})
set_target_properties(iksph_app PROPERTIES OUTPUT_NAME iksph)
target_include_directories(iksph_app PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(iksph_app PRIVATE
  IKSPH_APP_ALL_CONFIGURATIONS=$<BOOL:${IKSPH_APP_ALL_CONFIGURATIONS}>)
target_link_libraries(iksph_app PRIVATE iksph::iksph tomlplusplus::tomlplusplus CLI11::CLI11)
if(TARGET iksph_warnings)
  target_link_libraries(iksph_app PRIVATE iksph_warnings)
endif()
if(IKSPH_INSTALL)
  install(TARGETS iksph_app RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

if(_iksph_app_standalone)
  include(CTest)
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../tests/app" tests_app)
endif()
