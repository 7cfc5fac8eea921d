#!/usr/bin/env bash
# Every outer strategy on bench/scenarios/line64-mixed.toml: 64 sections of 1.5-3 km, a freight
# leader and a faster passenger follower 260 s behind, so the separation binds. One start, one
# core. Writes results/bench/line64.md.
#   usage: scripts/bench-line64.sh [path/to/ttsep]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ttsep="${1:-$root/build/app/ttsep}"
out="$root/results/bench/line64.md"
mkdir -p "$(dirname "$out")"
{
  echo "# Outer strategies on a 64-section line"
  echo
  echo "Regenerate: \`scripts/bench-line64.sh\` (\`bench/scenarios/line64-mixed.toml\`, one start,"
  echo "\`--threads 1 --no-lcm\`, default limits: 2000 evaluations; $(date -u +%Y-%m-%d), 2-core machine)."
  echo
  echo "| strategy | J [J/kg] | evaluations | wall [ms] | KKT residual (rel.) | probe | status |"
  echo "|---|---|---|---|---|---|---|"
  for s in slsqp lbfgs mma cobyla bobyqa sbplx neldermead praxis; do
    "$ttsep" optimize "$root/bench/scenarios/line64-mixed.toml" --no-lcm --threads 1 --json --strategy "$s" | jq -r --arg s "$s" \
      '"| \($s) | \(.total_energy) | \(.evaluations) | \(.wall_seconds * 1000 * 10 | round / 10) | \(.certificate.kkt_residual_rel) | \(if .certificate.probe_ok then "ok" else "FAILED" end) | \(.status) |"'
  done
} > "$out"
cat "$out"
