#!/usr/bin/env bash
# Configures and builds hyperslice into build/ (Release). Used by demo.sh and test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHS_WITH_VTK=ON -DHS_WITH_GMSH=ON -DHS_WITH_REGINA=ON >/dev/null
cmake --build build -j"$(nproc)"
