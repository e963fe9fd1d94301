#!/usr/bin/env bash
# The fuzz targets under libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer: builds
# build-fuzz/ with clang, makes a seed corpus of small real inputs, and fuzzes each TARGET for
# SECONDS (default 60):
#   complex       tests/fuzz/fuzz_complex.cpp      the .hsc loader, validation, slices
#   description   tests/fuzz/fuzz_description.cpp  model description files (TOML, formulas)
#   import        tests/fuzz/fuzz_import.cpp       .vtu, .vtk (VTK) and .msh (Gmsh) meshes
#   scripts/fuzz.sh [SECONDS] [TARGET...]          (no TARGET: all three, one after another)
# Findings land in build-fuzz/findings/TARGET/; kept ones go to tests/fuzz/regressions/ (the
# suite runs them: tests/test_hostile.cpp, tests/test_untrusted_inputs.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(complex description import)
scripts/setup.sh
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz: installing clang (libFuzzer ships with it)" >&2
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get install -y --no-install-recommends clang >/dev/null
fi
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DHS_FUZZ=ON -DHS_BUILD_TESTS=OFF -DHS_BUILD_BENCH=OFF -DHS_WITH_GRAPHICS=OFF \
  -DHS_WITH_VTK=ON -DHS_WITH_GMSH=ON >/dev/null
build=()
for t in "${targets[@]}"; do build+=(--target "hs_fuzz_$t"); done
cmake --build build-fuzz -j"$(nproc)" "${build[@]}" --target hyperslice
export ASAN_OPTIONS="detect_leaks=0"
H=build-fuzz/host/hyperslice
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus" "build-fuzz/findings/$t"
  case "$t" in
    complex)
      for level in 0 1; do $H mesh --model sphere3 --level "$level" -q -o "$corpus/sphere3_$level.hsc" >/dev/null; done
      $H mesh --sites 600 -q -o "$corpus/torus3_600.hsc" >/dev/null ;;
    description)
      cp mesh/models/*.toml "$corpus/" ;;
    import)
      # First byte: 0 .vtu, 1 .vtk, 2 .msh (fuzz_import.cpp).
      $H gmsh-part --size 0.6 -o build-fuzz/part.msh >/dev/null
      $H import build-fuzz/part.msh --field temperature -q -o build-fuzz/part.hsc --vtu build-fuzz/part.vtu >/dev/null
      { printf '\x02'; cat build-fuzz/part.msh; } >"$corpus/part.msh.bin"
      { printf '\x00'; cat build-fuzz/part.vtu; } >"$corpus/part.vtu.bin"
      { printf '\x01'; printf '# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nPOINT_DATA 4\nSCALARS T double 1\nLOOKUP_TABLE default\n1\n2\n3\n4\n'; } >"$corpus/tet.vtk.bin" ;;
    *) echo "fuzz: unknown target '$t' (complex, description, import)" >&2; exit 2 ;;
  esac
  "build-fuzz/tests/hs_fuzz_$t" "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
    -artifact_prefix="build-fuzz/findings/$t/" -print_final_stats=1
done
