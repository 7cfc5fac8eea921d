#!/usr/bin/env bash
# The single-train acceptance cases of issue 14 on real lines, exact solver against the reference,
# and the issue's performance targets. Imports every case with `ttsep import ttobench` (the five
# gradient and three speed-limit variants of the 48.5 km reference line, CH_StGallen_Wil,
# CH_Fribourg_Bern, SE_Vasteras_Kolback; VIRM6, FLIRT, KISS; signals every 1.75 km; journey
# factors 1.05, 1.1, 1.2, 1.3, 1.4), runs build/bench/bench_real_lines on the leader of each
# (the train alone, rest to rest) and `ttsep optimize` on two-train scenarios, and writes
# results/bench/real-lines.md with the raw records in results/bench/real-lines.jsonl and
# results/bench/real-lines-optimize.json. About 5 min on the shared 2-core machine.
#   usage: scripts/bench-real-lines.sh [BUILD_DIR [OUT_DIR]]   (RENDER_ONLY=1: only rewrite the .md)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/results/bench}"
ttsep="$build/app/ttsep"
driver="$build/bench/bench_real_lines"
data="$root/data/ttobench"
work="$build/real-lines-bench"
k1=5
k2=10
if [ "${RENDER_ONLY:-0}" != 1 ]; then  # RENDER_ONLY=1: rewrite the .md from the raw records
rm -rf "$work"
mkdir -p "$work" "$out"

lines="00_var_gradient_plus_5 00_var_gradient_minus_5 00_var_gradient_plus_10 00_var_gradient_minus_10
       00_var_gradient_minusplus_6 00_var_speed_limit_100 00_var_speed_limit_110 00_var_speed_limit_120
       CH_StGallen_Wil CH_Fribourg_Bern SE_Vasteras_Kolback"
trains="NL_Intercity_VIRM6 CH_Stadler_FLIRT_TPF CH_Stadler_KISS_SBB"
factors="1.05 1.1 1.2 1.3 1.4"
files=()
for line in $lines; do
  for train in $trains; do
    for factor in $factors; do
      f="$work/$line-$train-$factor.toml"
      if "$ttsep" import ttobench --track "$data/tracks/$line.json" --train "$data/trains/$train.json" \
           --block-length 1750 --journey-factor "$factor" --out "$f" >/dev/null 2>"$f.err"; then
        files+=("$f")
      else
        echo "import failed: $line $train $factor: $(cat "$f.err")" >&2
      fi
    done
  done
done
# The performance target's line: about 30 km, ~100 gradient changes, a dozen limits, 20 signals
# (CH_StGallen_Wil: 29.6 km, 153 gradient rows, 13 limit rows; 20 sections of 1478 m).
for train in $trains; do
  f="$work/perf-CH_StGallen_Wil-$train-1.2.toml"
  "$ttsep" import ttobench --track "$data/tracks/CH_StGallen_Wil.json" --train "$data/trains/$train.json" \
    --block-length 1478 --journey-factor 1.2 --out "$f" >/dev/null
  files+=("$f")
done

start=$(date +%s)
"$driver" --k1 "$k1" --k2 "$k2" --min-time 0.2 "${files[@]}" > "$out/real-lines.jsonl"
driver_s=$(( $(date +%s) - start ))
# A solved case outside the coarse meshes' error bound is checked again at K = 80 and 160 (the
# reference can converge slowly at coarse meshes; the fine pair decides).
python3 - "$out/real-lines.jsonl" > "$work/fine.txt" <<'EOF'
import json, sys
for l in open(sys.argv[1]):
    r = json.loads(l)
    rr = r.get("reference") or []
    if r["exact"]["status"] == "optimal" and len(rr) == 2 and all(x["status"] == "optimal" for x in rr):
        gap, mesh = rr[1]["energy"] - r["exact"]["energy"], rr[0]["energy"] - rr[1]["energy"]
        if not (0 <= gap <= mesh):
            print(r["file"])
EOF
: > "$out/real-lines-fine.jsonl"
if [ -s "$work/fine.txt" ]; then
  "$driver" --k1 80 --k2 160 --min-time 0 $(cat "$work/fine.txt") > "$out/real-lines-fine.jsonl"
fi

