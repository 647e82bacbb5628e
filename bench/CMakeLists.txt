# Google Benchmark programs (-DVALVEMAP_BUILD_BENCHMARKS=ON; scripts/bench builds and runs them).
