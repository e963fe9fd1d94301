#!/usr/bin/env bash
# Configures and builds hyperslice into build/ (Release). Used by test.sh (everything: the
# commands, the tests, the benchmarks) and, with --plates, by demo.sh (only what the Plates need:
# the engine, the mesher and the pictures, without the tests, the benchmarks and the optional
# readers, writers and runners, so that a fresh machine shows the Plates in minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--plates" ]; then
  on=OFF
  target=(--target hyperslice)
else
  on=ON
  target=()
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHS_BUILD_TESTS=$on -DHS_BUILD_BENCH=$on -DHS_WITH_VTK=$on \
  -DHS_WITH_GMSH=$on -DHS_WITH_REGINA=$on -DHS_WITH_MPI=$on -DHS_WITH_WEB=$on -DHS_WITH_GLTF=$on -DHS_WITH_CGAL=$on \
  -DHS_WITH_GRAPHICS=ON >/dev/null
cmake --build build -j"$(nproc)" "${target[@]}"
