#!/usr/bin/env bash
# Builds build/ if needed (configuring it first when it does not exist) and runs the whole test
# suite. With CI=true the build treats warnings as errors (-DTTSEP_WERROR=ON).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

extra=()
if [ "${CI:-}" = "true" ]; then extra+=(-DTTSEP_WERROR=ON); fi

if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${extra[@]}"
elif ((${#extra[@]})); then
  cmake -S . -B build "${extra[@]}"
fi
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
