# dexcube::exact - the exact check that a box lies in the leg cylinders.
# CGAL (header-only, with GMP and MPFR) is seen by this one translation unit;
# the public header exposes only std and dexcube types.
find_package(CGAL REQUIRED)

add_library(dexcube_exact
  src/exact_check.cpp
)
add_library(dexcube::exact ALIAS dexcube_exact)
target_include_directories(dexcube_exact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dexcube_exact
  PUBLIC dexcube::models
  PRIVATE CGAL::CGAL dexcube::rational dexcube_warnings)
