#!/usr/bin/env bash
# Builds the whole tree with AddressSanitizer and UndefinedBehaviorSanitizer into build-asan/
# and runs the test suite there. The sequential path calls the same per-processor functions
# as the kernels (kernels/common/), so the sanitizers check the kernels' logic on the host;
# the OpenCL path runs in PoCL, uninstrumented, and is checked by parity. Leak checking is
# off: the OpenCL and Mesa drivers keep their allocations to process exit.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHS_WITH_VTK=ON -DHS_WITH_GMSH=ON -DHS_WITH_REGINA=ON -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd build-asan
ctest --output-on-failure -j"$(nproc)" "$@"
