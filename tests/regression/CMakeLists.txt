# Regression tests: short runs of the real executable compared with analytic or experimental
# references (tests/regression/regress.py holds the checks and their tolerances).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(REGRESS ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)

function(mpsflow_regression name label timeout)
  add_test(NAME ${name} COMMAND ${REGRESS} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

mpsflow_regression(regression_cli_errors regression 300 cli_errors)
mpsflow_regression(regression_check_dambreak regression 120 check_dambreak)
mpsflow_regression(regression_provenance_commit regression 120 provenance_commit)
mpsflow_regression(regression_output_frames regression 300 output_frames)
mpsflow_regression(regression_hydrostatic regression 900 hydrostatic)
mpsflow_regression(regression_dambreak_front regression 900 dambreak_front)
mpsflow_regression(regression_dambreak_ranks regression 900 dambreak_ranks)
set_tests_properties(regression_dambreak_ranks PROPERTIES PROCESSORS 2)
mpsflow_regression(regression_signal_checkpoint regression 300 signal_checkpoint)
mpsflow_regression(regression_guards regression 300 guards)
set_tests_properties(regression_signal_checkpoint PROPERTIES PROCESSORS 2)
mpsflow_regression(regression_hydrostatic_long full 3600 hydrostatic --long)
mpsflow_regression(regression_dambreak_front_fine full 3600 dambreak_front --long)

# --- single-layer walls (issue 4; tests/regression/regress_single_layer.py) ---------------------
set(REGRESS_SL ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress_single_layer.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)
foreach(check sl_presets sl_hydrostatic sl_basin sl_dambreak sl_ranks
              sl_ranks_gradient_correction sl_surface_value sl_ranks_surface_value)
  add_test(NAME regression_${check} COMMAND ${REGRESS_SL} ${check})
  set_tests_properties(regression_${check} PROPERTIES LABELS regression TIMEOUT 300)
endforeach()
set_tests_properties(regression_sl_ranks regression_sl_ranks_gradient_correction
                     regression_sl_ranks_surface_value
                     PROPERTIES PROCESSORS 2)
set_tests_properties(regression_sl_dambreak PROPERTIES TIMEOUT 600)  # 4 s of a violent flow
# --- end single-layer walls ---------------------------------------------------------------------

# --- rank-count independence (issue 6; tests/regression/regress_ranks.py) ------------------------
set(REGRESS_RANKS ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress_ranks.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)
add_test(NAME regression_ranks_dambreak COMMAND ${REGRESS_RANKS} ranks_dambreak)
set_tests_properties(regression_ranks_dambreak PROPERTIES LABELS regression TIMEOUT 600 PROCESSORS 2)

# --- restart (issue 8; tests/regression/regress_restart.py) --------------------------------------
set(REGRESS_RESTART ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress_restart.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)
foreach(check restart_dambreak restart_schemes restart_inlet restart_sigterm restart_sigterm_direct)
  add_test(NAME regression_${check} COMMAND ${REGRESS_RESTART} ${check})
  set_tests_properties(regression_${check} PROPERTIES LABELS regression TIMEOUT 300 PROCESSORS 2)
endforeach()

# --- spillway figures in summary.json (tests/regression/regress_spillway.py) ----------------------
set(REGRESS_SPILLWAY ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress_spillway.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)
add_test(NAME regression_spillway_summary COMMAND ${REGRESS_SPILLWAY} spillway_summary)
set_tests_properties(regression_spillway_summary PROPERTIES LABELS regression TIMEOUT 300
                     PROCESSORS 2)
add_test(NAME regression_spillway_hydrostatic COMMAND ${REGRESS_SPILLWAY} spillway_hydrostatic)
set_tests_properties(regression_spillway_hydrostatic PROPERTIES LABELS regression TIMEOUT 300)
# Issue 5's steady-state targets at Hd/l0 = 10 (about 5 min) and 20 (35-45 min, the issue's
# resolution); C and the crest pressure fail today at both, at 20 by a hair.
add_test(NAME regression_spillway_steady COMMAND ${REGRESS_SPILLWAY} spillway_steady)
set_tests_properties(regression_spillway_steady PROPERTIES LABELS full TIMEOUT 1800)
add_test(NAME regression_spillway_steady_fine COMMAND ${REGRESS_SPILLWAY} spillway_steady_fine)
set_tests_properties(regression_spillway_steady_fine PROPERTIES LABELS full TIMEOUT 5400)

# --- a uniform inviscid stream keeps its speed (cases/slide; tests/regression/regress_slide.py) ---
set(REGRESS_SLIDE ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress_slide.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)
add_test(NAME regression_slide_case COMMAND ${REGRESS_SLIDE} slide_case)
set_tests_properties(regression_slide_case PROPERTIES LABELS regression TIMEOUT 300)

# --- skipped stages (issue 7 item 4; tests/regression/regress_skips.py) -------------------------
set(REGRESS_SKIPS ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress_skips.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)
foreach(check dry_walls pipeline pc_sparsify)
  add_test(NAME regression_skips_${check} COMMAND ${REGRESS_SKIPS} ${check})
  set_tests_properties(regression_skips_${check} PROPERTIES LABELS regression TIMEOUT 600)
endforeach()
set_tests_properties(regression_skips_dry_walls PROPERTIES PROCESSORS 2)
set_tests_properties(regression_skips_pc_sparsify PROPERTIES PROCESSORS 2)

# --- stability suite, short version (issue 7; tests/regression/regress_stability.py) -----------
set(REGRESS_STAB ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regress_stability.py
    --exe $<TARGET_FILE:mpsflow_exe> --mpirun ${MPIEXEC_EXECUTABLE}
    --work ${CMAKE_BINARY_DIR}/regression)
foreach(check stability_jitter stability_jitter_sl startup_pulse)
  add_test(NAME regression_${check} COMMAND ${REGRESS_STAB} ${check})
  set_tests_properties(regression_${check} PROPERTIES LABELS regression TIMEOUT 300)
endforeach()
