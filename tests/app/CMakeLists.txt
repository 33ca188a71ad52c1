# Tests of the iksph app (label "app"):
#   app/check/<dir>/<scene>  `iksph check` passes on every shipped scene (scenes/**/*.toml);
#   app/bad/<name>           each bad scene in bad/*.toml (first line "# expect: <text>") and the
#                            generated ones (missing, zero-byte file) stops with exit status 1, an
#                            error containing <text>, and writes nothing;
#   app/resolution_scaling   --resolution rescales the Pa/step rate (B2 at 100: 600 Pa/step);
#   app/run_quick            runs scenes/examples/quick.toml into the build folder;
#   app/run_options          runs scenes/examples/options.toml (the non-default configurations);
#   app/run_contact_weak_plane, app/modes_contact_weak_plane, app/run_contact_runaway,
#   app/modes_contact_runaway  contact = "coulomb" with a weak-plane NF; summary.json's "modes"
#                            (check_modes.py); the runaway stop;
#   app/resume               checkpoint and resume (check_resume.py): three runs killed with
#                            SIGKILL and resumed give byte-identical files; a changed scene is
#                            refused;
#   app/write_failure        a run whose checkpoint cannot be written (file-size limit) stops
#                            with exit 2 and one line, keeps its last checkpoint, resumes;
#   app/bad_sweep/<name>     each bad sweep file in bad_sweep/*.toml stops `iksph sweep` with
#                            exit status 1 and the error of its first line, writing nothing;
#   app/check_sweep/<name>   every shipped sweep (scenes/sweeps) reads and its cases check;
#   app/sweep                `iksph sweep` (check_sweep.py): a 2 x 2 sweep with a failing case,
#                            sweep.csv, the regime map's colours, finished cases kept, a killed
#                            case resumed byte-identical;
#   app/vtk_reader           reads its PVD/VTU with VTK's own XML reader (python3-vtk9);
#   app/plot                 scripts/plot_run.py draws its pictures (python3-matplotlib);
#   app/plot_no_moire        its crack pattern of a 300 x 300 run has a flat rock background;
#   app/run_A1_pump, app/no_runaway_A1_pump (label "slow") A1 with a pump at 100 x 100: no
#                            runaway (check_runaway.py; issue #17);
#   app/breakdown_rings_8, app/breakdown_rings_16 (label "slow"; 8: at the first ring vs P_b(r1),
#                            16: judged at the wall vs P_b(a))
#                            breakdown of a ring well (breakdown/*.toml) at a/dx = 8 and 16 against
#                            Hubbert-Willis (run_breakdown.py; needs the Rankine x moving
#                            configuration, IKSPH_APP_ALL_CONFIGURATIONS=ON).
if(NOT TARGET iksph_app)
  message(STATUS "iksph app tests: skipped (the app is not built)")
  return()
endif()

