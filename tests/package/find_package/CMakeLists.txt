# Packaging test: a downstream project that uses an installed iksph through find_package.
cmake_minimum_required(VERSION 3.21)
project(iksph_find_package_consumer LANGUAGES CXX)

# Empty unless the driver asks for a version (it does, to exercise iksphConfigVersion.cmake).
set(IKSPH_REQUESTED_VERSION "" CACHE STRING "Version passed to find_package(iksph)")

find_package(iksph ${IKSPH_REQUESTED_VERSION} CONFIG REQUIRED)

add_executable(iksph_consumer main.cpp)
target_link_libraries(iksph_consumer PRIVATE iksph::iksph)
