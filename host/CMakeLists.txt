# host/: the engine and everything that runs on the host. One CMake target per folder; every
# include is module-prefixed from host/ ("engine/engine.h", "cl/runtime.h", ...).
#
#   cl          hyperslice_cl          OpenCL runtime: devices, context, queue, program builds
#   engine      hyperslice_engine      resident complex, virtual-processor layer, both slicing paths
#   cluster     hyperslice_cluster     the tetrahedra dealt out to ranks: deals, shares, their pieces merged
#               hyperslice_mpi         slice and timeline under mpirun        (MPI)
#   io          hyperslice_io          section writers (PLY, OBJ, VTP, PVTP, glTF sweeps)
#   perf        hyperslice_perf        stopwatch, median-of-repeats, peak memory
#   vtkpeer     hyperslice_vtkpeer     VTK's contour filter: the tests' oracle, bench's peer  (VTK)
#   topology    hyperslice_topology    the topology timeline: critical points, one slice per interval
#   benchsuite  hyperslice_benchsuite  the benchmark spec and suite (`hyperslice bench`, bench/)
#   render      hyperslice_render      headless OpenGL pictures              (graphics)
#   demo        hyperslice_demo        the paper's Plates                    (graphics)
#   viewer      hyperslice_viewer      the interactive window                (graphics)
#   plot        hyperslice_plot        timeline pictures (Cairo: PNG, SVG)   (graphics)
#   web         hyperslice_web         `share`: one HTML page that slices the complex (emscripten)
#   jobs        hyperslice_jobs        the commands' work as library calls (slice, timeline, info)
#   cli         hyperslice             the command line: parse, call, print
find_package(OpenCL REQUIRED)

add_library(hyperslice_cl STATIC cl/runtime.cpp)
target_include_directories(hyperslice_cl PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_cl PUBLIC OpenCL::OpenCL hyperslice_files PRIVATE hs_warnings)

add_library(hyperslice_engine STATIC
  engine/cl_path.cpp
  engine/critical.cpp
  engine/double_points.cpp
  engine/engine.cpp
  engine/engine_auto.cpp
  engine/engine_opencl.cpp
  engine/engine_serial.cpp
  engine/hyperplane.cpp
  engine/live_blocks.cpp
  engine/resident.cpp
  engine/surface.cpp
)
target_include_directories(hyperslice_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_engine PUBLIC hyperslice_complex hyperslice_cl PRIVATE hs_embedded_kernels
                      hs_kernels_on_host hs_warnings)
# The sequential path must round like the kernels (which turn FP_CONTRACT off). C++20 for the
# programs' launches by name (designated initializers, engine/vp_set.h); the rest of the tree is
# C++17, as VTK 9.1's headers do not compile as C++20.
target_compile_options(hyperslice_engine PRIVATE -ffp-contract=off)
set_target_properties(hyperslice_engine PROPERTIES CXX_STANDARD 20)

add_library(hyperslice_cluster STATIC cluster/deal.cpp cluster/file_rows.cpp cluster/share.cpp)
target_include_directories(hyperslice_cluster PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_cluster PUBLIC hyperslice_engine PRIVATE hs_kernel_headers hs_warnings)

add_library(hyperslice_io STATIC io/gltf_sweep.cpp io/surface_writers.cpp)
target_include_directories(hyperslice_io PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_io PUBLIC hyperslice_engine PRIVATE nlohmann_json::nlohmann_json hs_warnings)
if(HS_WITH_GLTF)
  target_link_libraries(hyperslice_io PRIVATE TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer)
  target_compile_definitions(hyperslice_io PRIVATE HS_HAVE_GLTF=1)
else()
  target_compile_definitions(hyperslice_io PRIVATE HS_HAVE_GLTF=0)
endif()

add_library(hyperslice_perf STATIC perf/memory.cpp)
target_include_directories(hyperslice_perf PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_perf PUBLIC hyperslice_files PRIVATE hs_warnings)

if(HS_WITH_VTK)
  add_library(hyperslice_vtkpeer STATIC vtkpeer/contour.cpp)
  target_include_directories(hyperslice_vtkpeer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hyperslice_vtkpeer PUBLIC hs_glm PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
                        VTK::FiltersCore hs_warnings)
endif()

# The topology along a sweep: the timeline (critical points, one slice per interval) and the
# self-check (double points and the curves they leave in a section).
add_library(hyperslice_topology STATIC topology/selfcheck.cpp topology/timeline.cpp)
target_include_directories(hyperslice_topology PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_topology PUBLIC hyperslice_engine PRIVATE hyperslice_meshing hs_warnings)

add_library(hyperslice_benchsuite STATIC benchsuite/commands.cpp benchsuite/isosurfaces.cpp benchsuite/suite.cpp
            benchsuite/table.cpp)
target_include_directories(hyperslice_benchsuite PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_benchsuite PUBLIC hyperslice_engine hyperslice_meshing hyperslice_perf
                      nlohmann_json::nlohmann_json PRIVATE hs_warnings)
