# dexcube::models - mechanisms implementing the solver's Mechanism concept.
add_library(dexcube_models
  src/linear_pkm.cpp
  src/linear_pkm_machine.cpp
  src/delta.cpp
  src/tsai_3upu.cpp
)
add_library(dexcube::models ALIAS dexcube_models)
target_include_directories(dexcube_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dexcube_models PUBLIC dexcube::solver PRIVATE dexcube_warnings)
add_subdirectory(exact)
