#!/usr/bin/env bash
# Inner-solver benchmarks (bench/bench_inner.cpp): writes results/bench/inner.json and a table
# in results/bench/inner.md. Ratios are taken within this one run (the machines are noisy).
# With a second binary (a baseline, e.g. main's bench_inner built elsewhere) both run in this
# one session, one after the other, and inner.md compares them case by case.
#   usage: scripts/bench-inner.sh [path/to/bench_inner [path/to/baseline/bench_inner]]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="${1:-$root/build/bench/bench_inner}"
baseline="${2:-}"
dir="$root/results/bench"
mkdir -p "$dir"
load_before="$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
"$bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$dir/inner.json" --benchmark_out_format=json > /dev/null
if [ -n "$baseline" ]; then
  "$baseline" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out="$dir/inner-baseline.json" --benchmark_out_format=json > /dev/null
fi
load_after="$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
{
  echo "# Inner solver benchmarks"
  echo
  echo "Regenerate: \`scripts/bench-inner.sh\` (Google Benchmark, 3 repetitions, medians; $(date -u +%Y-%m-%d), 2-core machine;"
  echo "load average $load_before before, $load_after after: CPU times move with the load, ratios within one run much less)."
  echo
  echo "| benchmark | median CPU time [us] | active windows |"
  echo "|---|---|---|"
  jq -r '.benchmarks[] | select(.aggregate_name == "median") |
    "| \(.run_name) | \(.cpu_time * (if .time_unit == "ms" then 1000 elif .time_unit == "ns" then 0.001 else 1 end) | . * 10 | round / 10) | \(.active // "") |"' "$dir/inner.json"
  echo
  cold=$(jq '[.benchmarks[] | select(.aggregate_name == "median" and .run_name == "BM_SeedTwoTrainEvaluation")][0].cpu_time' "$dir/inner.json")
  warm=$(jq '[.benchmarks[] | select(.aggregate_name == "median" and .run_name == "BM_SeedTwoTrainEvaluationWarm")][0].cpu_time' "$dir/inner.json")
  echo "Seed J1+J2, cold / warm: $(jq -n "$cold / $warm * 10 | round / 10")x (target for one evaluation: 20 us)."
  echo
  echo "Targets of the engine rebuild (issue 13; medians of this run; \"before\" as the issue measured"
  echo "them on this machine before the rebuild):"
  echo
  python3 - "$dir/inner.json" <<'PY'
import json, sys
med = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") == "median":
        scale = {"ms": 1000.0, "ns": 0.001}.get(b["time_unit"], 1.0)
        med[b["run_name"]] = b["cpu_time"] * scale
rows = [("seed J1 + J2, warm", "BM_SeedTwoTrainEvaluationWarm", "13.5-18 us", 5.0),
        ("seed J1 + J2, warm, re-solved in place (resolve)", "BM_SeedTwoTrainEvaluationWarmInPlace", "-", 5.0),
        ("seed J1 + J2, cold", "BM_SeedTwoTrainEvaluation", "88-115 us", None),
        ("4-section single train, cold", "BM_SingleTrainSections/4", "1.7 ms", 100.0),
        ("64-section single train, cold", "BM_SingleTrainSections/64", "2.1 ms", None),
        ("64-section single train, warm", "BM_SingleTrainSectionsWarm/64", "256-519 us", 150.0)]
print("| case | before | now [us] | target [us] | met |")
print("|---|---|---|---|---|")
for label, name, before, target in rows:
    t = med.get(name)
    now = f"{t:.1f}" if t is not None else "-"
    met = "" if target is None or t is None else ("yes" if t <= target else f"no ({t / target:.2f}x)")
    print(f"| {label} | {before} | {now} | {'-' if target is None else f'{target:g}'} | {met} |")
c4, c64 = med.get("BM_SingleTrainSections/4"), med.get("BM_SingleTrainSections/64")
if c4 and c64:
    print()
    print(f"4-section cold / 64-section cold in this run: {c4 / c64:.2f}x.")
PY
  echo
  echo "Growth with the number of sections (same run; target linear: a 4x longer line should"
  echo "cost about 4x, i.e. the same time per section and per active window):"
  echo
  python3 - "$dir/inner.json" <<'PY'
import json, sys
rows = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "median" or "/" not in b["run_name"]:
        continue
    name, n = b["run_name"].split("/")
    scale = {"ms": 1000.0, "ns": 0.001}.get(b["time_unit"], 1.0)
    rows.setdefault(name, []).append((int(n), b["cpu_time"] * scale, b.get("active", 0), b.get("ok", 1)))
print("| benchmark | sections | CPU time [us] | active | us per section | us per active window | x previous |")
print("|---|---|---|---|---|---|---|")
for name, rs in rows.items():
    prev = None
    for n, t, a, ok in sorted(rs):
        ratio = f"{t / prev:.1f}x" if prev else ""
        per_active = f"{t / a:.1f}" if a else ""
        flag = "" if ok else " (not solved)"
        print(f"| {name} | {n}{flag} | {t:.1f} | {a:g} | {t / n:.1f} | {per_active} | {ratio} |")
        prev = t
PY
  if [ -n "$baseline" ]; then
    echo
    echo "Against the baseline \`$baseline\`, run right after this build in the same session"
    echo "(baseline / this build: above 1 is faster now):"
    echo
    python3 - "$dir/inner.json" "$dir/inner-baseline.json" <<'PY'
import json, sys
def medians(path):
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ms": 1000.0, "ns": 0.001}.get(b["time_unit"], 1.0)
            out[b["run_name"]] = b["cpu_time"] * scale
    return out
now, base = medians(sys.argv[1]), medians(sys.argv[2])
print("| benchmark | baseline [us] | this build [us] | baseline / this build |")
print("|---|---|---|---|")
for name, t in now.items():
    if name in base:
        print(f"| {name} | {base[name]:.1f} | {t:.1f} | {base[name] / t:.2f}x |")
PY
  fi
} > "$dir/inner.md"
cat "$dir/inner.md"
