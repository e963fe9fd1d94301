#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (ctest). Seeds are fixed; set HS_TEST_SEED to
# run the seeded tests with another seed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)"
