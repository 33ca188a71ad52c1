# Fuzzing the app's scene parser and validator (issue #6; fuzz/README.md).
#
#   fuzz_replay  (GCC or Clang; built when the app is): feeds files to the fuzz target without
#                libFuzzer; the test fuzz/replay_corpus (label "fuzz") replays fuzz/corpus/,
#                fuzz/findings/, the shipped scenes and the bad scenes through the normal build of
#                app/scene.cpp and checks that each one is a valid scene keeping the invariants or
#                a scene_error.
#   fuzz_scene   (IKSPH_BUILD_FUZZ=ON, Clang only): the libFuzzer binary with ASan and UBSan,
#                toml++ compiled in (header-only) so that its parser is instrumented too.
#                `bash fuzz/run.sh [seconds]` builds and runs it without CMake.
#
# Added from the top level after the app: add_subdirectory(fuzz) (needs the app's toml++).
# Both targets force-include toml_assert.hpp and build without NDEBUG (toml++'s assertions are
# what catches finding 1).
option(IKSPH_BUILD_FUZZ "Build the libFuzzer target fuzz_scene (Clang only)" OFF)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(STATUS "iksph fuzz: skipped (needs GCC or Clang for -include)")
  return()
endif()
find_package(tomlplusplus 3 QUIET CONFIG)
if(tomlplusplus_FOUND)
  set(_fuzz_toml tomlplusplus::tomlplusplus)
else()
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IKSPH_FUZZ_TOMLPP QUIET IMPORTED_TARGET tomlplusplus>=3)
  endif()
  if(NOT IKSPH_FUZZ_TOMLPP_FOUND)
    message(STATUS "iksph fuzz: skipped (toml++ 3 not found; Debian: libtomlplusplus-dev)")
    return()
  endif()
  set(_fuzz_toml PkgConfig::IKSPH_FUZZ_TOMLPP)
endif()

get_filename_component(_fuzz_root "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
# header_only ON: toml++ compiled into the target (instrumented with it); OFF: as the app links
# it (Debian's package: the shared libtomlplusplus, TOML_HEADER_ONLY=0).
function(iksph_fuzz_target name header_only)
  add_executable(${name} ${ARGN} fuzz_scene.cpp "${_fuzz_root}/app/scene.cpp")
  # scene.cpp reads the app's table (app/configurations.hpp), which names the library's policies.
  target_include_directories(${name} PRIVATE "${_fuzz_root}/app" "${_fuzz_root}/include")
  target_link_libraries(${name} PRIVATE Eigen3::Eigen)
  target_compile_features(${name} PRIVATE cxx_std_20)
  # After CMAKE_CXX_FLAGS_<CONFIG> on the command line: -UNDEBUG wins over Release's -DNDEBUG.
  target_compile_options(${name} PRIVATE -UNDEBUG -include
                                         "${CMAKE_CURRENT_SOURCE_DIR}/toml_assert.hpp")
  if(header_only)
    get_target_property(_inc ${_fuzz_toml} INTERFACE_INCLUDE_DIRECTORIES)
    if(_inc)
      target_include_directories(${name} SYSTEM PRIVATE ${_inc})
    endif()
    target_compile_definitions(${name} PRIVATE TOML_HEADER_ONLY=1)
  else()
    target_link_libraries(${name} PRIVATE ${_fuzz_toml})
  endif()
  if(TARGET iksph_warnings)
    target_link_libraries(${name} PRIVATE iksph_warnings)
  endif()
endfunction()

iksph_fuzz_target(fuzz_replay OFF replay.cpp)
add_test(NAME fuzz/replay_corpus
  COMMAND fuzz_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${CMAKE_CURRENT_SOURCE_DIR}/findings"
          "${_fuzz_root}/scenes/paper" "${_fuzz_root}/scenes/examples"
          "${_fuzz_root}/tests/app/bad")
set_tests_properties(fuzz/replay_corpus PROPERTIES LABELS fuzz
  ENVIRONMENT "IKSPH_FUZZ_FINDINGS=${CMAKE_CURRENT_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "fuzz_replay: [0-9]+ inputs, no finding")

if(IKSPH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IKSPH_BUILD_FUZZ: libFuzzer needs Clang (found ${CMAKE_CXX_COMPILER_ID}); "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ or use fuzz/run.sh")
  endif()
  iksph_fuzz_target(fuzz_scene ON)
  target_compile_options(fuzz_scene PRIVATE -g -fno-omit-frame-pointer
                         -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
