#!/usr/bin/env bash
# The fuzz target tests/fuzz/fuzz_complex.cpp (loader + validation + slices) under libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer: builds build-fuzz/ with clang, makes a seed
# corpus of small real complexes, and fuzzes for SECONDS (default 60). Findings land in
# build-fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
scripts/setup.sh
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz: installing clang (libFuzzer ships with it)" >&2
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get install -y --no-install-recommends clang >/dev/null
fi
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DHS_FUZZ=ON -DHS_BUILD_TESTS=OFF -DHS_BUILD_BENCH=OFF -DHS_WITH_GRAPHICS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target hs_fuzz_complex hyperslice
corpus=build-fuzz/corpus
mkdir -p "$corpus" build-fuzz/findings
export ASAN_OPTIONS="detect_leaks=0"
for level in 0 1; do build-fuzz/host/hyperslice mesh --model sphere3 --level "$level" -q -o "$corpus/sphere3_$level.hsc" >/dev/null; done
build-fuzz/host/hyperslice mesh --sites 600 -q -o "$corpus/torus3_600.hsc" >/dev/null
build-fuzz/tests/hs_fuzz_complex "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
  -artifact_prefix=build-fuzz/findings/ -print_final_stats=1