get_filename_component(_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(_env "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# --- The breakdown scenes pass `iksph check` (they need the non-default configurations) ----------
if(IKSPH_APP_BUILT_ALL)
  file(GLOB _breakdown_scenes CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/breakdown/*.toml")
  list(SORT _breakdown_scenes)
  foreach(_scene IN LISTS _breakdown_scenes)
    get_filename_component(_name "${_scene}" NAME_WE)
    add_test(NAME app/check/breakdown/${_name} COMMAND iksph_app check "${_scene}")
    set_tests_properties(app/check/breakdown/${_name} PROPERTIES LABELS app ENVIRONMENT "${_env}")
  endforeach()
endif()

# --- Every shipped scene passes `iksph check` ---------------------------------------------------
file(GLOB_RECURSE _scenes CONFIGURE_DEPENDS RELATIVE "${_root}/scenes" "${_root}/scenes/*.toml")
list(SORT _scenes)
foreach(_scene IN LISTS _scenes)
  string(REGEX REPLACE "\\.toml$" "" _name "${_scene}")
  if(_name MATCHES "^sweeps/")
    continue()  # sweep files, not scenes: app/check_sweep/<name> below
  endif()
  if((_name STREQUAL "examples/options" OR _name STREQUAL "studies/B2_hydrofrac")
     AND NOT IKSPH_APP_BUILT_ALL)
    continue()  # needs the configurations that IKSPH_APP_ALL_CONFIGURATIONS=OFF leaves out
  endif()
  add_test(NAME app/check/${_name} COMMAND iksph_app check "${_root}/scenes/${_scene}")
  set_tests_properties(app/check/${_name} PROPERTIES LABELS app ENVIRONMENT "${_env}")
endforeach()

# --- Bad scenes: a clear error, exit status 1, nothing written ----------------------------------
set(_bad_dir "${CMAKE_CURRENT_BINARY_DIR}/bad")
file(MAKE_DIRECTORY "${_bad_dir}")
file(GLOB _bad CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bad/*.toml")
list(SORT _bad)
function(iksph_app_bad_test name scene expect)
  string(REPLACE ";" "|" _args "${ARGN}")  # '|'-separated: a ;-list would split here
  add_test(NAME app/bad/${name}
    COMMAND "${CMAKE_COMMAND}" "-DAPP=$<TARGET_FILE:iksph_app>" "-DSCENE=${scene}"
            "-DEXPECT=${expect}" "-DWORK=${_bad_dir}/${name}" "-DARGS=${_args}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_bad_scene.cmake")
  set_tests_properties(app/bad/${name} PROPERTIES LABELS app ENVIRONMENT "${_env}")
endfunction()
foreach(_file IN LISTS _bad)
  get_filename_component(_name "${_file}" NAME_WE)
  file(STRINGS "${_file}" _first LIMIT_COUNT 1)
  if(NOT _first MATCHES "^# expect: (.+)$")
    message(FATAL_ERROR "${_file}: the first line must read '# expect: <error text>'")
  endif()
  iksph_app_bad_test(${_name} "${_file}" "${CMAKE_MATCH_1}")
endforeach()
iksph_app_bad_test(missing_file "${_bad_dir}/does_not_exist.toml" "no such file")
# A zero-byte file cannot carry an "# expect:" line: run_bad_scene.cmake creates it (GENERATE).
iksph_app_bad_test(zero_byte_file "GENERATE_EMPTY" "the scene file is empty")
# --resolution out of range, and one at which the well holds no particle.
iksph_app_bad_test(resolution_out_of_range "${_root}/scenes/examples/quick.toml"
                   "--resolution: value 2 is out of range" --resolution 2)
iksph_app_bad_test(resolution_too_coarse_for_well "${_root}/scenes/examples/quick.toml"
                   "field 'wells[0].radius'" --resolution 10)

# --- --resolution keeps the physical loading: B2 at 100 instead of 300 -> 600 Pa/step ----------
add_test(NAME app/resolution_scaling
  COMMAND iksph_app check "${_root}/scenes/paper/B2.toml" --resolution 100)
set_tests_properties(app/resolution_scaling PROPERTIES LABELS app ENVIRONMENT "${_env}"
  PASS_REGULAR_EXPRESSION "B2: 100 x 100 particles = 10000 \\+ [0-9]+ boundary.* 600 Pa/step")

# --- `iksph check` warns when 0 < method.criterion_length < 2 dx -----------------------------------
add_test(NAME app/criterion_length_warning
  COMMAND iksph_app check "${CMAKE_CURRENT_SOURCE_DIR}/criterion_length_small.toml")
set_tests_properties(app/criterion_length_warning PROPERTIES LABELS app ENVIRONMENT "${_env}"
  PASS_REGULAR_EXPRESSION "field 'method.criterion_length': warning: l_c = 0.03 m is below 2 dx = 0.05 m")
# --- `iksph check` warns of cubic-law flow from a ring well without fluid.storage_lag_floor -------
# (scenes/studies/A1_pump.toml with layout = "rings", written here)
file(READ "${_root}/scenes/studies/A1_pump.toml" _pump_scene)
string(REPLACE "layout = \"lattice\"" "layout = \"rings\"" _pump_rings "${_pump_scene}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/A1_pump_rings.toml" "${_pump_rings}")
add_test(NAME app/storage_lag_warning
  COMMAND iksph_app check "${CMAKE_CURRENT_BINARY_DIR}/A1_pump_rings.toml" --resolution 100)
set_tests_properties(app/storage_lag_warning PROPERTIES LABELS app ENVIRONMENT "${_env}"
  PASS_REGULAR_EXPRESSION "field 'fluid.storage_lag_floor': warning: cubic-law flow from a body-fitted well")
# ... and when l_c > 5 dx (the app has no hourglass control; docs/validation.md)
add_test(NAME app/criterion_length_large_warning
  COMMAND iksph_app check "${CMAKE_CURRENT_SOURCE_DIR}/criterion_length_large.toml")
set_tests_properties(app/criterion_length_large_warning PROPERTIES LABELS app ENVIRONMENT "${_env}"
  PASS_REGULAR_EXPRESSION "field 'method.criterion_length': warning: l_c = 0.15 m is above 5 dx = 0.125 m: the app runs without hourglass control")

# --- A short run, read back by VTK and plotted ---------------------------------------------------
set(_quick "${CMAKE_CURRENT_BINARY_DIR}/quick")
add_test(NAME app/run_quick
  COMMAND "${CMAKE_COMMAND}" -E env OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive CI=1
          $<TARGET_FILE:iksph_app> run "${_root}/scenes/examples/quick.toml" --output "${_quick}")
set_tests_properties(app/run_quick PROPERTIES LABELS app FIXTURES_SETUP iksph_app_quick
  PASS_REGULAR_EXPRESSION "quick: [0-9]+ steps")

# The non-default configurations (Wendland C2, Rankine, shielded rule, artificial stress,
# damping, Pa/s) run through.
if(IKSPH_APP_BUILT_ALL)
  add_test(NAME app/run_options
    COMMAND "${CMAKE_COMMAND}" -E env OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive CI=1
            $<TARGET_FILE:iksph_app> run "${_root}/scenes/examples/options.toml" --quiet
            --output "${CMAKE_CURRENT_BINARY_DIR}/options")
  set_tests_properties(app/run_options PROPERTIES LABELS app
    PASS_REGULAR_EXPRESSION "options: 400 steps")
endif()

# An interpreter with VTK (python3-vtk9) and one with matplotlib: Debian's /usr/bin/python3 has
# them even where another python3 (e.g. pyenv) comes first on PATH.
function(iksph_app_find_python out module)
  set(_candidates "")
  if(DEFINED Python3_EXECUTABLE)
    list(APPEND _candidates "${Python3_EXECUTABLE}")
  endif()
  find_program(_py_path NAMES python3)
  if(_py_path)
    list(APPEND _candidates "${_py_path}")
  endif()
  list(APPEND _candidates /usr/bin/python3)
  foreach(_py IN LISTS _candidates)
    if(EXISTS "${_py}")
      execute_process(COMMAND "${_py}" -c "import ${module}" RESULT_VARIABLE _rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(${out} "${_py}" PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()

iksph_app_find_python(_py_vtk vtk)
if(_py_vtk)
  add_test(NAME app/vtk_reader
    COMMAND "${_py_vtk}" "${CMAKE_CURRENT_SOURCE_DIR}/read_vtu.py" "${_quick}")
  set_tests_properties(app/vtk_reader PROPERTIES LABELS app FIXTURES_REQUIRED iksph_app_quick)
else()
  message(STATUS "iksph app tests: app/vtk_reader skipped (no python3 with vtk; Debian: python3-vtk9)")
endif()

iksph_app_find_python(_py_mpl "matplotlib, numpy")
if(_py_mpl)
  add_test(NAME app/plot
    COMMAND "${_py_mpl}" "${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py"
            "${_root}/scripts/plot_run.py" "${_quick}")
  set_tests_properties(app/plot PROPERTIES LABELS app FIXTURES_REQUIRED iksph_app_quick)
  # The crack pattern of B2 at its 300 x 300 (3 steps): the rock a flat background, no moire.
  add_test(NAME app/plot_no_moire
    COMMAND "${_py_mpl}" "${CMAKE_CURRENT_SOURCE_DIR}/check_moire.py" $<TARGET_FILE:iksph_app>
            "${_root}/scenes/paper/B2.toml" "${CMAKE_CURRENT_BINARY_DIR}/moire")
  set_tests_properties(app/plot_no_moire PROPERTIES LABELS app)
else()
  message(STATUS "iksph app tests: app/plot skipped (no python3 with matplotlib and numpy)")
endif()

# --- Contact and the modes object (issue #16 items 2, 3) ----------------------------------------
# A 40 x 40 run with contact = "coulomb", one weak-plane and one open-slot NF (configuration
# paper x coulomb, not built with IKSPH_APP_ALL_CONFIGURATIONS=OFF); check_modes.py reads the
# "modes" object of its summary.json (standard library only). contact_runaway.toml: the same with
# [analysis] runaway_rate set so low that the first 20 new failures are a runaway: the run stops
# with stop_reason "runaway".
iksph_app_find_python(_py_json json)
if(IKSPH_APP_BUILT_ALL AND _py_json)
  foreach(_case "contact_weak_plane;max_steps" "contact_runaway;runaway")
    list(GET _case 0 _name)
    list(GET _case 1 _stop)
    set(_dir "${CMAKE_CURRENT_BINARY_DIR}/${_name}")
    add_test(NAME app/run_${_name}
      COMMAND "${CMAKE_COMMAND}" -E env OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive CI=1
              $<TARGET_FILE:iksph_app> run "${CMAKE_CURRENT_SOURCE_DIR}/${_name}.toml" --quiet
              --output "${_dir}")
    set_tests_properties(app/run_${_name} PROPERTIES LABELS app
      FIXTURES_SETUP iksph_app_${_name} PASS_REGULAR_EXPRESSION "stop: ${_stop};")
    add_test(NAME app/modes_${_name}
      COMMAND "${_py_json}" "${CMAKE_CURRENT_SOURCE_DIR}/check_modes.py" "${_dir}" ${_stop})
    set_tests_properties(app/modes_${_name} PROPERTIES LABELS app
      FIXTURES_REQUIRED iksph_app_${_name})
  endforeach()
  # A pump instead of the prescribed pressure (loading.control = "volume", issue #17), with
  # instant flow (volume_control.toml) and with cubic-law flow (flow_control.toml): the run, then
  # check_volume.py on its pressure history and summary.json "fluid".
  # flow_floor: flow_control.toml with [fluid] storage_lag_floor = true, written here (the flow's
  # content balance must hold with the floor, and summary.json must say it was on).
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/flow_control.toml" _flow_scene)
  string(REPLACE "\nflow = \"cubic_law\"" "\nstorage_lag_floor = true\nflow = \"cubic_law\""
         _flow_floor "${_flow_scene}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/flow_floor.toml" "${_flow_floor}")
  foreach(_pump IN ITEMS volume_control flow_control flow_floor)
    set(_pdir "${CMAKE_CURRENT_BINARY_DIR}/${_pump}")
    set(_flow "")
    set(_scene "${CMAKE_CURRENT_SOURCE_DIR}/${_pump}.toml")
    set(_scene_name ${_pump})
    if(_pump STREQUAL "flow_control")
      set(_flow cubic_law)
    elseif(_pump STREQUAL "flow_floor")
      set(_flow cubic_law_floor)
      set(_scene "${CMAKE_CURRENT_BINARY_DIR}/flow_floor.toml")
      set(_scene_name flow_control)  # the scene it was written from
    endif()
    add_test(NAME app/run_${_pump}
      COMMAND "${CMAKE_COMMAND}" -E env OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive CI=1
              $<TARGET_FILE:iksph_app> run "${_scene}" --quiet --output "${_pdir}")
    set_tests_properties(app/run_${_pump} PROPERTIES LABELS app
      FIXTURES_SETUP iksph_app_${_pump} PASS_REGULAR_EXPRESSION "${_scene_name}: [0-9]+ steps")
    add_test(NAME app/${_pump}
      COMMAND "${_py_json}" "${CMAKE_CURRENT_SOURCE_DIR}/check_volume.py" "${_pdir}" 5.0e-2
              ${_flow})
    set_tests_properties(app/${_pump} PROPERTIES LABELS app
      FIXTURES_REQUIRED iksph_app_${_pump})
  endforeach()
  set(_dir "${CMAKE_CURRENT_BINARY_DIR}/volume_control")
  if(_py_mpl)  # its pictures include the pump's balance (volumes.png)
    add_test(NAME app/plot_volume
      COMMAND "${_py_mpl}" "${_root}/scripts/plot_run.py" "${_dir}")
    set_tests_properties(app/plot_volume PROPERTIES LABELS app FIXTURES_REQUIRED iksph_app_volume_control
      PASS_REGULAR_EXPRESSION "volumes\\.png")
  endif()
  # scripts/mode_table.py tabulates that run's two natural fractures.
  add_test(NAME app/mode_table
    COMMAND "${_py_json}" "${_root}/scripts/mode_table.py"
            "${CMAKE_CURRENT_BINARY_DIR}/contact_weak_plane")
  set_tests_properties(app/mode_table PROPERTIES LABELS app
    FIXTURES_REQUIRED iksph_app_contact_weak_plane
    PASS_REGULAR_EXPRESSION "\\| contact_weak_plane \\| 0 \\|.*\\| contact_weak_plane \\| 1 \\|")
else()
  message(STATUS "iksph app tests: app/run_contact_* skipped (needs python3 and "
                 "IKSPH_APP_ALL_CONFIGURATIONS=ON)")
endif()

# --- Breakdown of a ring well through the app, a/dx = 8 and 16 (issue #15 item 3) -------------
# run_breakdown.py needs only the standard library (tomllib: Python >= 3.11).
iksph_app_find_python(_py_toml tomllib)
if(_py_toml AND IKSPH_APP_BUILT_ALL)
  # a/dx = 8: the local criterion at the first ring against P_b(r1) (judged at the wall, the
  # app misses P_b(a) by up to +6.9% at this resolution: docs/validation.md); a/dx = 16: judged
  # at the wall against Hubbert-Willis at r = a (issue #15's acceptance).
  foreach(_case "80;row" "160;wall")
    list(GET _case 0 _res)
    list(GET _case 1 _target)
    math(EXPR _a_dx "${_res} / 10")
    add_test(NAME app/breakdown_rings_${_a_dx}
      COMMAND "${_py_toml}" "${CMAKE_CURRENT_SOURCE_DIR}/run_breakdown.py" $<TARGET_FILE:iksph_app>
              "${CMAKE_CURRENT_BINARY_DIR}/breakdown" --resolution ${_res} --target ${_target}
              ${_breakdown_scenes})
    set_tests_properties(app/breakdown_rings_${_a_dx} PROPERTIES LABELS "app;slow"
      ENVIRONMENT "${_env}" TIMEOUT 3600)
  endforeach()
else()
  message(STATUS "iksph app tests: app/breakdown_rings_* skipped (needs python3 >= 3.11 and "
                 "IKSPH_APP_ALL_CONFIGURATIONS=ON)")
endif()

# --- No runaway under a pump (issue #17's acceptance) ---------------------------------------------
# scenes/studies/A1_pump.toml (A1 with a pump and cubic-law flow) at 100 x 100, about 4 min on
# one thread; check_runaway.py: the water set within 1.5x of the wet particles, the kinetic
# energy below 1% of the injection work, the three characteristic loads distinct and in order.
# Label "slow". Not met today (docs/fluid.md, "No runaway"): this test fails until it is.
if(_py_json)
  set(_runaway "${CMAKE_CURRENT_BINARY_DIR}/A1_pump")
  add_test(NAME app/run_A1_pump
    COMMAND "${CMAKE_COMMAND}" -E env OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive CI=1
            $<TARGET_FILE:iksph_app> run "${_root}/scenes/studies/A1_pump.toml" --resolution 100
            --quiet --output "${_runaway}")
  set_tests_properties(app/run_A1_pump PROPERTIES LABELS "app;slow" TIMEOUT 1800
    FIXTURES_SETUP iksph_app_A1_pump PASS_REGULAR_EXPRESSION "stop: ")
  add_test(NAME app/no_runaway_A1_pump
    COMMAND "${_py_json}" "${CMAKE_CURRENT_SOURCE_DIR}/check_runaway.py" "${_runaway}")
  set_tests_properties(app/no_runaway_A1_pump PROPERTIES LABELS "app;slow"
    FIXTURES_REQUIRED iksph_app_A1_pump)
endif()

# --- Checkpoint and resume (issue #19 item 1) ---------------------------------------------------
# The quick scene at 80 x 80, checkpointed every 0.25 s, killed three times with SIGKILL and
# resumed: every output file byte-identical to the uninterrupted run's (check_resume.py; standard
# library only; about 30 s).
if(_py_json)
  add_test(NAME app/resume
    COMMAND "${_py_json}" "${CMAKE_CURRENT_SOURCE_DIR}/check_resume.py" $<TARGET_FILE:iksph_app>
            "${_root}/scenes/examples/quick.toml" "${CMAKE_CURRENT_BINARY_DIR}/resume")
  set_tests_properties(app/resume PROPERTIES LABELS app TIMEOUT 300)
  # A write failure (a file-size limit, as a full disk): exit 2, one line, the last checkpoint
  # kept, and the resumed run byte-identical (about 15 s).
  add_test(NAME app/write_failure
    COMMAND "${_py_json}" "${CMAKE_CURRENT_SOURCE_DIR}/check_resume.py" --write-failure
            $<TARGET_FILE:iksph_app> "${_root}/scenes/examples/quick.toml"
            "${CMAKE_CURRENT_BINARY_DIR}/write_failure")
  set_tests_properties(app/write_failure PROPERTIES LABELS app TIMEOUT 300)
endif()

# --- Sweeps (issue #19 item 2) -------------------------------------------------------------------
# Each bad sweep file in bad_sweep/*.toml (first line "# expect: <text>") stops `iksph sweep` with
# exit status 1 and an error containing <text>, before anything is written.
file(GLOB _bad_sweeps CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bad_sweep/*.toml")
list(SORT _bad_sweeps)
foreach(_file IN LISTS _bad_sweeps)
  get_filename_component(_name "${_file}" NAME_WE)
  file(STRINGS "${_file}" _first LIMIT_COUNT 1)
  if(NOT _first MATCHES "^# expect: (.+)$")
    message(FATAL_ERROR "${_file}: the first line must read '# expect: <error text>'")
  endif()
  add_test(NAME app/bad_sweep/${_name}
    COMMAND "${CMAKE_COMMAND}" "-DAPP=$<TARGET_FILE:iksph_app>" "-DSWEEP=${_file}"
            "-DEXPECT=${CMAKE_MATCH_1}" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_sweep/${_name}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_bad_sweep.cmake")
  set_tests_properties(app/bad_sweep/${_name} PROPERTIES LABELS app ENVIRONMENT "${_env}")
endforeach()
# Every shipped sweep (scenes/sweeps/*.toml) reads, and each of its cases passes `iksph check`.
file(GLOB _sweeps CONFIGURE_DEPENDS "${_root}/scenes/sweeps/*.toml")
list(SORT _sweeps)
foreach(_file IN LISTS _sweeps)
  get_filename_component(_name "${_file}" NAME_WE)
  add_test(NAME app/check_sweep/${_name} COMMAND iksph_app sweep "${_file}" --check)
  set_tests_properties(app/check_sweep/${_name} PROPERTIES LABELS app ENVIRONMENT "${_env}"
    PASS_REGULAR_EXPRESSION "checking [0-9]+ cases")
endforeach()
# A 2 x 2 sweep at 40 x 40 with --jobs 2 and one case made to fail: sweep.csv, the regime map and
# its colours, the finished cases kept on a second sweep, a killed case resumed byte-identical
# (check_sweep.py; about 20 s).
if(_py_mpl)
  add_test(NAME app/sweep
    COMMAND "${_py_mpl}" "${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.py" $<TARGET_FILE:iksph_app>
            "${CMAKE_CURRENT_BINARY_DIR}/sweep")
  set_tests_properties(app/sweep PROPERTIES LABELS app TIMEOUT 600 FIXTURES_SETUP iksph_app_sweep)
  # scripts/series_table.py tabulates that sweep's folder as a series (three cases with results,
  # the failed fourth without).
  add_test(NAME app/series_table
    COMMAND "${_py_mpl}" "${_root}/scripts/series_table.py" A
            "${CMAKE_CURRENT_BINARY_DIR}/sweep/grid_2x2")
  set_tests_properties(app/series_table PROPERTIES LABELS app FIXTURES_REQUIRED iksph_app_sweep
    PASS_REGULAR_EXPRESSION "\\| A1 \\| 20 \\|.*[0-9]+\\.[0-9]+ / .*\\| A4 \\| 5 \\|[^\n]*not run")
endif()
