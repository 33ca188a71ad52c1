# examples/custom_criterion: a user fracture criterion (Drucker-Prager, Hoek-Brown) written outside
# the library and plugged into the 2P-IKSPH preset. Added by examples/CMakeLists.txt; the
# executable lands in <build>/examples/custom_criterion.
add_executable(custom_criterion main.cpp)
target_link_libraries(custom_criterion PRIVATE iksph::iksph iksph_warnings)
# "cases/hfnf_case.hpp" and "custom_criterion/drucker_prager.hpp" are found from examples/.
target_include_directories(custom_criterion PRIVATE "${PROJECT_SOURCE_DIR}/examples")
