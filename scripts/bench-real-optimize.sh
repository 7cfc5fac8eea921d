#!/usr/bin/env bash
# Issue 14's two-train performance targets on real lines: `ttsep optimize` (search plus
# certificate) against the reference's joint transcription of both trains with the separation
# (`ttsep reference`, K = 20 and 40 intervals per km). Writes results/bench/real-lines-optimize.md
# and the raw records results/bench/real-lines-optimize-runs.jsonl.
# Cases (imported with `ttsep import ttobench` from data/ttobench/ into BUILD_DIR/real-optimize-bench/):
#  - TTOBench's reference line +5 per mille (48.5 km, 3 gradient rows, 140 km/h), the scenario of
#    campaigns/real-line-headway.toml (VIRM6 leading at 1.2, FLIRT following at 1.25, signals every
#    2 km but one 6 km block), the follower's departure 108, 120, 150, 180 s (the separation
#    binds) and 240 s (it does not); the VIRM6 following itself 120 s behind (binds); and the same
#    layout and headway (120 s) on the -5, +10, -10, -6/+6 per mille and 120 km/h variants, the FLIRT
#    (and on -5 and +10 the KISS) following.
#  - The target's line (about 30 km, about 100 gradient changes, a dozen limits, 20 signals):
#    CH_StGallen_Wil (29.6 km, 153 gradient rows, 13 limit rows) and CH_Fribourg_Bern (31.2 km, 116,
#    17), 20 sections, FLIRT leading and following at 1.3 x its fastest run, the import's headway.
#  - A stand-in of that shape the exact solver solves: CH_StGallen_Wil with its gradients halved
#    (the only change; its limits and positions kept), the same trains, 20 sections (the
#    separation does not bind) and with one 2956 m block and the follower 120 s behind (it binds).
# Every optimize runs REPEAT times (default 5) one after another with --threads 1; the fastest and
# the median process wall times are reported (the machine is shared: the fastest is the least
# disturbed). About 6 min on the shared 2-core machine.
#   usage: scripts/bench-real-optimize.sh [BUILD_DIR [OUT_DIR]]   (RENDER_ONLY=1: only rewrite the .md)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/results/bench}"
ttsep="$build/app/ttsep"
work="$build/real-optimize-bench"
data="$root/data/ttobench"
mkdir -p "$out"

python3 - "$ttsep" "$data" "$work" "$out" "${REPEAT:-5}" "${RENDER_ONLY:-0}" "$(date -u +%Y-%m-%d)" <<'EOF'
import json, os, statistics, subprocess, sys, time
ttsep, data, work, out, repeat, render_only, day = sys.argv[1:]
repeat = int(repeat)
runs_path = os.path.join(out, "real-lines-optimize-runs.jsonl")
K1, K2 = 20.0, 40.0
STRATEGIES = ("cobyla", "slsqp")

plus5 = "2000,4000,6000,8000,10000,12000,14000,16000,18000,20000,22000,24000,30000,32000,34000,36000,38000,40000,42000,44000,46000,48000"
# CH_StGallen_Wil in 20 equal sections, the 10th signal left out: one 2956 m block at 13.3-16.3 km.
stgallen_len = 29556.1
block = ",".join(f"{stgallen_len * i / 20:.1f}" for i in range(1, 20) if i != 10)

