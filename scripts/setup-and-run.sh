#!/usr/bin/env bash
# Fresh Debian 12 machine (as root, or a user with sudo): installs the missing packages, builds
# the Release configuration into build/ and runs the main job, `ttsep optimize` on the embedded
# default scenario (the seed's example), broadcasting progress on LCM's default URL. Extra
# arguments are passed to `ttsep optimize` (e.g. a scenario file, --json, --no-lcm).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

bash scripts/install-deps.sh

cmake_args=(-S . -B build -DCMAKE_BUILD_TYPE=Release)
if [ "${CI:-}" = "true" ]; then cmake_args+=(-DTTSEP_WERROR=ON); fi
cmake "${cmake_args[@]}"
cmake --build build -j"$(nproc)"

exec build/app/ttsep optimize "$@"
