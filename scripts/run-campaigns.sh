#!/usr/bin/env bash
# Regenerates the committed campaign results: results/headway-sweep/, results/mixed-fleet/,
# results/fleet-headway/, results/real-line-journey/ and results/real-line-headway/
# from campaigns/*.toml (all cores, no LCM broadcasting).
#   usage: scripts/run-campaigns.sh [path/to/ttsep]
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ttsep="${1:-$root/build/app/ttsep}"
status=0
for name in headway-sweep mixed-fleet fleet-headway real-line-journey real-line-headway; do
  # Exit code 1 only says that some jobs failed: they are rows of runs.csv with their message.
  "$ttsep" campaign "$root/campaigns/$name.toml" --no-lcm --out "$root/results/$name"
  rc=$?
  [ "$rc" -le 1 ] || status=$rc
done
exit $status