def cases():
    t = lambda name: f"{data}/trains/{name}.json"
    virm, flirt = t("NL_Intercity_VIRM6"), t("CH_Stadler_FLIRT_TPF")
    p5 = f"{data}/tracks/00_var_gradient_plus_5.json"
    half = f"{work}/CH_StGallen_Wil-gradients-halved.json"
    for d in (108, 120, 150, 180, 240):
        yield (f"plus5-virm6-flirt-{d}", "+5 per mille, VIRM6 then FLIRT", p5,
               ["--train", virm, "--follower-train", flirt, "--signals", plus5, "--journey-factor", "1.2",
                "--follower-journey-factor", "1.25", "--follower-depart", str(d)])
    yield ("plus5-virm6-virm6-120", "+5 per mille, VIRM6 then VIRM6", p5,
           ["--train", virm, "--signals", plus5, "--journey-factor", "1.2", "--follower-depart", "120"])
    # The same layout on the other variants of the reference line, the FLIRT or the KISS following.
    kiss = t("CH_Stadler_KISS_SBB")
    for line, label, followers in (("00_var_gradient_minus_5", "-5 per mille", ("flirt", "kiss")),
                                   ("00_var_gradient_plus_10", "+10 per mille", ("flirt", "kiss")),
                                   ("00_var_gradient_minus_10", "-10 per mille", ("flirt",)),
                                   ("00_var_gradient_minusplus_6", "-6/+6 per mille", ("flirt",)),
                                   ("00_var_speed_limit_120", "120 km/h zone", ("flirt",))):
        for fol in followers:
            yield (f"{line[7:]}-virm6-{fol}-120", f"{label}, VIRM6 then {fol.upper()}", f"{data}/tracks/{line}.json",
                   ["--train", virm, "--follower-train", flirt if fol == "flirt" else kiss, "--signals", plus5,
                    "--journey-factor", "1.2", "--follower-journey-factor", "1.25", "--follower-depart", "120"])
    for line, bl in (("CH_StGallen_Wil", 1478), ("CH_Fribourg_Bern", 1563)):
        yield (f"{line}-flirt-1.3", f"{line}, FLIRT twice", f"{data}/tracks/{line}.json",
               ["--train", flirt, "--block-length", str(bl), "--journey-factor", "1.3"])
    yield ("stgallen-halved-flirt-1.3", "CH_StGallen_Wil gradients halved, FLIRT twice", half,
           ["--train", flirt, "--block-length", "1478", "--journey-factor", "1.3"])
    yield ("stgallen-halved-flirt-1.3-block-120", "the same, one 2956 m block, 120 s headway", half,
           ["--train", flirt, "--signals", block, "--journey-factor", "1.3", "--follower-depart", "120"])

def run(cmd):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, time.perf_counter() - t0, p.stdout, p.stderr

def last_line(s):
    lines = [l for l in s.strip().splitlines() if l.strip()]
    return lines[-1] if lines else ""

