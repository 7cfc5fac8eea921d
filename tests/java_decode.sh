#!/usr/bin/env bash
# Decodes a real `ttsep optimize` run with the generated Java classes, over LCM's TCP hub on
# the loopback (never multicast): the hub is LCM's own lcm.lcm.TCPService.
#   usage: java_decode.sh TTSEP LCM_JAR TYPES_JAR JAVAC JAVA SRC_DIR WORK_DIR
#                         [SCENARIO NAME TRAINS PAIRS N_S]   (default: the seed, a fleet of two)
set -euo pipefail
ttsep=$1 lcm_jar=$2 types_jar=$3 javac=$4 java=$5 src=$6 work=$7
scenario=${8:-} name=${9:-seed-example} trains=${10:-2} pairs=${11:-1} n_s=${12:-6}
rm -rf "$work" && mkdir -p "$work"
"$javac" -nowarn -cp "$lcm_jar:$types_jar" -d "$work" "$src/DecodeRun.java"

hub="" sub=""
cleanup() { for p in $sub $hub; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

# A free loopback port: try a few, the hub dies at once if the port is taken.
port=""
for attempt in 1 2 3 4 5; do
  candidate=$((20000 + (RANDOM % 20000)))
  "$java" -cp "$lcm_jar" lcm.lcm.TCPService "$candidate" > "$work/hub.log" 2>&1 &
  hub=$!
  for _ in $(seq 50); do
    if (exec 3<>"/dev/tcp/127.0.0.1/$candidate") 2>/dev/null; then port=$candidate; break; fi
    kill -0 "$hub" 2>/dev/null || break
    sleep 0.1
  done
  [ -n "$port" ] && break
  kill "$hub" 2>/dev/null || true
done
[ -n "$port" ] || { echo "could not start the LCM TCP hub"; cat "$work/hub.log"; exit 1; }
url="tcpq://127.0.0.1:$port"

"$java" -cp "$lcm_jar:$types_jar:$work" DecodeRun "$url" 60 > "$work/decoded.txt" 2> "$work/decode.err" &
sub=$!
for _ in $(seq 100); do grep -q ready "$work/decoded.txt" 2>/dev/null && break; sleep 0.1; done
sleep 0.5  # the subscription reaches the hub

"$ttsep" optimize ${scenario:+"$scenario"} --lcm-url "$url" --lcm-every 1 --json > "$work/run.json"
wait "$sub" || { echo "decoder failed:"; cat "$work/decode.err"; exit 1; }
sub=""
line=$(grep '^progress=' "$work/decoded.txt")
echo "$line"

field() { sed -n "s/.*$1=\([^ ]*\).*/\1/p" <<< "$line"; }
progress=$(field progress) last_best=$(field last_best) result_total=$(field result_total)
evaluations=$(field evaluations) status=$(field status)
json_evals=$(jq '.evaluations' "$work/run.json")
json_total=$(jq '.total_energy' "$work/run.json")

fail=0
[ "$progress" = "$evaluations" ] || { echo "progress messages $progress != evaluations $evaluations"; fail=1; }
[ "$evaluations" = "$json_evals" ] || { echo "result evaluations $evaluations != JSON $json_evals"; fail=1; }
[ "$status" = "converged" ] || { echo "status $status"; fail=1; }
# Version 2: the scenario's name, its trains and pairs (the seed: a fleet of two, one pair of
# n + 2 = 6 times), exactly one message marked as the run's first, and the per-train energies
# adding up (NaN when infeasible).
for expect in "scenario=$name" "trains=$trains" "pairs=$pairs" "n_s=$n_s" run_starts=1 \
              run_id_ok=true energies_ok=true result_trains_ok=true; do
  [ "$(field "${expect%%=*}")" = "${expect#*=}" ] || { echo "expected $expect"; fail=1; }
done
# The last progress's best and the result are the same double; the JSON prints it too.
jq -n --argjson a "$last_best" --argjson b "$result_total" --argjson c "$json_total" \
  'if ($a == $b) and (($b - $c) | fabs) <= 1e-9 * ($c | fabs) then empty else error("energies differ: \($a) \($b) \($c)") end' \
  || fail=1
exit $fail
