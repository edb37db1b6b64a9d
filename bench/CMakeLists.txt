# benchmarks (added below)

# Certifier throughput and paving (docs/performance.md).
add_executable(pave_bench pave_bench.cpp)
target_link_libraries(pave_bench PRIVATE dexcube::solver dexcube::models)
# The same paving against the IBEX peer of ../shared/peers/ibex (docs/performance.md).
add_executable(peer_pave_bench peer_pave_bench.cpp)
target_link_libraries(peer_pave_bench PRIVATE dexcube::solver dexcube::models)

# Certifier versus sampling (docs/certifier_vs_sampling.md); writes into docs/.
add_executable(certifier_vs_sampling certifier_vs_sampling.cpp)
# The figure is drawn by the figure library's log-log panels (scenarios/src/figures/log_plot.hpp).
target_link_libraries(certifier_vs_sampling PRIVATE dexcube::solver dexcube::models dexcube::scenarios dexcube_warnings)
target_include_directories(certifier_vs_sampling PRIVATE ${PROJECT_SOURCE_DIR}/scenarios/src)
target_compile_definitions(certifier_vs_sampling PRIVATE DEXCUBE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
# The committed figure is the one its committed points draw (--replot measures nothing).
if(BUILD_TESTING)
  add_test(NAME bench/certifier_vs_sampling/replot
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:certifier_vs_sampling> -DDOCS=${PROJECT_SOURCE_DIR}/docs
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replot -P ${CMAKE_CURRENT_SOURCE_DIR}/replot_test.cmake)
  # A quick run (one run, fewer samples; seconds) into the build tree: no
  # number in its tables is a negative zero ("-0.0000").
  add_test(NAME bench/certifier_vs_sampling/no_negative_zero
           COMMAND certifier_vs_sampling --quick --out ${CMAKE_CURRENT_BINARY_DIR}/quick)
  set_tests_properties(bench/certifier_vs_sampling/no_negative_zero PROPERTIES TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "-0[.]0+([^0-9]|$)" PASS_REGULAR_EXPRESSION "## Summary")
  # docs/performance.md's table quotes that same committed run (no build needed).
  add_test(NAME bench/certifier_vs_sampling/performance_table
           COMMAND ${CMAKE_COMMAND} -DDOCS=${PROJECT_SOURCE_DIR}/docs
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/performance_table_test.cmake)
endif()

# Largest-cube search: accuracy, threads, Table 1 rows, local solvers (docs/performance.md, docs/results.md).
add_executable(largest_cube_bench largest_cube_bench.cpp)
# dexcube::scenarios for fixed(), the CLI's number format (no "-0.00000").
target_link_libraries(largest_cube_bench PRIVATE dexcube::solver dexcube::models dexcube::local dexcube::scenarios
                      dexcube_warnings)
if(BUILD_TESTING)
  # The Table 1 rows (one run each): no centre printed as a negative zero.
  add_test(NAME bench/largest_cube/table1_no_negative_zero COMMAND largest_cube_bench --runs 1 --only table1)
  set_tests_properties(bench/largest_cube/table1_no_negative_zero PROPERTIES
                       FAIL_REGULAR_EXPRESSION "-0[.]0+[^0-9]" PASS_REGULAR_EXPRESSION "All five rows")
endif()

# Largest-cube robustness over a fixed problem set (issue 9); one child process per problem.
add_executable(robustness_bench robustness_bench.cpp)
target_link_libraries(robustness_bench PRIVATE dexcube::solver dexcube::models dexcube::scenarios dexcube_warnings)

# The Delta robot against issue 12's time goals (docs/performance.md).
add_executable(delta_bench delta_bench.cpp)
# dexcube::scenarios for fixed_down/fixed_up: proven bounds printed outward.
target_link_libraries(delta_bench PRIVATE dexcube::solver dexcube::models dexcube::local dexcube::scenarios
                      dexcube_warnings)
# Sweeps and design maps across cores and MPI processes (docs/performance.md, "Design maps"):
# whole dexcube runs, so it needs the command built.
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE dexcube_warnings)
target_compile_definitions(sweep_bench PRIVATE DEXCUBE_EXE="$<TARGET_FILE:dexcube>"
  DEXCUBE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
if(DEXCUBE_WITH_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(sweep_bench PRIVATE DEXCUBE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(sweep_bench dexcube)
# The optimal design with its certified bracket, and robust cubes at 1e-3 (docs/method.md §7-8).
add_executable(optimize_bench optimize_bench.cpp)
target_link_libraries(optimize_bench PRIVATE dexcube::solver dexcube::models dexcube::scenarios dexcube_warnings)
if(BUILD_TESTING)
  # Proven bounds printed outward: edges and lower ends down, upper bounds up (bench/bounds.hpp).
  foreach(b delta optimize)
    add_test(NAME bench/${b}/bounds_printed_outward
             COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:${b}_bench>;--runs;1"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/bounds_check.cmake)
    set_tests_properties(bench/${b}/bounds_printed_outward PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# The 3-D figure writers (.vtk, .vtu, .vtp, OBJ, PLY) against the paving they draw (issue 23, docs/performance.md).
add_executable(figure_bench figure_bench.cpp)
target_link_libraries(figure_bench PRIVATE dexcube::solver dexcube::models dexcube::scenarios dexcube_warnings)
target_include_directories(figure_bench PRIVATE ${PROJECT_SOURCE_DIR}/scenarios/src)

# The point evaluation's eigenvalues and point_margins, one at a time and in
# batches (docs/performance.md, "Point evaluation").
add_executable(eigenvalues_bench eigenvalues_bench.cpp)
target_link_libraries(eigenvalues_bench PRIVATE dexcube::core dexcube::models Eigen3::Eigen dexcube_warnings)
