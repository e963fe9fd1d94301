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

# The interactive viewer: GLFW window, Dear ImGui panel (Debian's libimgui-dev includes the
# GLFW and OpenGL 3 backends).
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(hyperslice_viewer STATIC viewer/viewer.cpp)
target_include_directories(hyperslice_viewer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_path(IMGUI_BACKENDS_DIR imgui_impl_glfw.h PATHS ${IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends REQUIRED)
target_include_directories(hyperslice_viewer SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS} "${IMGUI_BACKENDS_DIR}")
target_link_libraries(hyperslice_viewer PUBLIC hyperslice_render PRIVATE glfw PkgConfig::IMGUI hs_warnings)

add_executable(hyperslice
  cli/main.cpp
  cli/cmd_view.cpp
  cli/arguments.cpp
  cli/cmd_bench.cpp
  cli/cmd_render.cpp
  cli/cmd_info.cpp
  cli/cmd_mesh.cpp
  cli/cmd_slice.cpp
)
target_include_directories(hyperslice PRIVATE cli "${PROJECT_SOURCE_DIR}/bench")
target_link_libraries(hyperslice PRIVATE hyperslice_viewer hs_cli11 hs_warnings)
