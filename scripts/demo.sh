#!/usr/bin/env bash
# The main job on the built-in default: sets up, builds, then reproduces the paper's Plates 1-8
# (torus3, a = 4, b = 2, 6,500 sites; w0 = 0.1 .. 6.6) into plates/: eight PNGs, a contact
# sheet, and the table beside the paper's figures (plates.md, plates.json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --plates
scripts/build.sh --plates >/dev/null
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$PWD/build/mesa-cache}"
build/host/hyperslice demo -o plates "$@"
