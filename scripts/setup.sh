#!/usr/bin/env bash
# Installs every Debian package hyperslice needs to build, test and run. Idempotent: when all
# are present it only checks (well under a second); otherwise it runs apt-get update first,
# since a fresh machine's package lists may be empty.
set -euo pipefail

# What the Plates need (scripts/demo.sh: `setup.sh --plates`): the engine, the mesher (TetGen),
# PoCL, the pictures (EGL, Mesa, libpng, Cairo) and the viewer's stack, which the graphics build
# includes.
plates=(
  cmake g++ make pkg-config
  libtet1.5-dev                       # TetGen, the library
  pocl-opencl-icd ocl-icd-opencl-dev  # PoCL (OpenCL on the CPU) and the ICD loader
  opencl-headers opencl-clhpp-headers # CL/cl.h and CL/opencl.hpp
  libglm-dev libcli11-dev nlohmann-json3-dev
  libssl-dev                          # SHA-256 (OpenSSL): the complex file's digest, the validated-file cache
  libtomlplusplus-dev libmuparser-dev # model description files: TOML, formulas
  zlib1g-dev                          # share: the page's complex, deflated
  libegl-dev libgl-dev libopengl-dev  # headless OpenGL through EGL (glvnd)
  libegl-mesa0 libglx-mesa0 libgl1-mesa-dri  # Mesa's EGL and GLX, llvmpipe
  libpng-dev
  libcairo2-dev fonts-dejavu-core     # timeline pictures (PNG, SVG) and their text
  libglfw3-dev libimgui-dev           # the interactive viewer
)
# Everything else the commands, the tests and the benchmarks use (scripts/test.sh).
rest=(
  libgtest-dev libbenchmark-dev
  libvtk9-dev libgmsh-dev             # VTK (.vtu, .vtk, the contour oracle) and Gmsh (.msh)
  regina-normal-dev                   # Regina: export, isomorphism signatures, homology
  libcgal-dev                         # CGAL: the seams' Delaunay step, and the tests' oracle of them
  libtbb-dev                          # TBB: CGAL's Delaunay step on every thread
  libtinygltf-dev libmeshoptimizer-dev  # sweeps as glTF 2.0, meshopt-compressed
  python3-meshio                      # the tests read every .vtu back with meshio
  python3-vtk9                        # and with VTK's readers from Python (tests/interop)
  python3-jsonschema                  # the tests check every command's JSON against docs/schema.json
  libopenmpi-dev openmpi-bin          # slice under mpirun (OpenMPI)
  emscripten                          # share: the page's slicer, compiled to WebAssembly
  chromium                            # the tests open the page in headless Chromium
  ffmpeg                              # render --sweep's MP4 and GIF (optional at run time; tested)
  xvfb xauth                          # the viewer's tests run under a virtual X server
)
packages=("${plates[@]}")
if [ "${1:-}" != "--plates" ]; then packages+=("${rest[@]}"); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# The web tests' npm packages, pinned in tests/web/package.json, into tests/web/node_modules
# (ignored by git); a failure only skips those tests, so it does not stop the set-up.
npm_packages() {
  if [ "${1:-}" = "--plates" ] || [ -d tests/web/node_modules/three ] || ! command -v npm >/dev/null 2>&1; then return 0; fi
  (cd tests/web && npm install --no-audit --no-fund --loglevel=error >"${TMPDIR:-/tmp}/hyperslice-npm.log" 2>&1) ||
    echo "setup: npm could not install tests/web's packages (the glTF web test will skip): ${TMPDIR:-/tmp}/hyperslice-npm.log" >&2
}
cd "$(dirname "$0")/.."

# ParaView 5.11's pvpython for the interop test, from Debian's .debs unpacked into
# tests/interop/paraview (ignored by git): installed, paraview would conflict with libvtk9-dev.
# A failure only leaves its column of the test unchecked.
paraview_unpacked() {
  local dir=tests/interop/paraview
  if [ "${1:-}" = "--plates" ] || [ -x "$dir/usr/bin/pvpython" ]; then return 0; fi
  local tmp
  tmp=$(mktemp -d)
  if (cd "$tmp" && apt-get download paraview python3-paraview >"${TMPDIR:-/tmp}/hyperslice-paraview.log" 2>&1); then
    mkdir -p "$dir" && for deb in "$tmp"/*.deb; do dpkg -x "$deb" "$dir"; done
  else
    echo "setup: could not fetch Debian's paraview for the interop test (its ParaView column is skipped): ${TMPDIR:-/tmp}/hyperslice-paraview.log" >&2
  fi
  rm -rf "$tmp"
}

if [ ${#missing[@]} -eq 0 ]; then
  npm_packages "${1:-}"
  paraview_unpacked "${1:-}"
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
# Never remove a package to make room: Debian 12's python3-paraview conflicts with
# libvtk9-dev, and a plain install would remove it without asking.
if ! $sudo apt-get install -y --no-install-recommends --no-remove "${missing[@]}" >"${TMPDIR:-/tmp}/hyperslice-setup.log" 2>&1; then
  conflicts=$(grep -Eo "(Conflicts|Breaks): [^ ]+" "${TMPDIR:-/tmp}/hyperslice-setup.log" | sort -u | tr '\n' ' ' || true)
  echo "setup: apt-get refused to install without removing packages. ${conflicts:+Conflicting: $conflicts}" >&2
  if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
    echo "setup: python3-paraview is installed and conflicts with libvtk9-dev; keep it and build without VTK:" >&2
    echo "setup:   cmake -S . -B build -DHS_WITH_VTK=OFF   (.vtu and .vtk are then refused with one line)" >&2
  fi
  echo "setup: apt-get's log: ${TMPDIR:-/tmp}/hyperslice-setup.log" >&2
  exit 1
fi
npm_packages "${1:-}"
paraview_unpacked "${1:-}"
