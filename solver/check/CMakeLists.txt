# dexcube-check: the independent checker of dexcube's certificates
# (docs/certificate.md). It shares no code with solver/ or models/: its own
# intervals (doubles rounded outward, MPFI for literals and trigonometry), its own model of the machines, its
# own pencil test and mean-value form. tests/check/ fails if it links any
# dexcube library.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
pkg_check_modules(CHECK_MPFR REQUIRED IMPORTED_TARGET mpfr)
# GMP's rationals: a tolerance's interval ends, compared exactly (tolerance.cpp)
pkg_check_modules(CHECK_GMP REQUIRED IMPORTED_TARGET gmp)

add_executable(dexcube-check
  src/main.cpp
  src/machine.cpp
  src/read.cpp
  src/tiling.cpp
  src/tolerance.cpp
  src/interval_mpfi.cpp
)
target_include_directories(dexcube-check PRIVATE ${MPFI_INCLUDE_DIR})
target_link_libraries(dexcube-check PRIVATE ${MPFI_LIBRARY} PkgConfig::CHECK_MPFR PkgConfig::CHECK_GMP nlohmann_json::nlohmann_json
                      Threads::Threads)
# The same floating-point flags as dexcube's own targets (CMakeLists.txt),
# written here so as not to link dexcube_flags: the outward rounding of
# interval.hpp needs every operation as written (no contraction), and with
# DEXCUBE_FMA its products' errors take one fma instruction instead of
# Dekker's split.
target_compile_options(dexcube-check PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math
                       -fno-finite-math-only -fno-math-errno $<$<BOOL:${DEXCUBE_FMA}>:-mfma -mavx2>)
set_target_properties(dexcube-check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
