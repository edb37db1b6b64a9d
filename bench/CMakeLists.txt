# benchmarks (added below)

# Certifier throughput and paving (docs/performance.md).
add_executable(pave_bench pave_bench.cpp)
target_link_libraries(pave_bench PRIVATE dexcube::solver dexcube::models)
