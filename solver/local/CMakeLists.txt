# dexcube::local - local (non-rigorous) optimisation behind one target, so
# that only these translation units see NLopt's and Ipopt's headers.
find_package(NLopt REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(dexcube_local
  src/local_search.cpp
  src/nlopt_backend.cpp
  src/ipopt_backend.cpp
)
add_library(dexcube::local ALIAS dexcube_local)
# Uses the solver's vocabulary (Mechanism, Box, Dual, Criteria and the
# criteria's margins), which lives in dexcube::core, and nothing of
# dexcube_solver: dexcube_solver links this one, and the graph is
# dexcube_solver -> dexcube_local -> dexcube_core. A call into a function
# of dexcube_solver would close a cycle; tests/ builds local_links_alone,
# which links this library without dexcube_solver, so that such a call
# fails the build.
target_include_directories(dexcube_local
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(dexcube_local
  PUBLIC dexcube::core dexcube::flags Eigen3::Eigen
  PRIVATE dexcube_warnings NLopt::nlopt PkgConfig::IPOPT)

target_link_libraries(dexcube_solver PRIVATE dexcube::local)
