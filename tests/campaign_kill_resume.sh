#!/usr/bin/env bash
# `ttsep campaign` killed with SIGKILL mid-way and resumed gives the same runs.csv (wall-time
# column masked) and summary.json as an uninterrupted run; so do shards joined by `ttsep merge`.
#   usage: campaign_kill_resume.sh TTSEP WORK_DIR
set -euo pipefail
ttsep=$1 work=$2
spec="$(dirname "$0")/campaign_small.toml"
rm -rf "$work" && mkdir -p "$work"
pid=""
cleanup() { [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null || true; }
trap cleanup EXIT

# runs.csv without the wall_s column.
mask() { python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline='')))
w = rows[0].index('wall_s')
for r in rows:
    r[w] = '-'
    print(','.join(r))
PY
}

"$ttsep" campaign "$spec" --no-lcm --threads 2 --out "$work/full" > "$work/full.log"
total=$(($(wc -l < "$work/full/runs.csv") - 1))
[ "$total" -eq 16 ] || { echo "expected 16 rows, got $total"; exit 1; }

"$ttsep" campaign "$spec" --no-lcm --threads 2 --out "$work/killed" > "$work/killed.log" 2>&1 &
pid=$!
for _ in $(seq 600); do
  n=0
  [ -d "$work/killed/jobs" ] && n=$(find "$work/killed/jobs" -name '*.json' | wc -l)
  [ "$n" -ge 4 ] && break
  sleep 0.02
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
pid=""
done_before=$(find "$work/killed/jobs" -name '*.json' | wc -l)
echo "killed after $done_before of $total jobs"
[ "$done_before" -ge 4 ] && [ "$done_before" -lt "$total" ] || { echo "the kill did not land mid-way"; exit 1; }
[ ! -e "$work/killed/runs.csv" ] || { echo "runs.csv exists before the campaign finished"; exit 1; }

"$ttsep" campaign "$spec" --no-lcm --threads 2 --out "$work/killed" --resume > "$work/resume.log"
grep -q "$done_before resumed" "$work/resume.log" || { echo "resume did not skip the $done_before finished jobs"; cat "$work/resume.log"; exit 1; }
diff <(mask "$work/full/runs.csv") <(mask "$work/killed/runs.csv")
cmp "$work/full/summary.json" "$work/killed/summary.json"

# Two shards on "two machines", merged.
"$ttsep" campaign "$spec" --no-lcm --threads 1 --shard 1/2 --out "$work/s1" > /dev/null
"$ttsep" campaign "$spec" --no-lcm --threads 1 --shard 2/2 --out "$work/s2" > /dev/null
"$ttsep" merge "$work/merged" "$work/s2" "$work/s1"
diff <(mask "$work/full/runs.csv") <(mask "$work/merged/runs.csv")
cmp "$work/full/summary.json" "$work/merged/summary.json"
cmp "$work/full/plots/plots.gp" "$work/merged/plots/plots.gp"
echo "kill/resume and merge: identical"
