# dexcube::solver - pure mathematics: intervals, AD, verdicts, paving, search.
# No file or terminal I/O, no models/, no TOML or JSON.
# dexcube::core - the vocabulary below everything else: literals,
# intervals, trig, and the criteria of W (criterion.hpp, constraint.hpp,
# one file per criterion under src/criteria/). dexcube::local and
# dexcube::solver both link it; it links neither.
add_library(dexcube_core
  src/literal.cpp
  src/interval.cpp
  src/trig.cpp
  src/criterion.cpp
  src/eigenvalues.cpp
  src/criteria/registry.cpp
  src/criteria/joint_limits.cpp
  src/criteria/passive_limit.cpp
  src/criteria/kappa.cpp
)
add_library(dexcube::core ALIAS dexcube_core)
# The batch loops of the point evaluation (the eigenvalues, point_margins'
# transmission matrices and psi) are vectorised only when the compiler may
# evaluate both sides of a select, which it does not assume while FP
# exceptions could trap. Nothing in dexcube reads or traps on them (rounding
# does not touch the FP environment), and the values are unchanged: no
# contraction, reassociation or other fast-math license comes with it
# (tests/solver/eigenvalues_test.cpp checks each batch against the scalar
# path to the bit). Both files hold double-precision code only, nothing
# certified.
set_source_files_properties(src/eigenvalues.cpp src/criterion.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
target_include_directories(dexcube_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dexcube_core PUBLIC dexcube::flags Eigen3::Eigen PRIVATE dexcube_warnings)

add_library(dexcube_solver
  src/verify.cpp
  src/pave.cpp
  src/huge_pages.cpp
  src/prove_cube.cpp
  src/largest_cube.cpp
  src/cube_lower.cpp
  src/cube_upper.cpp
  src/cube_ranges.cpp
  src/robust_cube.cpp
  src/optimize_design.cpp
  src/sampling.cpp
)
add_library(dexcube::solver ALIAS dexcube_solver)
target_include_directories(dexcube_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dexcube_solver
  PUBLIC dexcube::core dexcube::flags Eigen3::Eigen
  PRIVATE dexcube_warnings TBB::tbb Threads::Threads)
add_subdirectory(local)
add_subdirectory(rational)
add_subdirectory(check)
