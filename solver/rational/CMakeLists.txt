# dexcube::rational - the exact value of a literal (dexcube/literal.hpp) as
# a GMP rational: exact sums and tolerance ends for the scenarios, the
# tightest double enclosure, and the numbers the CGAL check decides with.
# Its own target so that the solver itself does not link GMP.
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)

add_library(dexcube_rational
  src/rational.cpp
)
add_library(dexcube::rational ALIAS dexcube_rational)
target_include_directories(dexcube_rational PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dexcube_rational
  PUBLIC dexcube::solver PkgConfig::GMP
  PRIVATE dexcube_warnings)
