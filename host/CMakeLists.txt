# The command-line program.
add_executable(hyperslice
  cli/main.cpp
  cli/cmd_mesh.cpp
  cli/cmd_info.cpp
)
target_include_directories(hyperslice PRIVATE cli)
target_link_libraries(hyperslice PRIVATE hyperslice_mesh hs_cli11 hs_warnings)
