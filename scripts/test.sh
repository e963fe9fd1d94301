#!/usr/bin/env bash
# Sets up, builds, checks the build without graphics (scripts/check-nographics.sh), then runs
# the whole test suite (ctest). Seeds are fixed; set HS_TEST_SEED to run the seeded
# tests with another seed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
scripts/check-nographics.sh
cd build
ctest --output-on-failure -j"$(nproc)"
