# benchmarks (added below)
