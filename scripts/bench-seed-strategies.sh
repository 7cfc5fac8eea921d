#!/usr/bin/env bash
# Every outer strategy on the seed's example, one start, one core: energy, evaluations, wall
# time, certificate. Writes results/bench/seed-strategies.md.
#   usage: scripts/bench-seed-strategies.sh [path/to/ttsep]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ttsep="${1:-$root/build/app/ttsep}"
out="$root/results/bench/seed-strategies.md"
mkdir -p "$(dirname "$out")"
{
  echo "# Outer strategies on the seed's example"
  echo
  echo "Regenerate: \`scripts/bench-seed-strategies.sh\` (one start, \`--threads 1 --no-lcm\`;"
  echo "wall time includes the certificate's extra evaluations; machine: 2 cores, $(date -u +%Y-%m-%d))."
  echo
  echo "| strategy | J [J/kg] | evaluations | wall [ms] | KKT residual (rel.) | probe | status |"
  echo "|---|---|---|---|---|---|---|"
  for s in cobyla sbplx bobyqa neldermead praxis slsqp mma lbfgs direct-l crs2; do
    "$ttsep" optimize --no-lcm --threads 1 --json --strategy "$s" | jq -r --arg s "$s" \
      '"| \($s) | \(.total_energy) | \(.evaluations) | \(.wall_seconds * 1000 * 10 | round / 10) | \(.certificate.kkt_residual_rel) | \(if .certificate.probe_ok then "ok" else "FAILED" end) | \(.status) |"'
  done
} > "$out"
cat "$out"
