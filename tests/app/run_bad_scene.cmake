# Runs `iksph run SCENE` in an empty folder WORK and `iksph check SCENE`; both must exit with
# status 1 and an error containing EXPECT, and WORK (and the --output folder inside it) must stay
# empty. SCENE = GENERATE_EMPTY makes a zero-byte scene file first (outside WORK).
# ARGS (optional, '|'-separated) are passed to both commands after the scene.
#   cmake -DAPP=<iksph> -DSCENE=<file> -DEXPECT=<text> -DWORK=<folder> [-DARGS=...] -P run_bad_scene.cmake
foreach(_v APP SCENE EXPECT WORK)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "run_bad_scene.cmake: -D${_v}=... is required")
  endif()
endforeach()

string(REPLACE "|" ";" ARGS "${ARGS}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
if(SCENE STREQUAL "GENERATE_EMPTY")
  set(SCENE "${WORK}.empty.toml")
  file(WRITE "${SCENE}" "")
endif()

foreach(_mode run check)
  if(_mode STREQUAL "run")
    set(_args run "${SCENE}" --quiet ${ARGS})
  else()
    set(_args check "${SCENE}" ${ARGS})
  endif()
  execute_process(COMMAND "${APP}" ${_args}
                  WORKING_DIRECTORY "${WORK}"
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  message(STATUS "iksph ${_mode}: exit ${_rc}; stderr: ${_err}")
  if(NOT _rc EQUAL 1)
    message(FATAL_ERROR "iksph ${_mode} exited with ${_rc}, expected 1 (stdout: ${_out})")
  endif()
  string(FIND "${_err}" "${EXPECT}" _at)
  if(_at LESS 0)
    message(FATAL_ERROR "the error does not contain '${EXPECT}'")
  endif()
  file(GLOB_RECURSE _left LIST_DIRECTORIES true "${WORK}/*")
  if(_left)
    message(FATAL_ERROR "iksph ${_mode} left output behind: ${_left}")
  endif()
endforeach()
