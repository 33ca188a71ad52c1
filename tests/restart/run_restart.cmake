# A run killed by SIGKILL and resumed from its last checkpoint ends bit-identical to an
# uninterrupted run. Usage: cmake -DTOOL=<restart_tool> -DWORK=<dir> -P run_restart.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(steps 600)
execute_process(COMMAND "${TOOL}" full ${steps} "${WORK}/full.bin" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "uninterrupted run failed: ${rc}")
endif()
# Checkpoints every 200 steps, killed at step 500: the last checkpoint is at step 400.
execute_process(COMMAND "${TOOL}" killed ${steps} 200 500 "${WORK}/run.ckpt" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out)
message(STATUS "${out}killed run ended with: ${rc}")
if(rc EQUAL 0 OR rc EQUAL 1 OR rc EQUAL 2)
  message(FATAL_ERROR "the run was expected to die by SIGKILL, it returned ${rc}")
endif()
if(EXISTS "${WORK}/run.ckpt.tmp")
  message(FATAL_ERROR "a temporary checkpoint was left behind")
endif()
execute_process(COMMAND "${TOOL}" resume ${steps} "${WORK}/run.ckpt" "${WORK}/resumed.bin"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resumed run failed: ${rc}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK}/full.bin"
                        "${WORK}/resumed.bin" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the resumed run's final state differs from the uninterrupted run's")
endif()
message(STATUS "restart: final states bit-identical (full.bin == resumed.bin)")
