# Headers valid in both C++ and OpenCL C: per-tetrahedron logic written once for both paths.
add_library(hs_kernel_headers INTERFACE)
target_include_directories(hs_kernel_headers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
