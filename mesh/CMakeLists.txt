# Offline, host-only: models, curvature, sites, TetGen, the complex, validation, files.
add_library(hyperslice_mesh STATIC
  complex.cpp
  complex_io.cpp
  curvature.cpp
  delaunay2d.cpp
  mesher.cpp
  model.cpp
  perm.cpp
  sites.cpp
  spatial_order.cpp
  validate.cpp
)
target_include_directories(hyperslice_mesh PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hyperslice_mesh PUBLIC hs_kernel_headers hs_glm PRIVATE TetGen::tet hs_warnings)