if(HS_WITH_VTK)
  target_compile_definitions(hyperslice_benchsuite PRIVATE HS_WITH_VTK)
  target_link_libraries(hyperslice_benchsuite PRIVATE hyperslice_import hyperslice_vtkpeer VTK::CommonCore
                        VTK::CommonDataModel VTK::IOXML VTK::IOCore VTK::FiltersCore)
endif()

# The commands' work as library calls (the CLI parses, calls one, prints): slice, timeline and
# info jobs, and the JSON and text of what they report.
add_library(hyperslice_jobs STATIC jobs/import_job.cpp jobs/info_job.cpp jobs/mesh_job.cpp jobs/requests.cpp jobs/selfcheck_job.cpp
            jobs/share_job.cpp jobs/slice_job.cpp jobs/timeline_job.cpp)
target_include_directories(hyperslice_jobs PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_jobs PUBLIC hyperslice_engine hyperslice_topology hyperslice_io hyperslice_meshing hyperslice_web
                      hyperslice_import hyperslice_perf nlohmann_json::nlohmann_json PRIVATE hs_warnings)

# slice under mpirun: the MPI world, the ranks' digest check and gathering (cluster/mpi_run.h).
if(HS_WITH_MPI)
  add_library(hyperslice_mpi STATIC cluster/mpi_run.cpp)
  target_link_libraries(hyperslice_mpi PUBLIC hyperslice_jobs hyperslice_cluster PRIVATE MPI::MPI_CXX hs_warnings)
endif()

