#!/usr/bin/env bash
# The main job on the built-in default: sets up, builds, meshes the paper's 3-torus
# (a = 4, b = 2, 6,500 sites) and prints what the program proves about it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh >/dev/null
mkdir -p build/demo
build/host/hyperslice mesh --model torus3 --sites 6500 --seed 1 -o build/demo/torus3.hsc --vtu build/demo/torus3.vtu
build/host/hyperslice info build/demo/torus3.hsc
