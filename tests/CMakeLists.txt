find_package(Catch2 2 REQUIRED)
include(Catch)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

# The IEEE 1788 test vectors (ITF1788, Apache-2.0: tests/data/itf1788 keeps
# their LICENSE and NOTICE); a missing file fails the test.
set(DEXCUBE_ITF1788_DIR "${PROJECT_SOURCE_DIR}/tests/data/itf1788")

add_executable(solver_tests
  main.cpp
  solver/interval_test.cpp
  solver/trig_test.cpp
  solver/literal_test.cpp
  solver/ball_test.cpp
  solver/dual_test.cpp
  solver/verify_test.cpp
  solver/criterion_verdicts_test.cpp
  solver/pave_test.cpp
  solver/sampling_test.cpp
  solver/prove_cube_test.cpp
  solver/family_verify_test.cpp
  solver/family_taylor_test.cpp
  solver/eigenvalues_test.cpp
)
target_link_libraries(solver_tests PRIVATE dexcube::solver dexcube::rational dexcube::models Catch2::Catch2 PkgConfig::MPFR dexcube_warnings)
target_compile_definitions(solver_tests PRIVATE DEXCUBE_ITF1788_DIR="${DEXCUBE_ITF1788_DIR}")
catch_discover_tests(solver_tests TEST_PREFIX "solver/")

add_executable(models_tests
  main.cpp
  models/linear_pkm_test.cpp
  models/delta_test.cpp
  models/tsai_3upu_test.cpp
  models/passive_joints_test.cpp
)
target_link_libraries(models_tests PRIVATE dexcube::models Catch2::Catch2 Eigen3::Eigen dexcube_warnings)
catch_discover_tests(models_tests TEST_PREFIX "models/")

add_executable(exact_tests
  main.cpp
  models/exact_check_test.cpp
  models/exact_check_includes_test.cpp
)
target_link_libraries(exact_tests PRIVATE dexcube::exact Catch2::Catch2 PkgConfig::MPFR dexcube_warnings)
catch_discover_tests(exact_tests TEST_PREFIX "exact/")

# Scenario loader and the dexcube command end to end (tests/scenarios/).
add_subdirectory(scenarios)

# Figures: the SVG, VTK and OBJ writers and the --svg/--vtk/--obj flags.
add_executable(figures_tests
  main.cpp
  scenarios/figures_test.cpp
  scenarios/figure_layout_test.cpp
)
target_link_libraries(figures_tests PRIVATE dexcube::scenarios Catch2::Catch2 dexcube_warnings)
target_include_directories(figures_tests PRIVATE ${PROJECT_SOURCE_DIR}/scenarios/src)
target_compile_definitions(figures_tests PRIVATE
  DEXCUBE_EXE="$<TARGET_FILE:dexcube>"
  DEXCUBE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  DEXCUBE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(figures_tests dexcube)
catch_discover_tests(figures_tests TEST_PREFIX "figures/")

# The largest-cube search end to end (seconds, not milliseconds): its own
# executable so that the fast solver tests stay fast.
add_executable(largest_cube_tests
  main.cpp
  solver/largest_cube_test.cpp
  solver/largest_cube_properties_test.cpp
  solver/joint_limits_test.cpp
  solver/kappa_test.cpp
  solver/deadline_test.cpp
)
target_link_libraries(largest_cube_tests PRIVATE dexcube::solver dexcube::models dexcube::local Catch2::Catch2 dexcube_warnings)
catch_discover_tests(largest_cube_tests TEST_PREFIX "solver/")

# dexcube::local links without dexcube_solver (the graph stays acyclic:
# dexcube_solver -> dexcube_local -> dexcube_core); a failure is a link error.
add_executable(local_links_alone solver/local_links_alone.cpp)
target_link_libraries(local_links_alone PRIVATE dexcube::local dexcube_warnings)
add_test(NAME solver/local_links_alone COMMAND local_links_alone)

# ---- dexcube solve --method sampling end to end (issue 4) -----------------------
# The sampling baseline through the command, JSON on standard output. The
# sample points are fixed, so the estimate is too: above the proven upper
# bound 0.64396 (docs/certifier_vs_sampling.md), as sampling typically is.
# CMake reads a JSON false as OFF.
function(dexcube_sampling_cli_test name checks)
  list(JOIN checks "&&" joined)
  add_test(NAME cli/${name}
    COMMAND ${CMAKE_COMMAND} -DJSON=- "-DCHECKS=${joined}"
            -P ${PROJECT_SOURCE_DIR}/tests/scenarios/run_cli.cmake -- $<TARGET_FILE:dexcube> ${ARGN})
  set_tests_properties(cli/${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()
dexcube_sampling_cli_test(solve_sampling_orthoglide_sobol
  "task==largest_cube;method==sampling;certified=~^(OFF|false)$;dimension==3;termination==converged;samples.evaluated==20000;samples.pattern==sobol;edge>0.64396;edge<0.8;center.0>0;stats.seconds>0"
  solve ${PROJECT_SOURCE_DIR}/scenarios/orthoglide.toml --method sampling --samples 20000 --json -)
dexcube_sampling_cli_test(solve_sampling_uranesx_grid
  "method==sampling;certified=~^(OFF|false)$;dimension==2;samples.evaluated==19881;samples.pattern==grid;edge>0.5195;edge<0.56"
  solve ${PROJECT_SOURCE_DIR}/scenarios/uranesx.toml --method sampling --samples 20000 --pattern grid --json -)

# Proof certificates and the independent checker (issue 11).
add_subdirectory(check)

# The fuzzing table: malformed files, values and command lines (issue 14).
add_subdirectory(fuzz)
