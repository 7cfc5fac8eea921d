#!/usr/bin/env bash
# Campaign throughput with 1 and 2 worker threads, measured in the same invocation on
# bench/campaigns/throughput.toml. Also checks that both runs give the same runs.csv (wall-time
# column masked). Writes results/bench/campaign-throughput.md.
#   usage: scripts/bench-campaign.sh [path/to/ttsep]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ttsep="${1:-$root/build/app/ttsep}"
spec="$root/bench/campaigns/throughput.toml"
out="$root/results/bench/campaign-throughput.md"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$out")"

mask() { python3 -c '
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
w = rows[0].index("wall_s")
for r in rows: r[w] = "-"; print(",".join(r))' "$1"; }

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
declare -A secs cpu jobsecs outsecs
# Alternating 1, 2, 1, 2 threads; each keeps its faster run (the first run also warms the
# file cache, the binary and gnuplot, which would otherwise count against 1 thread).
for rep in 1 2; do
  for t in 1 2; do
    /usr/bin/time -f "%e %U %S" -o "$work/t$t.time" "$ttsep" campaign "$spec" --no-lcm --threads "$t" --out "$work/t$t" > "$work/t$t.log"
    read -r e u s < "$work/t$t.time"
    if [ -z "${secs[$t]:-}" ] || python3 -c "import sys; sys.exit(0 if $e < ${secs[$t]} else 1)"; then
      secs[$t]=$e
      cpu[$t]=$(python3 -c "print(f'{$u + $s:.2f}')")
      jobsecs[$t]=$(sed -n 's/.*(jobs \([0-9.]*\) s, outputs \([0-9.]*\) s).*/\1/p' "$work/t$t.log")
      outsecs[$t]=$(sed -n 's/.*(jobs \([0-9.]*\) s, outputs \([0-9.]*\) s).*/\2/p' "$work/t$t.log")
    fi
  done
done
jobs=$(($(wc -l < "$work/t1/runs.csv") - 1))
same=$(cmp -s <(mask "$work/t1/runs.csv") <(mask "$work/t2/runs.csv") && echo "identical" || echo "DIFFERENT")
job_s=$(python3 -c "
import csv
rows = list(csv.DictReader(open('$work/t1/runs.csv')))
w = sorted(float(r['wall_s']) for r in rows)
print(f'{sum(w):.3f} {w[0]*1000:.1f} {w[len(w)//2]*1000:.1f} {w[-1]*1000:.1f}')")
read -r sum_s min_ms med_ms max_ms <<< "$job_s"
{
  echo "# Campaign throughput"
  echo
  echo "Regenerate: \`scripts/bench-campaign.sh\` (\`bench/campaigns/throughput.toml\`: $jobs jobs, 16 starts each,"
  echo "\`ttsep campaign --threads 1\` and \`--threads 2\`, alternating, twice each, the faster run of each; wall time of the whole command including the"
  echo "outputs and plots; $(date -u +%Y-%m-%d), $(nproc)-core machine shared with other work)."
  echo
  echo "| threads | command wall [s] | jobs/s (command) | job phase [s] | jobs/s (job phase) | outputs + plots [s] | CPU user+sys [s] |"
  echo "|---|---|---|---|---|---|---|"
  for t in 1 2; do
    echo "| $t | ${secs[$t]} | $(python3 -c "print(f'{$jobs / ${secs[$t]}:.2f}')") | ${jobsecs[$t]} | $(python3 -c "print(f'{$jobs / ${jobsecs[$t]}:.2f}')") | ${outsecs[$t]} | ${cpu[$t]} |"
  done
  echo
  echo "Speed-up 2 vs 1 thread: $(python3 -c "print(f'{${secs[1]} / ${secs[2]}:.2f}')")x for the whole command, $(python3 -c "print(f'{${jobsecs[1]} / ${jobsecs[2]}:.2f}')")x for the job phase (target >= 1.8x)."
  echo "Cores ttsep got on average (CPU user+sys / command wall): $(python3 -c "print(f'{${cpu[1]} / ${secs[1]}:.2f}')") with 1 thread, $(python3 -c "print(f'{${cpu[2]} / ${secs[2]}:.2f}')") with 2;"
  echo "equal CPU totals mean the threads add no work (no contention); a speed-up below 1.8x with"
  echo "fewer than ~1.9 cores obtained is the machine's load, not the campaign runner."
  echo "Load average before: $load_before; when done (other work on the machine): $(cut -d' ' -f1-3 /proc/loadavg)."
  echo "runs.csv of both runs (wall_s masked): $same."
  echo "Job wall times with 1 thread: sum $sum_s s, min $min_ms ms, median $med_ms ms, max $max_ms ms."
} > "$out"
cat "$out"
