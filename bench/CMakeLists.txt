# Google Benchmark programs:
#   build/bench/hs_bench_mesh   meshing stages (sites, TetGen, glue, validate, save)
#   build/bench/hs_bench_slice  slicing, both paths, on benchsuite/spec.h's meshes and hyperplanes
#   build/bench/hs_bench_deal   the tetrahedra dealt out to ranks: each rank's work and ghost layer
# `hyperslice bench` is the one-command summary with the same spec (host/benchsuite).
add_executable(hs_bench_mesh bench_mesh.cpp)
target_link_libraries(hs_bench_mesh PRIVATE hyperslice_meshing hyperslice_perf benchmark::benchmark hs_warnings)

add_executable(hs_bench_slice bench_slice.cpp)
target_link_libraries(hs_bench_slice PRIVATE hyperslice_benchsuite hyperslice_topology benchmark::benchmark hs_warnings)
target_compile_definitions(hs_bench_slice PRIVATE HS_BENCH_CACHE="${CMAKE_BINARY_DIR}/bench-cache")

add_executable(hs_bench_deal bench_deal.cpp)
target_link_libraries(hs_bench_deal PRIVATE hyperslice_cluster hyperslice_benchsuite benchmark::benchmark hs_warnings)
target_compile_definitions(hs_bench_deal PRIVATE HS_BENCH_CACHE="${CMAKE_BINARY_DIR}/bench-cache")

# The VTK peer side by side with both paths (built where VTK is, -DHS_WITH_VTK=ON).
if(HS_WITH_VTK)
  add_executable(hs_bench_vtk bench_vtk.cpp)
  target_link_libraries(hs_bench_vtk PRIVATE hyperslice_benchsuite ${VTK_LIBRARIES})
  target_compile_definitions(hs_bench_vtk PRIVATE HS_BENCH_CACHE="${CMAKE_BINARY_DIR}/bench-cache")
endif()