# Two-train optimize (search plus certificate): the reference line +5 per mille (solved alone)
# and CH_StGallen_Wil (refused alone), each VIRM6 at 1.2 with the import's default headway, and
# on +5 per mille a follower that catches up (1.1 x its fastest run, 360 s behind a leader at
# 1.3 x): there the windows bind.
"$ttsep" import ttobench --track "$data/tracks/00_var_gradient_plus_5.json" --train "$data/trains/NL_Intercity_VIRM6.json" \
  --block-length 1750 --journey-factor 1.3 --follower-journey-factor 1.1 --follower-depart 360 \
  --out "$work/binding-00_var_gradient_plus_5-NL_Intercity_VIRM6-1.3-1.1.toml" >/dev/null
: > "$out/real-lines-optimize.json"
for case in "00_var_gradient_plus_5-NL_Intercity_VIRM6-1.2" "CH_StGallen_Wil-NL_Intercity_VIRM6-1.2" \
            "binding-00_var_gradient_plus_5-NL_Intercity_VIRM6-1.3-1.1"; do
  t0=$(date +%s.%N)
  set +e
  "$ttsep" optimize "$work/$case.toml" --json --no-lcm --quiet --threads 1 > "$work/$case.opt.json" 2> "$work/$case.opt.err"
  rc=$?
  set -e
  t1=$(date +%s.%N)
  python3 - "$case" "$rc" "$t0" "$t1" "$work/$case.opt.json" "$work/$case.opt.err" >> "$out/real-lines-optimize.json" <<'EOF'
import json, sys
case, rc, t0, t1, jf, ef = sys.argv[1:]
try:
    j = json.load(open(jf))
except Exception:
    j = {}
err = open(ef).read().strip()
print(json.dumps({"case": case, "exit": int(rc), "process_wall_s": float(t1) - float(t0),
                  "status": j.get("status"), "total_energy": j.get("total_energy"),
                  "wall_seconds": j.get("wall_seconds"), "evaluations": j.get("evaluations"),
                  "message": j.get("message") or err.splitlines()[-1] if (j.get("message") or err) else ""}))
EOF
done

else
  driver_s=$(grep -o 'the driver took [0-9]* s' "$out/real-lines.md" | grep -o '[0-9]*' || echo "?")
fi

python3 - "$out/real-lines.jsonl" "$out/real-lines-optimize.json" "$k1" "$k2" "$driver_s" "$(date -u +%Y-%m-%d)" \
  "$out/real-lines-fine.jsonl" > "$out/real-lines.md" <<'EOF'
import json, os, re, statistics, sys
from collections import Counter
jsonl, optf, k1, k2, driver_s, day, finef = sys.argv[1:]
recs = [json.loads(l) for l in open(jsonl)]
fine = {}
if os.path.exists(finef):
    for l in open(finef):
        r = json.loads(l)
        fine[r["file"]] = r
opts = [json.loads(l) for l in open(optf)]
perf = [r for r in recs if r["file"].split("/")[-1].startswith("perf-")]
cases = [r for r in recs if r not in perf]

def ref(r, i):
    rr = r.get("reference") or []
    return rr[i] if len(rr) > i and rr[i]["status"] == "optimal" else None

def cls(msg):
    m = re.sub(r"-?\d+(\.\d+)?(e-?\d+)?", "#", msg)
    m = re.split(r"[;(]", m)[0]
    return m.strip().rstrip(":")

def f(x, d=3):
    return "–" if x is None else f"{x:.{d}f}"

print("# Real lines: the exact solver against the reference (issue 14)\n")
print(f"Regenerate: `scripts/bench-real-lines.sh` ({day}; machine: 2 cores shared with other jobs, "
      f"so times are noisy; the driver took {driver_s} s). Raw records: `real-lines.jsonl` (one per case, "
      "from `build/bench/bench_real_lines`) and `real-lines-optimize.json`.\n")
print("Cases: `ttsep import ttobench` of the five gradient and three speed-limit variants of TTOBench's "
      "48.5 km reference line, CH_StGallen_Wil, CH_Fribourg_Bern and SE_Vasteras_Kolback, with VIRM6, "
      "FLIRT and KISS, signals every 1.75 km (`--block-length 1750`), journey factors 1.05, 1.1, 1.2, "
      "1.3, 1.4 of the fastest run: the leader alone from rest to rest (no windows). "
      f"The exact solver (`SingleTrainSolver`) is timed as the fastest of repeated solves (≥ 200 ms in all); "
      f"the reference (one train, exact Hessian, mesh-sequenced) at K = {k1} and {k2} intervals per km. "
      f"Mesh error bound: the reference converges from above at about second order "
      "(reference-convergence.md), so its error at K2 = 2 K1 is below J(K1) − J(K2) (about a third of it); "
      "the acceptance test is 0 ≤ J_ref(K2) − J_exact ≤ J_ref(K1) − J_ref(K2).\n")

