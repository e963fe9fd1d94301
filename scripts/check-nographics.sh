#!/usr/bin/env bash
# Builds the smallest hyperslice (-DHS_WITH_GRAPHICS=OFF -DHS_WITH_VTK=OFF -DHS_WITH_GMSH=OFF
# -DHS_WITH_REGINA=OFF -DHS_WITH_WEB=OFF) into build-nographics/ and checks that it meshes, slices and tells the
# timeline, that its graphics commands, the VTK and Gmsh formats and the Regina export say in
# one line that they are not in this build, and that the binary links no EGL, OpenGL, GLFW,
# libpng, Cairo, VTK, Gmsh or Regina library.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-nographics -DCMAKE_BUILD_TYPE=Release -DHS_WITH_GRAPHICS=OFF -DHS_WITH_VTK=OFF \
  -DHS_WITH_GMSH=OFF -DHS_WITH_REGINA=OFF -DHS_WITH_WEB=OFF -DHS_BUILD_TESTS=OFF \
  -DHS_BUILD_BENCH=OFF >/dev/null
cmake --build build-nographics -j"$(nproc)" --target hyperslice >/dev/null
bin=build-nographics/host/hyperslice
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build-nographics/pocl-cache}"
"$bin" mesh --model sphere3 --level 2 -q -o "$tmp/s.hsc" >/dev/null
"$bin" slice "$tmp/s.hsc" --offset 0.3 --json | grep -q '"watertight":true'
if "$bin" render "$tmp/s.hsc" -o "$tmp/x.png" 2>"$tmp/err"; then
  echo "check-nographics: render succeeded in a build without graphics" >&2
  exit 1
fi
grep -q "this build has no graphics" "$tmp/err"
"$bin" timeline "$tmp/s.hsc" --json | grep -q '"holds":true'
if "$bin" timeline "$tmp/s.hsc" -o "$tmp/t.png" 2>"$tmp/err"; then
  echo "check-nographics: a timeline picture was drawn in a build without graphics" >&2
  exit 1
fi
grep -q "this build has no graphics" "$tmp/err"
if "$bin" export "$tmp/s.hsc" 2>"$tmp/err"; then
  echo "check-nographics: export succeeded in a build without Regina" >&2
  exit 1
fi
grep -q "this build has no Regina" "$tmp/err"
if "$bin" share "$tmp/s.hsc" -o "$tmp/s.html" 2>"$tmp/err"; then
  echo "check-nographics: share succeeded in a build without the page's slicer" >&2
  exit 1
fi
grep -q "this build has no page slicer" "$tmp/err"
[ "$(wc -l <"$tmp/err")" -eq 1 ] && [ ! -e "$tmp/s.html" ]
for ext in vtu msh; do
  : >"$tmp/m.$ext"
  if "$bin" import "$tmp/m.$ext" --field F -q -o "$tmp/m.hsc" 2>"$tmp/err"; then
    echo "check-nographics: import of .$ext succeeded in a build without its library" >&2
    exit 1
  fi
  grep -Eq "built without (VTK|Gmsh): rebuild with -DHS_WITH_(VTK|GMSH)=ON" "$tmp/err"
  [ "$(wc -l <"$tmp/err")" -eq 1 ]  # one line
done
if ldd "$bin" | grep -Eiq 'libEGL|libGL|libOpenGL|glfw|libpng|libcairo|libvtk|libgmsh|libregina'; then
  echo "check-nographics: the binary links a graphics, VTK, Gmsh or Regina library:" >&2
  ldd "$bin" | grep -Ei 'libEGL|libGL|libOpenGL|glfw|libpng|libcairo|libvtk|libgmsh|libregina' >&2
  exit 1
fi
echo "check-nographics: the build without graphics, VTK, Gmsh, Regina and the page's slicer meshes, slices and tells the timeline, refuses the rest in one line, and links none of their libraries"
