# dexcube::scenarios - scenario files (TOML), overrides and JSON results;
# and the dexcube command built on it.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(fmt REQUIRED)
find_package(LibLZMA REQUIRED)  # the .vtu/.vtp writers' compressed arrays (src/figures/vtu.cpp)
find_package(PkgConfig REQUIRED)
# --png: the SVG figures rendered in-process (src/figures/png.cpp, librsvg2-dev).
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)

add_library(dexcube_scenarios
  src/scenario.cpp
  src/reader.cpp
  src/nesting.cpp
  src/read_numbers.cpp
  src/overrides.cpp
  src/read_mechanism.cpp
  src/read_criteria.cpp
  src/read_task.cpp
  src/read_sweep.cpp
  src/read_reference.cpp
  src/read_compare.cpp
  src/parameters.cpp
  src/literal.cpp
  src/spelling.cpp
  src/output.cpp
  src/format.cpp
  src/output_file.cpp
  src/figures/svg.cpp
  src/figures/paving_svg.cpp
  src/figures/sweep_svg.cpp
  src/figures/map_svg.cpp
  src/figures/layout.cpp
  src/figures/log_plot.cpp
  src/figures/corners.cpp
  src/figures/mesh.cpp
  src/figures/inner_surface.cpp
  src/figures/vtu.cpp
  src/figures/png.cpp
  src/figures/figure_files.cpp
  src/figures/compare_svg.cpp
  src/tasks/result_codec.cpp
)
add_library(dexcube::scenarios ALIAS dexcube_scenarios)
target_include_directories(dexcube_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(dexcube_scenarios PRIVATE DEXCUBE_VERSION="${PROJECT_VERSION}")
target_link_libraries(dexcube_scenarios
  PUBLIC dexcube::solver dexcube::models nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus dexcube::rational LibLZMA::LibLZMA TBB::tbb PkgConfig::RSVG dexcube_warnings)

# The tasks (verify, eval, pave, solve, sweep, map, optimize): a library
# that the dexcube command and the Python module (python/) both call, each
# task returning the JSON result the command writes (dexcube/scenarios/tasks.hpp).
# The MPI calls of a sweep (tasks/mpi_session.hpp) are left to the program
# that links it: the command links mpi_session.cpp or mpi_session_none.cpp
# (below), the Python module always the latter (one process).
add_library(dexcube_tasks STATIC
  src/tasks/tasks.cpp
  src/tasks/progress.cpp
  src/tasks/verify_task.cpp
  src/tasks/eval_task.cpp
  src/tasks/pave_task.cpp
  src/tasks/solve_task.cpp
  src/tasks/optimize_task.cpp
  src/tasks/compare_task.cpp
  src/tasks/exact_step.cpp
  src/tasks/figures_task.cpp
  src/tasks/certificate.cpp
  src/tasks/map_task.cpp
  src/tasks/sweep_points_run.cpp
  src/tasks/corner_machines.cpp
  src/tasks/sweep_csv.cpp
)
add_library(dexcube::tasks ALIAS dexcube_tasks)
target_link_libraries(dexcube_tasks PUBLIC dexcube::scenarios PRIVATE dexcube::exact fmt::fmt TBB::tbb dexcube_warnings)

add_executable(dexcube src/main.cpp)
target_link_libraries(dexcube PRIVATE dexcube::tasks dexcube::scenarios dexcube::exact CLI11::CLI11 fmt::fmt dexcube_warnings)

# MPI (OpenMPI from Debian) distributes a sweep's points over processes
# (`mpirun -np N dexcube solve map.toml`); without it dexcube is the same
# program with one process. Only mpi_session.cpp sees the MPI header.
# DEXCUBE_MPI: AUTO (the default) uses MPI when CMake finds it, ON requires
# it, OFF leaves it out.
set(DEXCUBE_MPI AUTO CACHE STRING "Distribute sweep points over MPI processes: AUTO (if found), ON or OFF")
set_property(CACHE DEXCUBE_MPI PROPERTY STRINGS AUTO ON OFF)
set(DEXCUBE_WITH_MPI OFF)
if(NOT DEXCUBE_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(DEXCUBE_WITH_MPI ON)
  elseif(DEXCUBE_MPI STREQUAL "ON")
    message(FATAL_ERROR "DEXCUBE_MPI is ON but CMake found no MPI (apt-get install libopenmpi-dev)")
  endif()
endif()
message(STATUS "dexcube: MPI sweeps ${DEXCUBE_WITH_MPI}")
if(DEXCUBE_WITH_MPI)
  target_sources(dexcube PRIVATE src/tasks/mpi_session.cpp)
  target_link_libraries(dexcube PRIVATE MPI::MPI_CXX)
else()
  target_sources(dexcube PRIVATE src/tasks/mpi_session_none.cpp)
endif()
set(DEXCUBE_WITH_MPI ${DEXCUBE_WITH_MPI} PARENT_SCOPE)
set(MPIEXEC_EXECUTABLE ${MPIEXEC_EXECUTABLE} PARENT_SCOPE)
set_target_properties(dexcube PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
