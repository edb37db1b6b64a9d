cmake_minimum_required(VERSION 3.20)
project(dexcube VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEXCUBE_WERROR "Treat warnings as errors in dexcube's own targets" OFF)
# On by default where the build machine has it: the outward rounding calls
# std::fma, a library call unless the target has the FMA instruction.
# Results do not depend on this option. (Not -march=native: GCC 12.2 at -O3
# with AVX-512 miscompiled the Orthoglide preset's construction here, which
# tests/models caught; -mavx2 -mfma builds pass every test.)
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mfma -mavx2")
check_cxx_source_runs("
  #include <immintrin.h>
  int main() { __m256d a = _mm256_set1_pd(2.0); a = _mm256_fmadd_pd(a, a, a);
               return _mm256_cvtsd_f64(a) == 6.0 ? 0 : 1; }" DEXCUBE_HAVE_FMA)
unset(CMAKE_REQUIRED_FLAGS)
option(DEXCUBE_FMA "Compile with -mfma -mavx2 (needs an x86-64-v3 CPU)" ${DEXCUBE_HAVE_FMA})

include(CTest)

# Outward rounding needs every floating-point operation exactly as written:
# no contraction into fma behind our back, no fast-math, no x87 excess precision.
# -fno-math-errno only lets sqrt be one instruction (errno is never read; the
# results are the same IEEE results).
add_library(dexcube_flags INTERFACE)
add_library(dexcube::flags ALIAS dexcube_flags)
target_compile_options(dexcube_flags INTERFACE
  -ffp-contract=off -fno-fast-math -fno-finite-math-only -fno-math-errno
  $<$<BOOL:${DEXCUBE_FMA}>:-mfma -mavx2>)
add_library(dexcube_warnings INTERFACE)
target_compile_options(dexcube_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${DEXCUBE_WERROR}>:-Werror>)

# The Python module (python/, docs/python.md) for Debian's /usr/bin/python3,
# found by path so that another python3 earlier in PATH (pyenv) is not
# taken. AUTO (the default) builds it when python3-dev, python3-numpy and
# pybind11-dev are there. It is a shared object that links the static
# libraries, so they are compiled as position-independent code then, with
# -fno-semantic-interposition so that the dexcube command's code stays as
# fast as without (calls inside a library are not made interposable).
set(DEXCUBE_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (if found), ON or OFF")
set_property(CACHE DEXCUBE_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(DEXCUBE_WITH_PYTHON OFF)
if(NOT DEXCUBE_PYTHON STREQUAL "OFF")
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    set(DEXCUBE_WITH_PYTHON ON)
  elseif(DEXCUBE_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "DEXCUBE_PYTHON is ON but python3-dev, python3-numpy or pybind11-dev is missing (scripts/install-deps)")
  endif()
endif()
message(STATUS "dexcube: Python module ${DEXCUBE_WITH_PYTHON}")
if(DEXCUBE_WITH_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  target_compile_options(dexcube_flags INTERFACE -fno-semantic-interposition)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)

add_subdirectory(solver)
add_subdirectory(models)
add_subdirectory(scenarios)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
if(DEXCUBE_WITH_PYTHON)
  add_subdirectory(python)
endif()

# A libFuzzer harness for the scenario loader (make fuzz; clang only).
option(DEXCUBE_FUZZ "Build the libFuzzer harness tests/fuzz/scenario_fuzz.cpp (needs clang)" OFF)
if(DEXCUBE_FUZZ)
  add_executable(scenario_fuzz tests/fuzz/scenario_fuzz.cpp)
  target_link_libraries(scenario_fuzz PRIVATE dexcube::scenarios)
  target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
endif()

# The cost of certificates (issue 11, docs/certificate.md): defined here so
# that bench/CMakeLists.txt, which another change is editing, stays as is.
add_executable(certificate_bench bench/certificate_bench.cpp)
target_compile_definitions(certificate_bench PRIVATE
  DEXCUBE_EXE="$<TARGET_FILE:dexcube>" DEXCUBE_CHECK_EXE="$<TARGET_FILE:dexcube-check>"
  DEXCUBE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(certificate_bench dexcube dexcube-check)
if(BUILD_TESTING)
  # It writes in a directory of its own under $TMPDIR and removes it.
  add_test(NAME bench/certificate_bench/temporary_directory
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:certificate_bench>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/uranesx.toml
                   -DTMP=${CMAKE_CURRENT_BINARY_DIR}/certificate_bench_tmp
                   -P ${PROJECT_SOURCE_DIR}/bench/certificate_bench_test.cmake)
  set_tests_properties(bench/certificate_bench/temporary_directory PROPERTIES TIMEOUT 120)
endif()
