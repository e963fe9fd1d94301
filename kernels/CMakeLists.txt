# Headers valid in both C++ and OpenCL C: per-tetrahedron logic written once for both paths.
# Included as "common/..." (module-prefixed).
add_library(hs_kernel_headers INTERFACE)
target_include_directories(hs_kernel_headers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hs_kernel_headers INTERFACE hs_glm)

# The OpenCL programs, embedded into the binary as strings at build time (headers expanded,
# line numbers kept), each with a generated header of typed kernel signatures and named
# arguments (kernels/NAME_signatures.h), its C++ build (NAME_host.cpp: the sequential path
# runs the same kernels) and a depfile that tracks every header the program includes.
add_executable(hs_embed_kernel "${PROJECT_SOURCE_DIR}/cmake/embed_kernel.cpp")
target_link_libraries(hs_embed_kernel PRIVATE hs_warnings)

set(HS_KERNEL_GEN "${CMAKE_CURRENT_BINARY_DIR}/include/kernels")
file(MAKE_DIRECTORY "${HS_KERNEL_GEN}")
add_library(hs_embedded_kernels STATIC)
# The same kernels compiled as C++, for the sequential path (rounding as the kernels do: no
# contraction into fused multiply-adds).
add_library(hs_kernels_on_host STATIC)
foreach(program slice critical double_points)
  set(out_cpp "${CMAKE_CURRENT_BINARY_DIR}/${program}_cl.cpp")
  set(out_h "${HS_KERNEL_GEN}/${program}_signatures.h")
  set(out_host "${CMAKE_CURRENT_BINARY_DIR}/${program}_host.cpp")
  add_custom_command(
    OUTPUT "${out_cpp}" "${out_h}" "${out_host}"
    COMMAND hs_embed_kernel "${CMAKE_CURRENT_SOURCE_DIR}/${program}.cl" "${CMAKE_CURRENT_SOURCE_DIR}"
            "${out_cpp}" "${out_h}" "${out_host}" "${CMAKE_CURRENT_BINARY_DIR}/${program}_cl.d" ${program}
    DEPENDS hs_embed_kernel "${program}.cl"
    DEPFILE "${CMAKE_CURRENT_BINARY_DIR}/${program}_cl.d"
    COMMENT "Embedding kernels/${program}.cl")
  target_sources(hs_embedded_kernels PRIVATE "${out_cpp}" "${out_h}")
  target_sources(hs_kernels_on_host PRIVATE "${out_host}")
endforeach()
# Included as "kernels/slice_signatures.h".
target_include_directories(hs_embedded_kernels PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/include")
target_link_libraries(hs_embedded_kernels PUBLIC hs_kernel_headers)
target_include_directories(hs_kernels_on_host PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hs_kernels_on_host PUBLIC hs_embedded_kernels PRIVATE hs_warnings)
target_compile_options(hs_kernels_on_host PRIVATE -ffp-contract=off)
set_target_properties(hs_kernels_on_host PROPERTIES CXX_STANDARD 20)