if render_only != "1":
    os.makedirs(work, exist_ok=True)
    src = json.load(open(f"{data}/tracks/CH_StGallen_Wil.json"))
    src["gradients"]["values"] = [[x, g / 2.0] for x, g in src["gradients"]["values"]]
    src["metadata"]["id"] = "CH_StGallen_Wil-gradients-halved"
    json.dump(src, open(f"{work}/CH_StGallen_Wil-gradients-halved.json", "w"))
    records = []
    load_before = os.getloadavg()[0]
    for name, what, track, args in cases():
        toml = f"{work}/{name}.toml"
        rc, _, _, err = run([ttsep, "import", "ttobench", "--track", track, *args, "--out", toml])
        if rc != 0:
            sys.exit(f"import failed: {name}: {err}")
        sc = open(toml).read()
        base = {"case": name, "what": what,
                "gradient_rows": sc.split("gradient = [")[1].split("]   #")[0].count("["),
                "speed_limit_rows": sc.split("speed_limit = [")[1].split("]   #")[0].count("["),
                "sections": sc.split("signals = [")[1].split("]")[0].count(",")}
        reference = []
        for k in (K1, K2):
            rc, wall, so, se = run([ttsep, "reference", toml, "--json", "--points-per-km", str(k)])
            try:
                r = json.loads(so)
            except ValueError:
                r = {}
            reference.append({"k": k, "exit": rc, "status": r.get("status"), "energy": r.get("total_energy"),
                              "wall_s": r.get("wall_s"), "process_wall_s": wall,
                              "message": r.get("message") or last_line(se)})
        for strategy in STRATEGIES:
            rec = dict(base, strategy=strategy, reference=reference, load_before=load_before)
            walls, j = [], {}
            for _ in range(repeat):
                rc, wall, so, se = run([ttsep, "optimize", toml, "--json", "--no-lcm", "--quiet", "--threads", "1",
                                        "--strategy", strategy])
                walls.append(wall)
                try:
                    j = json.loads(so)
                except ValueError:
                    j = {}
                rec["exit"] = rc
                rec.setdefault("json_wall_s", []).append(j.get("wall_seconds"))
                rec.setdefault("search_wall_s", []).append((j.get("starts") or [{}])[0].get("wall_seconds"))
            rec["process_wall_s"] = walls
            rec["status"] = j.get("status")
            rec["message"] = j.get("message") or last_line(se)
            rec["total_energy"] = j.get("total_energy")
            rec["unconstrained_energy"] = j.get("unconstrained_energy")
            rec["evaluations"] = j.get("evaluations")
            rec["nlopt_result"] = (j.get("starts") or [{}])[0].get("nlopt_result")
            cert = j.get("certificate") if isinstance(j.get("certificate"), dict) else {}
            rec["kkt_residual_rel"] = cert.get("kkt_residual_rel")
            rec["probe_ok"] = cert.get("probe_ok")
            rec["active"] = [(j.get("leader") or {}).get("active"), (j.get("follower") or {}).get("active")]
            records.append(rec)
            print(f"{name} {strategy}: {rec['status']} {rec['total_energy']} min {min(walls):.3f} s; reference "
                  f"{[(r['status'], r['energy'], r['wall_s']) for r in reference]}", file=sys.stderr)
    # Where the check at K1, K2 fails on a case whose trains run alone (the separation does not
    # bind, the same train twice), the leader alone against the reference at 160 and 320 per km
    # (build/bench/bench_real_lines): is the reference only far from its asymptote at K1, K2?
    driver = os.path.join(os.path.dirname(os.path.dirname(ttsep)), "bench", "bench_real_lines")
    for rec in records:
        a, b = rec["reference"]
        if rec["strategy"] != STRATEGIES[0] or rec["status"] != "converged" or rec["evaluations"] != 1:
            continue
        if not (a["status"] == b["status"] == "optimal") or 0 <= b["energy"] - rec["total_energy"] <= a["energy"] - b["energy"]:
            continue
        rc, wall, so, se = run([driver, "--k1", "160", "--k2", "320", "--min-time", "1", f"{work}/{rec['case']}.toml"])
        if rc == 0:
            rec["fine_alone"] = json.loads(so)
    with open(runs_path, "w") as f:
        for r in records:
            f.write(json.dumps(r) + "\n")

records = [json.loads(l) for l in open(runs_path)]
load = records[0].get("load_before") if records else None

def f(x, d=3):
    return "–" if x is None else f"{x:.{d}f}"

def fastest(r):
    return min(r["process_wall_s"])

def certified(r):
    return "stopped by the certificate" in (r["message"] or "")

lines = []
p = lines.append
k1, k2 = f"{K1:g}", f"{K2:g}"
p("# Real lines: two-train `ttsep optimize` against the joint reference (issue 14)\n")
p(f"Regenerate: `scripts/bench-real-optimize.sh` ({day}). Raw records: `real-lines-optimize-runs.jsonl`. "
  "Machine: 2 cores shared with other jobs"
  + (f" (load average {load:.1f} when this started)" if load is not None else "")
  + f", so each optimize ran {repeat} times one after another (`--threads 1`, `--no-lcm`) and the "
  "**fastest** process wall time is the figure, the median beside it (the fastest is the least disturbed). "
  "The reference is `ttsep reference` on the same scenario: IPOPT, both trains jointly with the "
  f"separation, exact Hessian, mesh-sequenced, at K = {k1} and {k2} intervals per km, timed once (its "
  "own `wall_s`). Energy check as in the tests: 0 ≤ J_ref(K2) − J ≤ J_ref(K1) − J_ref(K2) (K2 = 2 K1; "
  "K1 = 20, not 10: on plus5-virm6-flirt-150 the joint transcription gives J_ref(10) < J_ref(20), "
  "its convergence is not monotone below 20 per km). Ratio: the reference's wall time at K1 and at K2 "
  "over ttsep's fastest process wall time.\n")
