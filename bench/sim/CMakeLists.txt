# Kernel timings of granvdw-sim (not a test: run build/bench/sim/bench_sim_kernels).
add_executable(bench_sim_kernels bench_kernels.cpp)
target_link_libraries(bench_sim_kernels PRIVATE granvdw_sim benchmark::benchmark)