solved = [r for r in cases if r["exact"]["status"] == "optimal"]
refused = [r for r in cases if r["exact"]["status"] == "invalid_input"]
other = [r for r in cases if r["exact"]["status"] not in ("optimal", "invalid_input")]
print(f"**{len(cases)} cases: {len(solved)} solved exactly, {len(refused)} refused (`invalid_input`), "
      f"{len(other)} other.**\n")

ok = bad = 0
nfine = []
ratios = []
rows = []
for r in solved:
    a, b = ref(r, 0), ref(r, 1)
    e = r["exact"]["energy"]
    if not (a and b):
        rows.append((r, None, None, None, "reference not optimal")); bad += 1; continue
    gap = b["energy"] - e
    mesh = a["energy"] - b["energy"]
    passed = gap >= 0 and gap <= mesh
    verdict = "yes" if passed else "**no**"
    fr = fine.get(r["file"])
    if not passed and fr and all(x["status"] == "optimal" for x in fr.get("reference") or []):
        fa, fb = fr["reference"]
        fgap, fmesh = fb["energy"] - e, fa["energy"] - fb["energy"]
        passed = 0 <= fgap <= fmesh
        verdict = (f"yes at K = 80, 160 ({fa['energy']:.6f}, {fb['energy']:.6f}: "
                   f"J_ref − J = {fgap:.6f} ≤ {fmesh:.6f})" if passed else "**no** (also at K = 80, 160)")
        nfine.append(r)
    ok += passed; bad += not passed
    ratio = b["wall_s"] / r["exact"]["solve_s"]
    ratios.append(ratio)
    rows.append((r, gap, mesh, ratio, verdict))
print(f"Acceptance (at or below the reference, within its mesh error): **{ok} of {len(solved)} solved cases pass**"
      + (f", {bad} fail" if bad else "")
      + (f" ({len(nfine)} outside the K = {k1}, {k2} bound, checked again at K = 80 and 160, where the "
         "reference's coarse meshes converge slowly: `real-lines-fine.jsonl`)" if nfine else "") + ".")
if ratios:
    print(f"Speed ratio (reference wall at K = {k2} / exact solve): median {statistics.median(ratios):.0f}×, "
          f"min {min(ratios):.0f}×, max {max(ratios):.0f}×; "
          f"{sum(x >= 100 for x in ratios)} of {len(ratios)} cases ≥ 100× (the reference's median wall time at "
          f"K = {k2} in this run: {statistics.median([ref(r, 1)['wall_s'] for r in solved if ref(r, 1)]):.2f} s; "
          "it moves by about 2× with the shared machine's load, and the ratio with it).\n")

