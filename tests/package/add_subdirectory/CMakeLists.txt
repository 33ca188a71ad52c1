# Packaging test: a downstream project that vendors the iksph source tree with add_subdirectory.
cmake_minimum_required(VERSION 3.21)
project(iksph_add_subdirectory_consumer LANGUAGES CXX)

set(IKSPH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../.." CACHE PATH "The iksph source tree")

set(IKSPH_BUILD_TESTS OFF)
set(IKSPH_BUILD_BENCHMARKS OFF)
set(IKSPH_BUILD_EXAMPLES OFF)
add_subdirectory("${IKSPH_SOURCE_DIR}" iksph_build)

add_executable(iksph_consumer main.cpp)
target_link_libraries(iksph_consumer PRIVATE iksph::iksph)
