#!/usr/bin/env bash
# Installs every Debian package hyperslice needs to build, test and run. Idempotent: when all
# are present it only checks (well under a second); otherwise it runs apt-get update first,
# since a fresh machine's package lists may be empty.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libtet1.5-dev                       # TetGen, the library
  pocl-opencl-icd ocl-icd-opencl-dev  # PoCL (OpenCL on the CPU) and the ICD loader
  opencl-headers opencl-clhpp-headers # CL/cl.h and CL/opencl.hpp
  libglm-dev libcli11-dev nlohmann-json3-dev
  libssl-dev                          # SHA-256 (OpenSSL): the complex file's digest, the validated-file cache
  libtomlplusplus-dev libmuparser-dev # model description files: TOML, formulas
  libgtest-dev libbenchmark-dev
  libegl-dev libgl-dev libopengl-dev  # headless OpenGL through EGL (glvnd)
  libegl-mesa0 libglx-mesa0 libgl1-mesa-dri  # Mesa's EGL and GLX, llvmpipe
  libpng-dev
  libcairo2-dev fonts-dejavu-core     # timeline pictures (PNG, SVG) and their text
  libvtk9-dev libgmsh-dev             # VTK (.vtu, .vtk, the contour oracle) and Gmsh (.msh)
  regina-normal-dev                   # Regina: export, isomorphism signatures, homology
  libcgal-dev                         # CGAL: the seams' Delaunay step, and the tests' oracle of them
  libtbb-dev                          # TBB: CGAL's Delaunay step on every thread
  libtinygltf-dev libmeshoptimizer-dev  # sweeps as glTF 2.0, meshopt-compressed
  python3-meshio                      # the tests read every .vtu back with meshio
  python3-jsonschema                  # the tests check every command's JSON against docs/schema.json
  libopenmpi-dev openmpi-bin          # slice under mpirun (OpenMPI)
  zlib1g-dev                          # share: the page's complex, deflated
  emscripten                          # share: the page's slicer, compiled to WebAssembly
  chromium                            # the tests open the page in headless Chromium
  libglfw3-dev libimgui-dev           # the interactive viewer
  ffmpeg                              # render --sweep's MP4 and GIF (optional at run time; tested)
  xvfb xauth                          # its tests run under a virtual X server
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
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
