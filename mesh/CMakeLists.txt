# mesh/files: the plumbing every module that reads, writes or runs something uses, and nothing
# of the mathematics: the error root (hs::Error and its kinds), files that land whole or not at
# all, checksums, progress lines, VTK XML writing, child processes without a shell, cleanup on
# signals. Included as "files/...".
add_library(hyperslice_files STATIC
  files/atomic_file.cpp
  files/checksum.cpp
  files/child_process.cpp
  files/digest.cpp
  files/huge_pages.cpp
  files/machine.cpp
  files/messages.cpp
  files/progress_ticker.cpp
  files/signal_cleanup.cpp
  files/vtk_xml.cpp
)
target_include_directories(hyperslice_files PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_files PRIVATE OpenSSL::Crypto ZLIB::ZLIB Threads::Threads hs_warnings)

# mesh/complex: the core data type every module shares (permutations, TetComplex, cell-tuples,
# gluing, validation, the .hsc file, VTU export). No TetGen.
add_library(hyperslice_complex STATIC
  complex/cell_tuple.cpp
  complex/complex_file.cpp
  complex/device_form.cpp
  complex/gluing.cpp
  complex/normals.cpp
  complex/perm.cpp
  complex/quality.cpp
  complex/trusted_file.cpp
  complex/validate.cpp
  complex/validate_reference.cpp
  complex/vtu_export.cpp
)
# Included as "complex/...".
target_include_directories(hyperslice_complex PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_complex PUBLIC hyperslice_files hs_kernel_headers hs_glm
                      PRIVATE nlohmann_json::nlohmann_json hs_warnings)

# mesh/meshing: the offline pipeline from a model to a complex (models, curvature, sites,
# 2D Delaunay of identified facets, TetGen, gluing, renumbering, the 3-sphere). Included as
# "meshing/...".
add_library(hyperslice_meshing STATIC
  meshing/box_motions.cpp
  meshing/box_sites.cpp
  meshing/curvature.cpp
  meshing/delaunay2d.cpp
  meshing/delaunay3d.cpp
  meshing/description.cpp
  meshing/memory_estimate.cpp
  meshing/mesher.cpp
  meshing/model.cpp
  meshing/seam_delaunay.cpp
  meshing/sites.cpp
  meshing/spatial_order.cpp
  meshing/sphere3.cpp
  meshing/stage_timer.cpp
)
target_include_directories(hyperslice_meshing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(hyperslice_meshing PRIVATE HS_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
target_link_libraries(hyperslice_meshing PUBLIC hyperslice_complex
                      PRIVATE TetGen::tet tomlplusplus::tomlplusplus muparser::muparser hs_warnings)
if(HS_WITH_CGAL)
  target_link_libraries(hyperslice_meshing PRIVATE hs_cgal)
  target_compile_definitions(hyperslice_meshing PRIVATE HS_HAVE_CGAL=1)
else()
  target_compile_definitions(hyperslice_meshing PRIVATE HS_HAVE_CGAL=0)
endif()

# mesh/import: tetrahedral meshes with point fields from VTK (.vtu, .vtk) and Gmsh (.msh) files,
# read by those libraries, into complexes (a field's graph, or an immersion). Included as
# "import/...".
add_library(hyperslice_import STATIC
  import/gmsh_part.cpp
  import/gmsh_reader.cpp
  import/helper_process.cpp
  import/import.cpp
  import/mesh_answer.cpp
  import/tet_mesh.cpp
  import/tetgen_box.cpp
  import/vtk_reader.cpp
)
target_include_directories(hyperslice_import PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_import PUBLIC hyperslice_meshing PRIVATE TetGen::tet hs_warnings)
# The readers run in processes of their own (import/helper_process.h says why), built beside
# the hyperslice program: hyperslice-vtk (VTK) and hyperslice-gmsh (Gmsh's SDK).
target_compile_definitions(hyperslice_import PRIVATE HS_HELPER_DIR="${PROJECT_BINARY_DIR}/host")
if(HS_WITH_VTK)
  # VTK's side: the reader the helper runs (and the fuzz target checks in its own process).
  add_library(hyperslice_vtkfile STATIC import/vtk_file.cpp)
  target_include_directories(hyperslice_vtkfile PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hyperslice_vtkfile PUBLIC hyperslice_meshing PRIVATE VTK::CommonCore VTK::CommonDataModel
                        VTK::CommonExecutionModel VTK::IOLegacy VTK::IOXML hs_warnings)
  add_executable(hyperslice-vtk import/vtk_helper.cpp import/sandbox.cpp)
  target_link_libraries(hyperslice-vtk PRIVATE hyperslice_vtkfile hs_warnings)
  set_target_properties(hyperslice-vtk PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/host")
  target_compile_definitions(hyperslice_import PRIVATE HS_WITH_VTK)
  add_dependencies(hyperslice_import hyperslice-vtk)
endif()
if(HS_WITH_GMSH)
  add_executable(hyperslice-gmsh import/gmsh_helper.cpp import/sandbox.cpp)
  target_include_directories(hyperslice-gmsh PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hyperslice-gmsh PRIVATE Gmsh::gmsh hs_glm hs_warnings)
  set_target_properties(hyperslice-gmsh PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/host")
  target_compile_definitions(hyperslice_import PRIVATE HS_WITH_GMSH)
  add_dependencies(hyperslice_import hyperslice-gmsh)
endif()

# mesh/regina: the complex as a Regina triangulation (isomorphism signature, homology, data
# files), through Regina's own library. Included as "regina/...".
if(HS_WITH_REGINA)
  add_library(hyperslice_regina STATIC regina/regina_export.cpp)
  target_include_directories(hyperslice_regina PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(hyperslice_regina PUBLIC hyperslice_complex nlohmann_json::nlohmann_json PRIVATE Regina::engine hs_warnings)
endif()
