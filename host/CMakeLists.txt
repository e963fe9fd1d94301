# The engine (OpenCL runtime, virtual-processor layer, both slicing paths), surface writers,
# and the command-line program.
find_package(OpenCL REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)

add_library(hyperslice_engine STATIC
  cl/runtime.cpp
  engine/engine_opencl.cpp
  engine/engine_serial.cpp
  engine/hyperplane.cpp
  engine/resident.cpp
  engine/surface.cpp
  io/surface_writers.cpp
)
target_include_directories(hyperslice_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/engine")
target_link_libraries(hyperslice_engine PUBLIC hyperslice_mesh OpenCL::OpenCL PRIVATE hs_embedded_kernels hs_warnings)
# The sequential path must round like the kernels (which turn FP_CONTRACT off).
target_compile_options(hyperslice_engine PRIVATE -ffp-contract=off)

# Pictures: headless OpenGL through EGL, PNG files.
add_library(hyperslice_render STATIC
  render/egl_context.cpp
  render/image.cpp
  render/renderer.cpp
)
target_include_directories(hyperslice_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_render PUBLIC hyperslice_engine OpenGL::OpenGL OpenGL::EGL PNG::PNG PRIVATE hs_warnings)

add_executable(hyperslice
  cli/main.cpp
  cli/arguments.cpp
  cli/cmd_bench.cpp
  cli/cmd_render.cpp
  cli/cmd_info.cpp
  cli/cmd_mesh.cpp
  cli/cmd_slice.cpp
)
target_include_directories(hyperslice PRIVATE cli "${PROJECT_SOURCE_DIR}/bench")
target_link_libraries(hyperslice PRIVATE hyperslice_render hs_cli11 hs_warnings)
