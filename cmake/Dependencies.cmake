# Debian packages the build needs (scripts/setup.sh installs them). Each missing one stops the
# configure step with one line naming the package.

find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet)
if(NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
  message(FATAL_ERROR "TetGen not found: install the Debian package libtet1.5-dev (scripts/setup.sh)")
endif()
add_library(TetGen::tet UNKNOWN IMPORTED)
set_target_properties(TetGen::tet PROPERTIES IMPORTED_LOCATION "${TETGEN_LIBRARY}"
                      INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
                      INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}")

find_path(GLM_INCLUDE_DIR glm/glm.hpp)
if(NOT GLM_INCLUDE_DIR)
  message(FATAL_ERROR "GLM not found: install the Debian package libglm-dev (scripts/setup.sh)")
endif()
add_library(hs_glm INTERFACE)
target_include_directories(hs_glm SYSTEM INTERFACE "${GLM_INCLUDE_DIR}")

find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT CLI11_INCLUDE_DIR)
  message(FATAL_ERROR "CLI11 not found: install the Debian package libcli11-dev (scripts/setup.sh)")
endif()
add_library(hs_cli11 INTERFACE)
target_include_directories(hs_cli11 SYSTEM INTERFACE "${CLI11_INCLUDE_DIR}")

find_package(tomlplusplus QUIET)
if(NOT tomlplusplus_FOUND)
  message(FATAL_ERROR "toml++ not found: install the Debian package libtomlplusplus-dev (scripts/setup.sh)")
endif()
find_package(muparser QUIET)
if(NOT muparser_FOUND)
  message(FATAL_ERROR "muparser not found: install the Debian package libmuparser-dev (scripts/setup.sh)")
endif()

find_package(nlohmann_json 3 QUIET)
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "nlohmann/json not found: install the Debian package nlohmann-json3-dev (scripts/setup.sh)")
endif()

if(HS_WITH_VTK)
  find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonTransforms FiltersCore
               IOLegacy IOXML)
  if(NOT VTK_FOUND)
    message(FATAL_ERROR "VTK not found: install the Debian package libvtk9-dev (scripts/setup.sh), or configure with -DHS_WITH_VTK=OFF (then .vtu and .vtk are refused)")
  endif()
endif()
if(HS_WITH_GMSH)
  find_path(GMSH_INCLUDE_DIR gmsh.h)
  find_library(GMSH_LIBRARY NAMES gmsh)
  if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
    message(FATAL_ERROR "Gmsh's SDK not found: install the Debian package libgmsh-dev (scripts/setup.sh), or configure with -DHS_WITH_GMSH=OFF (then .msh is refused)")
  endif()
  add_library(Gmsh::gmsh UNKNOWN IMPORTED)
  set_target_properties(Gmsh::gmsh PROPERTIES IMPORTED_LOCATION "${GMSH_LIBRARY}"
                        INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}")
endif()

if(HS_WITH_REGINA)
  find_path(REGINA_INCLUDE_DIR regina-normal/triangulation/dim3.h)
  find_library(REGINA_LIBRARY NAMES regina-engine)
  find_package(LibXml2 QUIET)
  find_library(GMP_LIBRARY NAMES gmp)
  find_library(GMPXX_LIBRARY NAMES gmpxx)
  if(NOT REGINA_INCLUDE_DIR OR NOT REGINA_LIBRARY OR NOT LibXml2_FOUND OR NOT GMP_LIBRARY OR NOT GMPXX_LIBRARY)
    message(FATAL_ERROR "Regina not found: install the Debian package regina-normal-dev (scripts/setup.sh), or configure with -DHS_WITH_REGINA=OFF (then export --regina is refused)")
  endif()
  add_library(Regina::engine UNKNOWN IMPORTED)
  set_property(TARGET Regina::engine PROPERTY IMPORTED_LOCATION "${REGINA_LIBRARY}")
  set_property(TARGET Regina::engine PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${REGINA_INCLUDE_DIR}"
               "${REGINA_INCLUDE_DIR}/regina-normal")
  set_property(TARGET Regina::engine PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${REGINA_INCLUDE_DIR}"
               "${REGINA_INCLUDE_DIR}/regina-normal")
  set_property(TARGET Regina::engine PROPERTY INTERFACE_LINK_LIBRARIES LibXml2::LibXml2 "${GMPXX_LIBRARY}" "${GMP_LIBRARY}")
endif()

if(HS_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(HS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
