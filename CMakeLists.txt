# iksph: header-only C++20 SPH for fracturing solids (2P-IKSPH). Top-level build and package.
cmake_minimum_required(VERSION 3.21...3.25)

# One source of truth for the version: include/iksph/version.hpp.
set(_iksph_version_header "${CMAKE_CURRENT_SOURCE_DIR}/include/iksph/version.hpp")
file(STRINGS "${_iksph_version_header}" _iksph_version_lines
     REGEX "^#define IKSPH_VERSION_(MAJOR|MINOR|PATCH)[ \t]+[0-9]+")
foreach(_part IN ITEMS MAJOR MINOR PATCH)
  if(NOT _iksph_version_lines MATCHES "IKSPH_VERSION_${_part}[ \t]+([0-9]+)")
    message(FATAL_ERROR "iksph: cannot read IKSPH_VERSION_${_part} from ${_iksph_version_header}")
  endif()
  set(_iksph_version_${_part} "${CMAKE_MATCH_1}")
endforeach()
set(_iksph_version "${_iksph_version_MAJOR}.${_iksph_version_MINOR}.${_iksph_version_PATCH}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_iksph_version_header}")

project(iksph
  VERSION ${_iksph_version}
  DESCRIPTION "Header-only C++20 smoothed particle hydrodynamics of fracturing solids"
  LANGUAGES CXX)

option(IKSPH_WITH_OPENMP "Link OpenMP::OpenMP_CXX into iksph::iksph when OpenMP is found" ON)
option(IKSPH_BUILD_TESTS "Build the iksph tests" ${PROJECT_IS_TOP_LEVEL})
option(IKSPH_BUILD_BENCHMARKS "Build the iksph benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(IKSPH_BUILD_EXAMPLES "Build the iksph examples" ${PROJECT_IS_TOP_LEVEL})
option(IKSPH_WARNINGS_AS_ERRORS "Add -Werror to iksph's own tests, benchmarks and examples" OFF)
option(IKSPH_INSTALL "Generate the install rules of iksph" ${PROJECT_IS_TOP_LEVEL})
option(IKSPH_NATIVE
       "Compile iksph's own tests, benchmarks, examples and app for this machine (-march=native)"
       OFF)
option(IKSPH_BUILD_APP
       "Build the iksph app (needs toml++ 3 and CLI11 2; skipped with a message without them)"
       ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)

# --- Dependencies -------------------------------------------------------------------------------
# No version in the request: Eigen 3.4 and Eigen 5 accept no common version request.
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 REQUIRED NO_MODULE)
  if(Eigen3_VERSION VERSION_LESS 3.4)
    message(FATAL_ERROR
      "iksph needs Eigen 3.4 or newer, found Eigen ${Eigen3_VERSION} in ${Eigen3_DIR}. "
      "On Debian 12: apt-get install libeigen3-dev; elsewhere point Eigen3_DIR at a newer Eigen.")
  endif()
endif()

set(IKSPH_USES_OPENMP OFF)
if(IKSPH_WITH_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    set(IKSPH_USES_OPENMP ON)
  else()
    message(STATUS "iksph: OpenMP not found, building without it")
  endif()
endif()

# --- The library --------------------------------------------------------------------------------
add_library(iksph INTERFACE)
add_library(iksph::iksph ALIAS iksph)
target_compile_features(iksph INTERFACE cxx_std_20)
target_include_directories(iksph INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(iksph INTERFACE Eigen3::Eigen)
if(IKSPH_USES_OPENMP)
  target_link_libraries(iksph INTERFACE OpenMP::OpenMP_CXX)
endif()

# Warnings for iksph's own targets only (tests, benchmarks, examples); never exported.
add_library(iksph_warnings INTERFACE)
target_compile_options(iksph_warnings INTERFACE
  $<$<CXX_COMPILER_ID:MSVC>:/W4 $<$<BOOL:${IKSPH_WARNINGS_AS_ERRORS}>:/WX>>
  $<$<NOT:$<CXX_COMPILER_ID:MSVC>>:-Wall -Wextra -Wpedantic
                                   $<$<BOOL:${IKSPH_WARNINGS_AS_ERRORS}>:-Werror>>)
# The same own targets, optionally built for this machine's instruction set (FMA, AVX): 1.2-1.4x
# faster steps here (docs/performance.md). Users of the library choose their own flags.
if(IKSPH_NATIVE AND NOT MSVC)
  target_compile_options(iksph_warnings INTERFACE -march=native)
endif()

# --- Tests, benchmarks, examples ----------------------------------------------------------------
if(IKSPH_BUILD_TESTS OR IKSPH_BUILD_BENCHMARKS)
  enable_testing()
endif()
# The app before the tests: tests/app/CMakeLists.txt needs its target iksph_app.
if(IKSPH_BUILD_APP)
  add_subdirectory(app)
endif()
if(IKSPH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# Fuzzing (issue #6): the corpus replay test fuzz/replay_corpus; -DIKSPH_BUILD_FUZZ=ON (clang)
# adds the libFuzzer target fuzz_scene (fuzz/README.md).
if(IKSPH_BUILD_APP AND IKSPH_BUILD_TESTS AND TARGET iksph_app)
  add_subdirectory(fuzz)
endif()
if(IKSPH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(IKSPH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# --- Install and package ------------------------------------------------------------------------
if(IKSPH_INSTALL)
  include(CMakePackageConfigHelpers)
  # Header-only and architecture independent: the package lives under share/.
  set(IKSPH_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/iksph"
      CACHE STRING "Install directory of iksphConfig.cmake, relative to the prefix")

  install(DIRECTORY include/iksph
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
          FILES_MATCHING PATTERN "*.hpp")
  install(TARGETS iksph EXPORT iksphTargets)
  install(EXPORT iksphTargets
          NAMESPACE iksph::
          DESTINATION "${IKSPH_INSTALL_CMAKEDIR}")

  configure_package_config_file(cmake/iksphConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/iksphConfig.cmake"
    INSTALL_DESTINATION "${IKSPH_INSTALL_CMAKEDIR}")
  # SameMinorVersion: before 1.0 a minor release may break the API, so find_package(iksph 0.1)
  # accepts 0.1.x only (not 0.2). Revisit (SameMajorVersion) at 1.0.
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/iksphConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}"
    COMPATIBILITY SameMinorVersion
    ARCH_INDEPENDENT)
  install(FILES
            "${CMAKE_CURRENT_BINARY_DIR}/iksphConfig.cmake"
            "${CMAKE_CURRENT_BINARY_DIR}/iksphConfigVersion.cmake"
          DESTINATION "${IKSPH_INSTALL_CMAKEDIR}")
  install(FILES LICENSE README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")
endif()
