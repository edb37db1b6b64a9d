# dexcube::scenarios - scenario files (TOML), overrides and JSON results;
# and the dexcube command built on it.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(fmt REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)  # exact sums of literals (sweeps)

add_library(dexcube_scenarios
  src/scenario.cpp
  src/literal.cpp
  src/spelling.cpp
  src/output.cpp
  src/figures/svg.cpp
  src/figures/paving_svg.cpp
  src/figures/sweep_svg.cpp
  src/figures/layout.cpp
  src/figures/log_plot.cpp
  src/figures/mesh.cpp
  src/figures/figure_files.cpp
)
add_library(dexcube::scenarios ALIAS dexcube_scenarios)
target_include_directories(dexcube_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(dexcube_scenarios PRIVATE DEXCUBE_VERSION="${PROJECT_VERSION}")
target_link_libraries(dexcube_scenarios
  PUBLIC dexcube::solver dexcube::models nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::GMP dexcube_warnings)

add_executable(dexcube
  src/main.cpp
  src/tasks/tasks.cpp
  src/tasks/progress.cpp
  src/tasks/verify_task.cpp
  src/tasks/eval_task.cpp
  src/tasks/pave_task.cpp
  src/tasks/solve_task.cpp
  src/tasks/figures_task.cpp
  src/tasks/certificate.cpp
)
target_link_libraries(dexcube PRIVATE dexcube::scenarios dexcube::exact CLI11::CLI11 fmt::fmt dexcube_warnings)
set_target_properties(dexcube PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
