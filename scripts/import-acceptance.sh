#!/usr/bin/env bash
# The acceptance matrix of issue 14 as scenario files, imported from data/ttobench/: the gradient
# and speed-limit variants of the reference line and three real lines, each with VIRM6, FLIRT
# and KISS (the same train leading and following), signals every 2 km, journey times 1.05, 1.2
# and 1.4 times the fastest run on the line (docs/real-lines.md, "Importing TTOBench"). One file
# per case:
# OUT/<line>-<train>-<factor>.toml.
#   usage: scripts/import-acceptance.sh [path/to/ttsep [OUT_DIR]]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ttsep="${1:-$root/build/app/ttsep}"
out="${2:-$root/build/acceptance-scenarios}"
data="$root/data/ttobench"
mkdir -p "$out"
lines="00_var_gradient_plus_5 00_var_gradient_minus_5 00_var_gradient_plus_10 00_var_gradient_minus_10
       00_var_gradient_minusplus_6 00_var_speed_limit_100 00_var_speed_limit_110 00_var_speed_limit_120
       CH_StGallen_Wil CH_Fribourg_Bern SE_Vasteras_Kolback"
trains="NL_Intercity_VIRM6 CH_Stadler_FLIRT_TPF CH_Stadler_KISS_SBB"
n=0
for line in $lines; do
  for train in $trains; do
    for factor in 1.05 1.2 1.4; do
      "$ttsep" import ttobench --track "$data/tracks/$line.json" --train "$data/trains/$train.json" \
        --block-length 2000 --journey-factor "$factor" --out "$out/$line-$train-$factor.toml" 2>/dev/null >/dev/null
      n=$((n + 1))
    done
  done
done
echo "$n scenarios in $out"