print("## Solved cases\n")
print(f"| line | train | factor | journey [s] | J exact [J/kg] | kWh | exact solve [ms] | J_ref K={k1} | J_ref K={k2} | J_ref(K2) − J | J_ref(K1) − J_ref(K2) | ref wall K={k2} [s] | ratio | pass |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r, gap, mesh, ratio, passed in rows:
    name = r["file"].split("/")[-1][:-5]
    line, train, factor = name.rsplit("-", 2)
    a, b = ref(r, 0), ref(r, 1)
    print(f"| {line} | {train} | {factor} | {r['journey_s']:.1f} | {r['exact']['energy']:.6f} | "
          f"{f(r['exact']['energy_kwh'], 2)} | {r['exact']['solve_s']*1e3:.2f} | {f(a and a['energy'], 6)} | "
          f"{f(b and b['energy'], 6)} | {f(gap, 6)} | {f(mesh, 6)} | {f(b and b['wall_s'], 2)} | "
          f"{f(ratio, 0)} | {passed} |")

print("\n## Refused cases (the exact solver's `invalid_input`, by message class)\n")
print("Every refused case names its field and position; the reference solves it (column 'ref optimal').\n")
counts = Counter(cls(r["exact"]["message"]) for r in refused)
print("| count | message class | ref optimal (K2) |\n|---|---|---|")
for c, n in counts.most_common():
    nref = sum(1 for r in refused if cls(r["exact"]["message"]) == c and ref(r, 1))
    print(f"| {n} | `{c}` | {nref} |")
print("\n| line | train | factor | message |\n|---|---|---|---|")
for r in refused + other:
    name = r["file"].split("/")[-1][:-5]
    line, train, factor = name.rsplit("-", 2)
    print(f"| {line} | {train} | {factor} | {r['exact']['status']}: {r['exact']['message'][:160]} |")

print("\n## Performance targets (issue 14)\n")
print("| target | case | measured | met |\n|---|---|---|---|")
for r in perf:
    name = r["file"].split("/")[-1][5:-5]
    e = r["exact"]
    b = ref(r, 1)
    met = "yes" if e["status"] == "optimal" and e["solve_s"] <= 5e-3 else "no"
    why = "" if e["status"] == "optimal" else f" — refused: {cls(e['message'])}"
    print(f"| single-train solve ≤ 5 ms (~30 km, ~100 gradient changes, a dozen limits, 20 signals) | {name} "
          f"({r['length_m']/1000:.1f} km, {r['gradient_rows']} gradient rows, {r['speed_limit_rows']} limit rows, "
          f"{r['sections']} sections) | {e['status']}, {e['solve_s']*1e3:.2f} ms; reference K={k2}: "
          f"{f(b and b['wall_s'], 2)} s | {met}{why} |")
if solved:
    fast = [r["exact"]["solve_s"] for r in solved]
    print(f"| single-train solve ≤ 5 ms (the solved cases above) | {len(solved)} cases | "
          f"median {statistics.median(fast)*1e3:.2f} ms, max {max(fast)*1e3:.2f} ms | "
          f"{'yes' if max(fast) <= 5e-3 else 'no'} ({sum(x <= 5e-3 for x in fast)} of {len(fast)} ≤ 5 ms) |")
for o in opts:
    met = "yes" if o["exit"] == 0 and o["process_wall_s"] <= 1.0 else "no"
    if met == "yes" and o["evaluations"] == 1:
        met = "yes, trivially: the separation does not bind (one evaluation)"
    elif o["status"] == "invalid_input":
        met = "no — refused (not yet solved exactly)"
    print(f"| two-train optimize ≤ 1 s (search + certificate) | {o['case']} | exit {o['exit']}, "
          f"{o['status']}, {f(o['process_wall_s'], 2)} s (process), {o['evaluations']} evaluations; "
          f"{(o['message'] or '')[:200]} | {met} |")
fast = [r["exact"]["solve_s"] for r in solved] or [0.0]
refw = [ref(r, 1)["wall_s"] for r in solved if ref(r, 1)] or [0.0]
slow = sorted(((r["exact"]["solve_s"], os.path.basename(r["file"])[:-5]) for r in solved), reverse=True)[:4]
print("\nWhy: on the 30 km target line (CH_StGallen_Wil) the exact solver solves one acceptance case "
      "(FLIRT 1.4) and none of the three target cases: its steep downhills, a coast braked into a limit "
      "drop on one and the braking hold at a limit are solved shapes now, but these runs also begin "
      "with a short power and a coast with no hold before the descent, hold 105 km/h by braking and "
      "brake from it to the lower limit, enter a zone below the hold speed from an interruption's coast, "
      "or need the hold at V to resume before the 90 km/h zone (1.05, 1.1), which are not yet solved "
      "shapes (VIRM6 1.2: the certificate refuses the run the catalogue builds, eta outside [-1, 0] on "
      "a coast arc, `not_converged`). A refusal there costs up to a few hundred ms: a run too slow for "
      "the journey that exceeds a limit over a downhill steep at it no longer refuses at once (the "
      "answer's run may keep it by a braking hold). The graded path (inner/graded_journey.*): "
      f"median {statistics.median(fast)*1e3:.2f} ms, {min(fast)*1e3:.2f}–{max(fast)*1e3:.0f} ms between "
      "the solved cases; the slowest "
      + ", ".join(f"{n} ({t*1e3:.0f} ms)" for t, n in slow)
      + " (the CH lines' solved cases re-walk a coast of 10–17 km at every trial of the hold speed and "
      f"of its start), while the reference at K = 10 takes {min(refw):.2f}–{max(refw):.2f} s, so the "
      "ratio is below 100× wherever the exact solve takes more than a ms or two. Binding windows on "
      "graded track are solved where every block between pins has a hold (inner/graded_journey.cpp); "
      "a pin too close to the end for a hold after it is refused (`invalid_input`, exit 1).\n")
print("| target | case | measured | met |\n|---|---|---|---|")
if ratios:
    print(f"| ≥ 100× faster than the reference at no higher energy | the {len(ratios)} solved cases | "
          f"median {statistics.median(ratios):.0f}×, min {min(ratios):.0f}× | "
          f"{'yes' if min(ratios) >= 100 else 'no'} ({sum(x >= 100 for x in ratios)} of {len(ratios)}) |")
EOF
cat "$out/real-lines.md" | head -20
