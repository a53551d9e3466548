# Kernel timings of granvdw-sim (not a test: run build/bench/sim/bench_sim_kernels).
add_executable(bench_sim_kernels bench_kernels.cpp)
target_link_libraries(bench_sim_kernels PRIVATE granvdw_sim benchmark::benchmark)
# Cycles of sqrt, division and gathers on this CPU (not a test).
add_executable(bench_cpu_costs cpu_costs.cpp)
target_compile_options(bench_cpu_costs PRIVATE -Wno-psabi -Wno-uninitialized -Wno-maybe-uninitialized)  # intrinsics headers