# The page of `hyperslice share`: its slicer is the engine's sequential path compiled by
# emscripten (web/slicer_wasm.cpp over the same sources and generated kernels as
# hyperslice_engine), embedded with the page's template and script into the binary.
set(HS_WEB_GEN "${CMAKE_CURRENT_BINARY_DIR}/web")
file(MAKE_DIRECTORY "${HS_WEB_GEN}/glm-include")
set(HS_SLICER_JS "-")
if(HS_WITH_WEB)
  find_program(HS_EMXX em++)
  if(HS_EMXX)
    # Debian's emscripten runs its tools on node with Debian's node modules (acorn).
    file(CREATE_LINK "${GLM_INCLUDE_DIR}/glm" "${HS_WEB_GEN}/glm-include/glm" SYMBOLIC)
    set(HS_SLICER_SOURCES
      "${CMAKE_CURRENT_SOURCE_DIR}/web/slicer_wasm.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/engine/engine_serial.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/engine/hyperplane.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/engine/live_blocks.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/engine/resident.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/engine/surface.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/engine/critical.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/engine/double_points.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/topology/selfcheck.cpp"
      "${CMAKE_CURRENT_SOURCE_DIR}/topology/timeline.cpp"
      "${PROJECT_BINARY_DIR}/kernels/slice_host.cpp"
      "${PROJECT_BINARY_DIR}/kernels/critical_host.cpp"
      "${PROJECT_BINARY_DIR}/kernels/double_points_host.cpp"
      "${PROJECT_SOURCE_DIR}/mesh/complex/device_form.cpp"
      "${PROJECT_SOURCE_DIR}/mesh/complex/validate.cpp"
      "${PROJECT_SOURCE_DIR}/mesh/files/huge_pages.cpp"
      "${PROJECT_SOURCE_DIR}/mesh/files/machine.cpp")
    file(GLOB_RECURSE HS_SLICER_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/engine/*.h"
         "${CMAKE_CURRENT_SOURCE_DIR}/topology/*.h" "${PROJECT_SOURCE_DIR}/mesh/files/*.h"
         "${PROJECT_SOURCE_DIR}/kernels/common/*.h" "${PROJECT_SOURCE_DIR}/mesh/complex/*.h")
    set(HS_SLICER_JS "${HS_WEB_GEN}/hs_slicer.js")
    add_custom_command(
      OUTPUT "${HS_SLICER_JS}"
      COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs
              ${HS_EMXX} -O2 -std=c++20 -ffp-contract=off -fexceptions
              -isystem "${HS_WEB_GEN}/glm-include" -I "${CMAKE_CURRENT_SOURCE_DIR}" -I "${PROJECT_SOURCE_DIR}/mesh"
              -I "${PROJECT_SOURCE_DIR}/kernels" -I "${PROJECT_BINARY_DIR}/kernels/include"
              ${HS_SLICER_SOURCES}
              -sMODULARIZE=1 -sEXPORT_NAME=HsSlicer -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2147483648
              -sENVIRONMENT=web,node -sEXPORTED_FUNCTIONS=_malloc,_free -sEXPORTED_RUNTIME_METHODS=UTF8ToString
              -o "${HS_SLICER_JS}"
      DEPENDS ${HS_SLICER_SOURCES} ${HS_SLICER_HEADERS} hs_kernels_on_host
      COMMENT "Compiling the page's slicer to WebAssembly (emscripten)"
      VERBATIM)
  else()
    message(STATUS "emscripten (em++) not found: hyperslice share will say so; install the Debian package emscripten")
  endif()
endif()
set(HS_PAGE_ASSETS "${HS_WEB_GEN}/page_assets.cpp")
add_custom_command(
  OUTPUT "${HS_PAGE_ASSETS}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${HS_PAGE_ASSETS} -DNAMESPACE=hs::page_assets "-DNAMES=kPageHtml\;kPageJs\;kSlicerJs"
          "-DFILES=${CMAKE_CURRENT_SOURCE_DIR}/web/page.html\;${CMAKE_CURRENT_SOURCE_DIR}/web/page.js\;${HS_SLICER_JS}"
          -P "${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake"
  DEPENDS "${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake" web/page.html web/page.js
          $<$<NOT:$<STREQUAL:${HS_SLICER_JS},->>:${HS_SLICER_JS}>
  COMMENT "Embedding the page's template, script and slicer")
add_library(hyperslice_web STATIC web/share_page.cpp "${HS_PAGE_ASSETS}")
target_include_directories(hyperslice_web PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_web PUBLIC hs_glm nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB hs_warnings)

set(HS_CLI_SOURCES
  cli/main.cpp
  cli/options.cpp
  cli/cmd_bench.cpp
  cli/cmd_export.cpp
  cli/cmd_import.cpp
  cli/cmd_info.cpp
  cli/cmd_mesh.cpp
  cli/cmd_slice.cpp
  cli/cmd_timeline.cpp
  cli/cmd_selfcheck.cpp
  cli/cmd_share.cpp
)
set(HS_CLI_LIBS hyperslice_jobs hyperslice_benchsuite hyperslice_topology hyperslice_import hyperslice_io hyperslice_meshing hs_cli11 nlohmann_json::nlohmann_json)

if(HS_WITH_GRAPHICS)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(PNG REQUIRED)
  # Pictures: headless OpenGL through EGL, PNG files.
  add_library(hyperslice_render STATIC
    render/egl_context.cpp
    render/image.cpp
    render/render_sweep.cpp
    render/renderer.cpp
    render/section_picture.cpp
  )
  target_include_directories(hyperslice_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hyperslice_render PUBLIC hyperslice_engine hyperslice_topology OpenGL::OpenGL OpenGL::EGL PNG::PNG PRIVATE hs_warnings)

  # Timeline pictures: Cairo (PNG and SVG).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
  if(NOT CAIRO_FOUND)
    message(FATAL_ERROR "Cairo not found: install the Debian package libcairo2-dev (scripts/setup.sh), or configure with -DHS_WITH_GRAPHICS=OFF")
  endif()
  add_library(hyperslice_plot STATIC plot/timeline_plot.cpp)
  target_include_directories(hyperslice_plot PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hyperslice_plot PUBLIC hyperslice_topology PRIVATE PkgConfig::CAIRO hs_warnings)

  add_library(hyperslice_demo STATIC demo/plates.cpp)
  target_include_directories(hyperslice_demo PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hyperslice_demo PUBLIC hyperslice_render hyperslice_meshing hyperslice_perf hyperslice_plot
                        nlohmann_json::nlohmann_json PRIVATE hs_warnings)

  # The interactive viewer: GLFW window, Dear ImGui panel (Debian's libimgui-dev includes the
  # GLFW and OpenGL 3 backends).
  find_package(glfw3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  add_library(hyperslice_viewer STATIC viewer/viewer.cpp)
  target_include_directories(hyperslice_viewer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  find_path(IMGUI_BACKENDS_DIR imgui_impl_glfw.h PATHS ${IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends REQUIRED)
  target_include_directories(hyperslice_viewer SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS} "${IMGUI_BACKENDS_DIR}")
  target_link_libraries(hyperslice_viewer PUBLIC hyperslice_render hyperslice_topology PRIVATE glfw PkgConfig::IMGUI hs_warnings)

  list(APPEND HS_CLI_SOURCES cli/cmd_render.cpp cli/cmd_view.cpp cli/graphics_options.cpp)
  list(APPEND HS_CLI_LIBS hyperslice_demo hyperslice_viewer hyperslice_plot)
else()
  list(APPEND HS_CLI_SOURCES cli/cmd_no_graphics.cpp)
endif()

add_executable(hyperslice ${HS_CLI_SOURCES})
target_link_libraries(hyperslice PRIVATE ${HS_CLI_LIBS} hs_warnings)
if(HS_WITH_MPI)
  target_compile_definitions(hyperslice PRIVATE HS_WITH_MPI)
  target_link_libraries(hyperslice PRIVATE hyperslice_mpi)
endif()
if(HS_WITH_GRAPHICS)
  target_compile_definitions(hyperslice PRIVATE HS_WITH_GRAPHICS)
endif()
if(HS_WITH_REGINA)
  target_compile_definitions(hyperslice PRIVATE HS_WITH_REGINA)
  target_link_libraries(hyperslice PRIVATE hyperslice_regina)
endif()