p("Columns: *status* of `ttsep optimize` (certified: stopped by the certificate, relative KKT residual "
  "≤ 1e-6 and the probe passed; xtol: stopped by the strategy's tolerance, the certificate's KKT residual "
  "given); *binds*: the active windows (signal indices) of leader and follower at the optimum; "
  "*evaluations*: the search's (the certificate adds 2 per free time); *search + certificate*: the "
  "run's own `wall_seconds` (from the start's evaluation to the certificate's end), of it *search* "
  "(`starts[0].wall_seconds`, with the certificate where a guided search stopped by it); the rest of the process wall time is its start-up (loading the "
  "libraries, parsing, the fastest runs and each train alone) and output.\n")
p(f"| case | line | sections | strategy | status | binds (leader; follower) | evaluations | ttsep wall [s] fastest (median) | of it search + certificate [s] | of it search [s] | J [J/kg] | J_ref K={k1} | J_ref K={k2} | J_ref(K2) − J | J_ref(K1) − J_ref(K2) | pass | ref wall K={k1}, K={k2} [s] | ratio K={k1}, K={k2} |")
p("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in records:
    a, b = r["reference"]
    ok_ref = a["status"] == "optimal" and b["status"] == "optimal"
    best = fastest(r)
    search = r["search_wall_s"][r["process_wall_s"].index(best)]
    inside = r["json_wall_s"][r["process_wall_s"].index(best)]
    gap = mesh = None
    passed = "–"
    if ok_ref and r["total_energy"] is not None:
        gap = b["energy"] - r["total_energy"]
        mesh = a["energy"] - b["energy"]
        passed = "yes" if 0 <= gap <= mesh else "**no**"
    ratio = (f"{a['wall_s'] / best:.1f}×, {b['wall_s'] / best:.1f}×"
             if ok_ref and r["status"] == "converged" else "–")
    act = r["active"]
    binds = "–" if r["status"] != "converged" else (f"{act[0]}; {act[1]}" if (act[0] or act[1]) else "no")
    status = r["status"] or "?"
    if r["status"] == "converged":
        status += " (certified)" if certified(r) else (
            " (one evaluation)" if r["evaluations"] == 1 else
            f" ({r.get('nlopt_result') or '?'}; KKT {r['kkt_residual_rel']:.2g}, probe {'passed' if r['probe_ok'] else 'failed'})")
    p(f"| {r['case']} | {r['what']}; {r['gradient_rows']} gradient rows, {r['speed_limit_rows']} limit rows | "
      f"{r['sections']} | {r['strategy']} | {status} | {binds} | {r['evaluations']} | {best:.3f} "
      f"({statistics.median(r['process_wall_s']):.3f}) | {f(inside)} | {f(search)} | {f(r['total_energy'])} | {f(a['energy'])} | "
      f"{f(b['energy'])} | {f(gap, 4)} | {f(mesh, 4)} | {passed} | {f(a['wall_s'], 2)}, {f(b['wall_s'], 2)} | {ratio} |")

for r in records:
    fa = r.get("fine_alone")
    if fa:
        e, ra, rb = fa["exact"]["energy"], fa["reference"][0], fa["reference"][1]
        ok = 0 <= rb["energy"] - e <= ra["energy"] - rb["energy"]
        p(f"\n**{r['case']}: the two-mesh check fails at K = {k1}, {k2}** (ttsep is below the reference by more "
          f"than J_ref({k1}) − J_ref({k2})). The separation does not bind there, so each train runs alone; "
          f"the leader alone against the reference at K = 160 and 320 (`build/bench/bench_real_lines`): "
          f"J = {e:.6f}, J_ref(160) = {ra['energy']:.6f}, J_ref(320) = {rb['energy']:.6f}, "
          f"J_ref(320) − J = {rb['energy'] - e:.6f}, J_ref(160) − J_ref(320) = {ra['energy'] - rb['energy']:.6f}: "
          + ("**passes**. At 20 and 40 per km the reference is not yet in its asymptotic range on this line "
             "(153 gradient rows, 13 limits); at 160 and 320 it converges to ttsep's optimum from above, as the "
             "check asks." if ok else "**fails too**: to be investigated (the exact solver on this case).")
          + f" The exact single-train solve takes {fa['exact']['solve_s'] * 1e3:.0f} ms here ({fa['exact']['message']}), "
          "so the issue's 5 ms target for one train is missed on this line (results/bench/real-lines.md has the "
          "single-train matrix).")

p("\nRefusals and failures (exit 1; `invalid_input` with the exact solver's message, or the search's own; the reference solves every case):\n")
seen = set()
for r in records:
    if r["status"] != "converged" and (r["case"], r["message"]) not in seen:
        seen.add((r["case"], r["message"]))
        p(f"- {r['case']} ({r['strategy']}): {r['message'][:300]}")

conv = [r for r in records if r["status"] == "converged"]
binding = [r for r in conv if r["evaluations"] and r["evaluations"] > 1]
target = [r for r in records if r["case"].startswith(("CH_", "stgallen"))]
p("\n## Targets (issue 14)\n")
p("| target | case | measured | met |\n|---|---|---|---|")
for r in target:
    best = fastest(r)
    t = "two-train optimize (search plus certificate) ≤ 1 s, ~30 km, ~100 gradient changes, a dozen limits, 20 signals"
    if r["status"] == "converged":
        met = "yes" if best <= 1.0 else "no"
        if r["evaluations"] == 1:
            met += ", trivially: the separation does not bind (one evaluation)"
        p(f"| {t} | {r['case']}, {r['strategy']} | {r['status']}, {best:.3f} s | {met} |")
    else:
        why = "refused" if r["status"] == "invalid_input" else f"{r['status']}: {(r['message'] or '')[:60]}"
        p(f"| {t} | {r['case']}, {r['strategy']} | {r['status']} after {best:.3f} s | no: {why} |")
for strategy in STRATEGIES:
    rb = [r for r in binding if r["strategy"] == strategy]
    if rb:
        walls = [fastest(r) for r in rb]
        p(f"| two-train optimize ≤ 1 s where the separation binds | {len(rb)} cases on the reference line's "
          f"variants (48.5 km, 23 sections), {strategy} | {min(walls):.2f}–{max(walls):.2f} s; "
          f"{min(r['evaluations'] for r in rb)}–{max(r['evaluations'] for r in rb)} search evaluations "
          f"plus the certificate's 42 | {sum(w <= 1.0 for w in walls)} of {len(walls)} |")
for strategy in STRATEGIES:
    rat = []
    for r in conv:
        a, b = r["reference"]
        if r["strategy"] == strategy and a["status"] == b["status"] == "optimal":
            rat.append((r, a["wall_s"] / fastest(r), b["energy"] >= r["total_energy"]))
    if rat:
        rb = [x for x in rat if x[0] in binding]
        p(f"| ≥ 100× faster than the reference at no higher energy | the {len(rat)} solved cases, {strategy} | "
          + (f"where it binds: {min(x[1] for x in rb):.1f}–{max(x[1] for x in rb):.1f}× (reference at K = {k1}); " if rb else "")
          + f"all: {min(x[1] for x in rat):.1f}–{max(x[1] for x in rat):.0f}×; energy at or below the "
          f"reference's in {sum(x[2] for x in rat)} of {len(rat)} | "
          f"{'yes' if all(x[1] >= 100 and x[2] for x in rat) else 'no'} ({sum(x[1] >= 100 for x in rat)} of {len(rat)} ≥ 100×) |")

# Why, from the figures above.
cb = [r for r in binding if r["strategy"] == "cobyla"]
sb = [r for r in binding if r["strategy"] == "slsqp"]
def at_fastest(r, key):
    return r[key][r["process_wall_s"].index(fastest(r))]
def span(xs, d=3):
    return f"{min(xs):.{d}f}–{max(xs):.{d}f}"
p("\n## Where the time goes, and where the targets are missed\n")
if cb and sb:
    for name, rs in (("cobyla", cb), ("slsqp", sb)):
        p(f"- **Where the separation binds, {name}** ({len(rs)} cases on the reference line's variants, 23 "
          f"sections): process wall {span([fastest(r) for r in rs])} s; of it the search "
          f"{span([at_fastest(r, 'search_wall_s') for r in rs])} s "
          f"({min(r['evaluations'] for r in rs)}–{max(r['evaluations'] for r in rs)} evaluations; a guided "
          "search that stops certified has the certificate's 42 probes inside it), the rest of the run "
          f"{span([at_fastest(r, 'json_wall_s') - at_fastest(r, 'search_wall_s') for r in rs])} s (the start's "
          "evaluation, and the certificate where the search did not stop by one), "
          f"and start-up and output {span([fastest(r) - at_fastest(r, 'json_wall_s') for r in rs])} s. "
          f"≤ 1 s in {sum(fastest(r) <= 1.0 for r in rs)} of {len(rs)}.")
    p("- **What an evaluation costs** (instruction counts, `valgrind --tool=callgrind build/app/ttsep optimize "
      "--no-lcm --threads 1 --quiet --json --strategy slsqp` on plus5-virm6-flirt-120, 2026-12-22). Before the "
      "graded warm starts (main at 2a86f16): 1.66e9 instructions, 108 single-train solves of about 15e6 each, "
      "every one cold: the bisection on the hold speed of the run alone (55 runs of 0.21e6: 76 % of the "
      "total) and, the separation binding, the pinned Newton solve (13 runs of 0.24e6: 20 %; forward-difference "
      "Jacobian, about 4 iterations). By phase (solves): the certificate's 42 probes 84 (78 %), the search 20 "
      "(18 %), the set-up (each train alone) 2, the start 2; the process start-up, parsing and output under 1 %. "
      "Now (with the TOMS 748 hold-speed root of the run alone, main at 667d389): 0.051e9 (32×): a solve of the same train starts from the evaluation's warm start (inner/graded_journey.cpp "
      "`GradedStart`: the run alone is not computed again; a round pinning the same windows starts at the "
      "earlier hold speeds, whose run is the earlier one, with the earlier Jacobian and Broyden's updates; "
      "docs/inner-solver.md \"Past the tolerance, and warm starts\"), so a probe of a time that does not bind "
      "costs two certifications and no run, and one of the pinned time 2–4 runs. The two trains alone now "
      "take 6.6e6 (13 %), the dynamic loader 7.5e6 (15 %: 24 shared libraries, the IPOPT and MUMPS stack "
      "among them), the start 5.7e6 (11 %), the search about 11e6 (22 %), the certificate 12e6 (23 %), the "
      "JSON 4.5e6 (9 %).")
    pairs = [(c, d) for c in cb for d in sb if c["case"] == d["case"]]
    if pairs:
        worst = max(abs(c["total_energy"] - d["total_energy"]) / c["total_energy"] for c, d in pairs)
        p(f"- Both strategies reach the same optima: the largest relative difference is {worst:.1e}.")
    ratio = lambda rs: [r["reference"][0]["wall_s"] / fastest(r) for r in rs]
    p("- **≥ 100× where the separation binds.** The joint transcription solves both "
      f"trains at once in one NLP of {min(r['reference'][0]['wall_s'] for r in cb):.1f}–"
      f"{max(r['reference'][1]['wall_s'] for r in cb):.1f} s (K = {k1} to {k2}). The ratio at K = " + k1 +
      f" is {min(ratio(cb)):.1f}–{max(ratio(cb)):.1f}× with cobyla and {min(ratio(sb)):.1f}–{max(ratio(sb)):.1f}× "
      f"with slsqp ({sum(x >= 100 for x in ratio(cb))} and {sum(x >= 100 for x in ratio(sb))} of them ≥ 100×). "
      "In-process times alone (the reference's `wall_s` over ttsep's `wall_seconds`, both without the "
      "process start-up, ttsep's also without each train alone): "
      f"{span([r['reference'][0]['wall_s'] / max(at_fastest(r, 'json_wall_s'), 1e-6) for r in cb], 0)}× with cobyla, "
      f"{span([r['reference'][0]['wall_s'] / max(at_fastest(r, 'json_wall_s'), 1e-6) for r in sb], 0)}× with slsqp. "
      "What is left of ttsep's process: its start-up (about 16 ms for `ttsep --help` on this machine), each "
      "train alone (the root search on the hold speed, 0.2–3.5 ms per train on these lines, results/bench/real-lines.md), and "
      "cobyla's evaluations: it compares J at nearby timetables, and near its optimum their differences "
      "reach J's round-off (about 1e-11 J/kg), so where its certificate's KKT residual does not fall below "
      "1e-6 first it runs on to its xtol stop.")
p("- **The target's line itself is refused.** CH_StGallen_Wil and CH_Fribourg_Bern (20 sections) are "
  "refused by the exact solver for one train already with the FLIRT at 1.3 (the messages above: shapes of "
  "these lines' limits and steep stretches not yet solved, results/bench/real-lines.md), so no "
  "two-train time exists for them. The stand-in with halved "
  "gradients (153 gradient rows, 13 limits, 20 sections) is solved when the separation does not bind "
  "(the time above is two single-train solves and the check). Where it binds (one 2956 m block, 120 s "
  "headway), the search finds no timetable the exact solver solves: the follower's earliest time at "
  "x₉ = 13300.2 m lies 108.6 m into a −7.7 ‰ segment steep at both hold speeds Newton's steps visit "
  "(24.23–24.29 m/s before the pin, 24.33–24.36 after it); full power from the segment's start passes "
  "the pin at 27.4 m/s and its line never meets φ_a after it, a coast across it passes at 24.29 m/s, "
  "below the hold after the pin, and its line does not meet φ_a before 16.4 km, so no junction with "
  "one switch point exists there, and the pinned solves end `not_converged` naming it "
  "(docs/real-lines.md \"Two trains on the acceptance lines\"); the search treats those as "
  "infeasible points and runs to its limits (before steep segments in pinned blocks were solved, "
  "the start was refused at once: a segment steep at the hold speed in a pinned run).")
lim = [r for r in records if r["case"].startswith("speed_limit")]
if lim:
    p("- **Speed limits in a pinned block** (inner/graded_journey.cpp, docs/inner-solver.md \"Speed limits "
      "in a pinned block\"; refused before: a binding limit in a pinned run): "
      + "; ".join(f"{r['case']} with {r['strategy']}: {r['status']}"
                  + (f", J = {r['total_energy']:.6f} J/kg in {fastest(r):.2f} s" if r["status"] == "converged" else "")
                  for r in lim)
      + ". The leader's latest time at x₁₃ = 30 km lies inside the 120 km/h zone [25, 35) km: its first "
      "block holds above the limit, approaches and holds the limit from 25 km and leaves it by a coast "
      "through the pin to its second block's hold below the limit.")
steep = [r for r in records if r["case"].startswith(("gradient_minus_10", "gradient_minusplus_6"))]
if steep:
    p("- **Steep segments in a pinned block** (inner/graded_journey.cpp, docs/inner-solver.md \"Graded "
      "track\"; refused before by \"a segment steep at the hold speed … in a pinned run\"): "
      + "; ".join(f"{r['case']} with {r['strategy']}: {r['status']}"
                  + (f", J = {r['total_energy']:.3f} J/kg in {fastest(r):.2f} s" if r["status"] == "converged" else "")
                  for r in steep)
      + ". Where one is refused, the message above says why (on −10 ‰ slsqp's third trial point, "
      "s₁₃ = 958.07 s, gives the leader hold speeds 33.545 and 31.692 m/s, and the junction's coast across "
      "the downhill through the pin reaches 38.908 m/s at 35 km, above the 140 km/h maximum speed: a "
      "braking hold at the limit on a steep downhill, not yet solved; cobyla's path stays below it).")
p("- Every solved case is at or below the reference at K2, and all but the ones marked **no** are within "
  "its mesh error (see the table).")
open(os.path.join(out, "real-lines-optimize.md"), "w").write("\n".join(lines) + "\n")
EOF
