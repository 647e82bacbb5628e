# Google Benchmark programs (-DVALVEMAP_BUILD_BENCHMARKS=ON; scripts/bench builds and runs them).

valvemap_add_benchmark(NAME log_benchmark SOURCES log_benchmark.cc DEPS valvemap::log)
valvemap_add_benchmark(NAME sim_benchmark SOURCES sim_benchmark.cc DEPS valvemap::sim)
valvemap_add_benchmark(NAME sysid_benchmark SOURCES sysid_benchmark.cc DEPS valvemap::stage valvemap::log)
valvemap_add_benchmark(NAME frf_benchmark SOURCES frf_benchmark.cc DEPS valvemap::frf)
if(TARGET frf_benchmark)
  target_include_directories(frf_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # the tests' chirp record
endif()
valvemap_add_benchmark(NAME zone_benchmark SOURCES zone_benchmark.cc DEPS valvemap::zone)
valvemap_add_benchmark(NAME runtime_benchmark SOURCES runtime_benchmark.cc
  DEPS valvemap::runtime valvemap::design valvemap::orifice valvemap::kinematics)
valvemap_add_benchmark(NAME orifice_fit_benchmark SOURCES orifice_fit_benchmark.cc
  DEPS valvemap::orifice)
valvemap_add_benchmark(NAME closed_loop_benchmark SOURCES closed_loop_benchmark.cc DEPS valvemap::proof)
# valvemap regress launches the tools as child processes: build them and point it at them.
valvemap_add_benchmark(NAME regress_benchmark SOURCES regress_benchmark.cc DEPS valvemap::regress)
if(TARGET regress_benchmark)
  add_dependencies(regress_benchmark valvemap sysid valvesim)
  target_compile_definitions(regress_benchmark PRIVATE VALVEMAP_TOOLS_DIR="$<TARGET_FILE_DIR:valvemap>")
endif()
