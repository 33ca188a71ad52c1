# iksph examples: one executable per examples/*.cpp, plus any examples/<dir>/CMakeLists.txt.
#
# Conventions (no need to edit this file):
#   examples/<name>.cpp            -> executable <name> in <build>/examples/<name>
#   examples/<dir>/CMakeLists.txt  -> added with add_subdirectory; its executables also land in
#                                     <build>/examples/ (its build folder is examples/<dir>.d)
# All example binaries therefore sit side by side, e.g. build/release/examples/kirsch_hole.

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")

file(GLOB _iksph_examples CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_source IN LISTS _iksph_examples)
  get_filename_component(_name "${_source}" NAME_WE)
  add_executable(${_name} "${_source}")
  target_link_libraries(${_name} PRIVATE iksph::iksph iksph_warnings)
endforeach()

file(GLOB _iksph_example_dirs CONFIGURE_DEPENDS LIST_DIRECTORIES false
     "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
foreach(_cml IN LISTS _iksph_example_dirs)
  get_filename_component(_dir "${_cml}" DIRECTORY)
  get_filename_component(_name "${_dir}" NAME)
  add_subdirectory("${_dir}" "${CMAKE_CURRENT_BINARY_DIR}/${_name}.d")
endforeach()
