#!/usr/bin/env bash
# Inner-solver benchmarks (bench/bench_inner.cpp): writes results/bench/inner.json and a table
# in results/bench/inner.md. Ratios are taken within this one run (the machines are noisy).
#   usage: scripts/bench-inner.sh [path/to/bench_inner]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="${1:-$root/build/bench/bench_inner}"
dir="$root/results/bench"
mkdir -p "$dir"
"$bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$dir/inner.json" --benchmark_out_format=json > /dev/null
{
  echo "# Inner solver benchmarks"
  echo
  echo "Regenerate: \`scripts/bench-inner.sh\` (Google Benchmark, 3 repetitions, medians; $(date -u +%Y-%m-%d), 2-core machine)."
  echo
  echo "| benchmark | median CPU time [us] | active windows |"
  echo "|---|---|---|"
  jq -r '.benchmarks[] | select(.aggregate_name == "median") |
    "| \(.run_name) | \(.cpu_time * (if .time_unit == "ms" then 1000 elif .time_unit == "ns" then 0.001 else 1 end) | . * 10 | round / 10) | \(.active // "") |"' "$dir/inner.json"
  echo
  cold=$(jq '[.benchmarks[] | select(.aggregate_name == "median" and .run_name == "BM_SeedTwoTrainEvaluation")][0].cpu_time' "$dir/inner.json")
  warm=$(jq '[.benchmarks[] | select(.aggregate_name == "median" and .run_name == "BM_SeedTwoTrainEvaluationWarm")][0].cpu_time' "$dir/inner.json")
  echo "Seed J1+J2, cold / warm: $(jq -n "$cold / $warm * 10 | round / 10")x (target for one evaluation: 20 us)."
} > "$dir/inner.md"
cat "$dir/inner.md"
