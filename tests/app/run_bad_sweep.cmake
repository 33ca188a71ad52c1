# Runs `iksph sweep SWEEP --output WORK/out`: it must exit with status 1 and an error containing
# EXPECT, and write nothing (WORK/out must not exist).
#   cmake -DAPP=<iksph> -DSWEEP=<file> -DEXPECT=<text> -DWORK=<folder> -P run_bad_sweep.cmake
foreach(_v APP SWEEP EXPECT WORK)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "run_bad_sweep.cmake: -D${_v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${APP}" sweep "${SWEEP}" --output "${WORK}/out"
                WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message(STATUS "iksph sweep: exit ${_rc}; stderr: ${_err}")
if(NOT _rc EQUAL 1)
  message(FATAL_ERROR "iksph sweep exited with ${_rc}, expected 1 (stdout: ${_out})")
endif()
string(FIND "${_err}" "${EXPECT}" _at)
if(_at LESS 0)
  message(FATAL_ERROR "the error does not contain '${EXPECT}'")
endif()
if(EXISTS "${WORK}/out")
  message(FATAL_ERROR "iksph sweep wrote ${WORK}/out")
endif()
