# examples/user_policies: a fluid-loading model and a pair term written outside the library and
# plugged into a configuration. Added by examples/CMakeLists.txt; the executable lands in
# <build>/examples/user_policies.
add_executable(user_policies main.cpp)
target_link_libraries(user_policies PRIVATE iksph::iksph iksph_warnings)
target_include_directories(user_policies PRIVATE "${PROJECT_SOURCE_DIR}/examples")
