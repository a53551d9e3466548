# Frames per second of the analyzer's families on a thesis-size snapshot
# (not a test: run build/bench/analysis/bench_analyze).
add_executable(bench_analyze bench_analyze.cpp)
target_link_libraries(bench_analyze PRIVATE granvdw_analyze_cli benchmark::benchmark)
