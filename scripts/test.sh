#!/usr/bin/env bash
# The test command (README, .ci/run): install packages, configure with the ci preset, build with
# 2 jobs, run every test except those labelled slow. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_deps.sh
cmake --preset ci
cmake --build --preset ci -j2
ctest --preset ci -j2 -LE slow --output-on-failure
