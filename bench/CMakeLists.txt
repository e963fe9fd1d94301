# Google Benchmark programs. Run: build/bench/hs_bench_mesh [--benchmark_filter=...]
add_executable(hs_bench_mesh bench_mesh.cpp)
target_link_libraries(hs_bench_mesh PRIVATE hyperslice_mesh benchmark::benchmark hs_warnings)
