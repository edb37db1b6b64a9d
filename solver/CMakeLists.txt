# dexcube::solver - pure mathematics: intervals, AD, verdicts, paving, search.
# No file or terminal I/O, no models/, no TOML or JSON.
add_library(dexcube_solver
  src/literal.cpp
  src/interval.cpp
  src/trig.cpp
  src/criterion.cpp
  src/verify.cpp
  src/pave.cpp
  src/huge_pages.cpp
  src/prove_cube.cpp
  src/largest_cube.cpp
  src/robust_cube.cpp
  src/optimize_design.cpp
  src/sampling.cpp
)
add_library(dexcube::solver ALIAS dexcube_solver)
target_include_directories(dexcube_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dexcube_solver
  PUBLIC dexcube::flags Eigen3::Eigen
  PRIVATE dexcube_warnings TBB::tbb Threads::Threads)
add_subdirectory(local)
add_subdirectory(rational)
add_subdirectory(check)
