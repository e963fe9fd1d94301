# Headers valid in both C++ and OpenCL C: per-tetrahedron logic written once for both paths.
add_library(hs_kernel_headers INTERFACE)
target_include_directories(hs_kernel_headers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hs_kernel_headers INTERFACE hs_glm)

# The OpenCL programs, embedded into the binary as strings at build time (headers expanded,
# line numbers kept).
add_executable(hs_embed_kernel "${PROJECT_SOURCE_DIR}/cmake/embed_kernel.cpp")
target_link_libraries(hs_embed_kernel PRIVATE hs_warnings)
set(HS_KERNEL_HEADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/common/portable.h
  ${CMAKE_CURRENT_SOURCE_DIR}/common/perm.h
  ${CMAKE_CURRENT_SOURCE_DIR}/common/cell_tuple.h
  ${CMAKE_CURRENT_SOURCE_DIR}/common/slice.h)
set(HS_EMBEDDED_SLICE "${CMAKE_CURRENT_BINARY_DIR}/slice_cl.cpp")
add_custom_command(
  OUTPUT "${HS_EMBEDDED_SLICE}"
  COMMAND hs_embed_kernel ${CMAKE_CURRENT_SOURCE_DIR}/slice.cl ${CMAKE_CURRENT_SOURCE_DIR}
          ${HS_EMBEDDED_SLICE} hs_kernel_source_slice
  DEPENDS hs_embed_kernel slice.cl ${HS_KERNEL_HEADERS}
  COMMENT "Embedding kernels/slice.cl")
add_library(hs_embedded_kernels STATIC "${HS_EMBEDDED_SLICE}")
