# Checkpoint/restart: a run killed by SIGKILL and resumed from its last checkpoint ends
# bit-identical to an uninterrupted run (label restart; runs in CI with the default suite).
add_executable(iksph_restart_tool restart_tool.cpp)
target_link_libraries(iksph_restart_tool PRIVATE iksph::iksph iksph_warnings)
add_test(NAME restart/sigkill_resume_bit_identical
         COMMAND "${CMAKE_COMMAND}" -DTOOL=$<TARGET_FILE:iksph_restart_tool>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P
                 "${CMAKE_CURRENT_SOURCE_DIR}/run_restart.cmake")
set_tests_properties(restart/sigkill_resume_bit_identical
                     PROPERTIES LABELS restart ENVIRONMENT "${_iksph_test_env}" TIMEOUT 600)
