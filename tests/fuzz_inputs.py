#!/usr/bin/env python3
"""Hostile input for the real ttsep binary: a seeded, bounded set of malformed and extreme
scenario files and campaign specs, plus paths that are not regular files, run through
`solve`, `optimize` and `campaign`. Checks, for every run:

  * no signal and no timeout;
  * an exit code from the documented set (0, 1, 2; 3 is an internal error, a bug);
  * exit 2: the message is `ttsep: error: ...` and names the input file (and so the key
    where the parser can tell it);
  * --json output (and a campaign's summary.json and records) is valid JSON without NaN or
    infinity;
  * a scenario inside the supported ranges (README, "Supported ranges") is solved or
    infeasible, never `not_converged`.

usage: fuzz_inputs.py TTSEP WORK_DIR SEED_SCENARIO [--seed N] [--cases N]
TTSEP_FUZZ_TIMEOUT (seconds per process, default 20) may be raised for sanitizer builds.
"""

import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys

def seed_scenario(path):
    """The seed scenario (bench/scenarios/seed.toml) without comments or blank lines, so that
    every line is a header or one `key = value`."""
    lines = [l.split("#")[0].rstrip() for l in open(path)]
    return "\n".join(l for l in lines if l) + "\n"

# Values that replace a number: out of range, not finite, wrong type, overflowing.
HOSTILE_VALUES = ["0", "-1", "-0.0", "1e-300", "1e300", "1e308", "1e400", "-1e400", "nan", "inf",
                  "-inf", "9223372036854775807", "9223372036854775808", "18446744073709551616",
                  "0x7fffffffffffffff", "1_000", "\"3\"", "[]", "[1, 2]", "true", "{}", "1979-05-27",
                  "3.0e", "--1", ".5", "1e-6", "1e6", "2e6", "1e5"]


def lu(rng, a, b):
    return math.exp(rng.uniform(math.log(a), math.log(b)))


def toml_scenario(rng):
    """A random scenario inside the supported ranges (no [times]: each train alone)."""
    n = rng.randint(1, 8)
    x = [0.0]
    for _ in range(n):
        x.append(x[-1] + lu(rng, 10.0, 1e5))
    lines = ["name = \"in-range\"", "[track]", "signals = [" + ", ".join(repr(v) for v in x) + "]"]
    for train in ("leader", "follower"):
        r1 = rng.choice([0.0, lu(rng, 1e-6, 0.1)])
        r2 = lu(rng, 1e-7, 1e-2) if r1 == 0.0 else rng.choice([0.0, lu(rng, 1e-7, 1e-2)])
        lines += [f"[{train}]", f"power = {lu(rng, 0.1, 100.0)!r}", f"brake = {lu(rng, 0.01, 10.0)!r}",
                  f"resistance = [{lu(rng, 1e-5, 0.1)!r}, {r1!r}, {r2!r}]",
                  f"journey_time = {lu(rng, 10.0, 1e6)!r}"]
        if train == "follower":
            lines.append(f"depart = {rng.uniform(0.0, 1e5)!r}")
    return "\n".join(lines) + "\n"


def mutate_scenario(rng, text):
    lines = text.splitlines()
    kind = rng.randrange(12)
    numeric = [i for i, l in enumerate(lines) if "=" in l and not l.startswith("name")]
    if kind <= 3:  # a hostile value for one key
        i = rng.choice(numeric)
        key = lines[i].split("=")[0].strip()
        value = rng.choice(HOSTILE_VALUES)
        if lines[i].rstrip().endswith("]") and rng.random() < 0.5:  # inside the array
            items = lines[i].split("[", 1)[1].rstrip("]").split(",")
            items[rng.randrange(len(items))] = " " + value
            lines[i] = key + " = [" + ",".join(items) + "]"
        else:
            lines[i] = key + " = " + value
    elif kind == 4:  # a key removed, doubled or misspelt, or an unknown one
        i = rng.choice(numeric)
        op = rng.randrange(3)
        if op == 0:
            del lines[i]
        elif op == 1:
            lines.insert(i, lines[i])
        else:
            lines[i] = lines[i][:2] + "x" + lines[i][2:]
    elif kind == 5:  # a table removed or doubled
        heads = [i for i, l in enumerate(lines) if l.startswith("[")]
        i = rng.choice(heads)
        if rng.random() < 0.5:
            del lines[i]
        else:
            lines.append(lines[i])
    elif kind == 6:  # truncated at a random byte
        return text[: rng.randrange(len(text))]
    elif kind == 7:  # random bytes overwritten
        b = bytearray(text.encode())
        for _ in range(rng.randint(1, 5)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return b.decode("utf-8", errors="surrogateescape")
    elif kind == 8:  # deep nesting: dotted keys, headers, arrays, inline tables
        depth = rng.choice([10, 63, 65, 300, 3000, 40000, 100000])
        form = rng.randrange(4)
        if form == 0:
            extra = "x" + ".k" * depth + " = 1"
        elif form == 1:
            extra = "[" + ".".join(["t"] * depth) + "]"
        elif form == 2:
            extra = "deep = " + "[" * depth + "]" * depth
        else:
            extra = "deep = " + "{a = " * depth + "1" + "}" * depth
        lines.insert(rng.randrange(len(lines) + 1), extra)
    elif kind == 9:  # appointed times near or off the journey times
        s = [0.0, 1200.0, rng.uniform(500, 4000), rng.uniform(3000, 8000), 7200.0, 8400.0]
        s[rng.randrange(6)] += rng.choice([1e-12, 1e-9, 1e-6, -1e-6, 1.0, -1e6, 1e300])
        lines = [l for l in lines if not l.startswith("s =")] + ["s = [" + ", ".join(repr(v) for v in s) + "]"]
    elif kind == 10:  # journey times near the fastest run and departures far out
        key = rng.choice(["journey_time", "depart"])
        value = rng.choice([1.0, 3000.0, 4100.0, 4200.0, 4300.0, 5000.0, 1e6, 1e6 + 1, 2.0 ** 63, 1e308])
        idx = [i for i, l in enumerate(lines) if l.startswith(key)]
        lines[rng.choice(idx)] = f"{key} = {value!r}"
        lines = [l for l in lines if not l.startswith("[times]") and not l.startswith("s =")]
    else:  # many signals
        n = rng.choice([1, 2, 1000, 5000])
        sig = [0.0] + [rng.uniform(10, 2000) for _ in range(n)]
        for k in range(1, len(sig)):
            sig[k] += sig[k - 1]
        lines = [("signals = [" + ", ".join(f"{v:.3f}" for v in sig) + "]") if l.startswith("signals") else l
                 for l in lines if not l.startswith("[times]") and not l.startswith("s =")]
    return "\n".join(lines) + "\n"


# Real-line keys (docs/real-lines.md, "Scenario keys"), valid-looking and hostile.
REAL_TRACK_KEYS = {
    "gradient": ["[[0, 2.5], [30000, -4]]", "[[0, 1], [30000, 2], [20000, 3]]", "[[0, 1], [5, 1]]",
                 "[[0, 1], [144000, 2]]", "[[10, 1]]", "[[0, nan]]", "[[0, 1e400]]", "[]", "[[0]]",
                 "[[0, 1, 2]]", "[0, 1]", "[[0, \"x\"]]", "[[0, 1e4]]", "[[0, -1e-300]]"],
    "speed_limit": ["[[0, 140], [50000, 100]]", "[[0, -80]]", "[[0, 0]]", "[[0, inf]]",
                    "[[0, 140], [50000, 100], [40000, 80]]", "[[0, 1e-300]]", "[[0, 1e300]]"],
}
REAL_TRAIN_KEYS = {
    "mass": ["4e5", "0", "-1", "nan", "1e300", "1e-300"],
    "rho": ["0.06", "6", "-0.1", "inf"],
    "max_speed": ["140", "1", "0", "-140", "1e300"],
    "max_force": ["1.0", "0", "1e-9", "nan"],
    "max_force_n": ["2e5", "-1", "1"],
    "power_w": ["1.2e6", "1e-300", "1e300"],
    "brake_n": ["1.2e5", "0"],
    "davis_n": ["[2700, 0, 20]", "[0, 0, 0]", "[1, 2]", "[nan, 0, 1]", "[1e300, 0, 1]"],
}


def real_line_scenario(rng, text):
    """The seed with a few real-line keys, each valid-looking or hostile."""
    lines = text.splitlines()
    for _ in range(rng.randint(1, 4)):
        if rng.random() < 0.4:
            key = rng.choice(sorted(REAL_TRACK_KEYS))
            at = lines.index("[track]") + 1
            value = rng.choice(REAL_TRACK_KEYS[key])
        else:
            key = rng.choice(sorted(REAL_TRAIN_KEYS))
            at = lines.index(rng.choice(["[leader]", "[follower]"])) + 1
            value = rng.choice(REAL_TRAIN_KEYS[key] + HOSTILE_VALUES[:6])
        lines.insert(at, f"{key} = {value}")
    return "\n".join(lines) + "\n"


SEED_SPEC = """name = "fuzz"
scenarios = ["default"]
strategies = ["slsqp"]
starts = 1
[limits]
max_evals = 30
max_time = 2
xtol_rel = 1e-6
[sweep.follower]
depart = [1200, 1500]
"""


def mutate_spec(rng, special_paths):
    lines = SEED_SPEC.splitlines()
    kind = rng.randrange(8)
    if kind == 0:  # a scenario that is not a regular file, or is not there
        path = rng.choice(special_paths)
        lines[1] = f"scenarios = [{json.dumps(path)}]"
    elif kind == 1:
        key = rng.choice(["max_evals", "max_time", "xtol_rel"])
        value = rng.choice(["0", "-1", "1e400", "nan", "inf", "1", "\"x\"", "1e-300", "2", "1e9"])
        if key == "max_evals" and value in ("1e9",):
            value = "0"
        lines = [f"{key} = {value}" if l.startswith(key) else l for l in lines]
    elif kind == 2:
        value = rng.choice(["[]", "[\"simplex\"]", "[\"slsqp\", \"slsqp\"]", "3", "[1]"])
        lines[2] = f"strategies = {value}"
    elif kind == 3:
        value = rng.choice(["0", "-1", "10001", "[]", "1.5", "\"2\""])
        lines[3] = f"starts = {value}"
    elif kind == 4:
        value = rng.choice(["{ from = 1200, to = 1000, step = 100 }", "{ from = 1200, to = 1400, step = 0 }",
                            "{ from = 1200, to = 1e9, step = 1e-3 }", "[]", "[1200, 1200]", "[1e400]",
                            "[nan]", "{ from = 1200 }", "[-5, 1e308]"])
        lines[-1] = f"depart = {value}"
    elif kind == 5:  # deep nesting
        depth = rng.choice([65, 40000])
        lines.append("x" + ".k" * depth + " = 1")
    elif kind == 6:  # a bad inline scenario
        lines += ["[[scenario]]", "name = \"inline\"", "[scenario.track]", "signals = [0, 1e400]"]
    else:  # truncated
        text = "\n".join(lines)
        return text[: rng.randrange(len(text))]
    return "\n".join(lines) + "\n"


def no_nonfinite(text):
    def reject(name):
        raise ValueError(f"non-finite number {name} in JSON")
    return json.loads(text, parse_constant=reject)


class Fuzz:
    def __init__(self, ttsep, work, timeout):
        self.ttsep, self.work, self.timeout = ttsep, work, timeout
        self.failures, self.runs = [], 0

    def fail(self, case, what, proc=None):
        detail = ""
        if proc is not None:
            detail = f"\n    stderr: {proc.stderr.strip()[:400]}\n    stdout: {proc.stdout.strip()[:200]}"
        self.failures.append(f"{case}: {what}{detail}")

    def run(self, case, args, names, json_out=False, in_range=False):
        self.runs += 1
        try:
            proc = subprocess.run([self.ttsep] + args, capture_output=True, text=True, errors="replace",
                                  timeout=self.timeout)
        except subprocess.TimeoutExpired:
            self.fail(case, f"timed out after {self.timeout} s: ttsep {' '.join(args)[:200]}")
            return None
        rc = proc.returncode
        if rc < 0:
            self.fail(case, f"killed by signal {-rc}", proc)
            return None
        if rc not in (0, 1, 2):
            self.fail(case, f"exit code {rc} (expected 0, 1 or 2)", proc)
            return proc
        if rc == 2:
            if "ttsep: error: " not in proc.stderr:
                self.fail(case, "exit 2 without 'ttsep: error: '", proc)
            elif not any(n in proc.stderr for n in names):
                self.fail(case, f"exit 2 message names none of {names}", proc)
        if json_out and rc in (0, 1):
            try:
                no_nonfinite(proc.stdout)
            except ValueError as e:
                self.fail(case, f"--json output: {e}", proc)
        if in_range and rc == 1 and "not_converged" in proc.stderr:
            self.fail(case, "a scenario inside the supported ranges ended not_converged", proc)
        if in_range and rc == 2:
            self.fail(case, "a scenario inside the supported ranges was rejected", proc)
        return proc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ttsep")
    ap.add_argument("work")
    ap.add_argument("seed_scenario")
    ap.add_argument("--seed", type=int, default=20261218)
    ap.add_argument("--cases", type=int, default=240)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    seed = seed_scenario(a.seed_scenario)
    fz = Fuzz(a.ttsep, a.work, float(os.environ.get("TTSEP_FUZZ_TIMEOUT", "20")))

    fifo = os.path.join(a.work, "fifo.toml")
    os.mkfifo(fifo)
    os.makedirs(os.path.join(a.work, "dir.toml"))
    special = ["/dev/zero", "/dev/null", "/proc/self/mem", "/tmp", ".", "", fifo,
               os.path.join(a.work, "dir.toml"), os.path.join(a.work, "missing.toml")]

    # Paths that are not regular files: each command says so, with exit 2.
    for i, path in enumerate(special):
        names = [path] if path else ["''", "empty file name"]
        fz.run(f"path {path!r} solve", ["solve", path, "--json"], names)
        fz.run(f"path {path!r} optimize", ["optimize", path, "--no-lcm", "--json"], names)
        spec = os.path.join(a.work, f"path-{i}.toml")
        with open(spec, "w") as f:
            f.write(SEED_SPEC.replace('["default"]', json.dumps([path])))
        fz.run(f"path {path!r} campaign", ["campaign", spec, "--no-lcm", "--out", os.path.join(a.work, "out-p")],
               [spec])
        fz.run(f"path {path!r} as spec", ["campaign", path, "--no-lcm", "--out", os.path.join(a.work, "out-p")],
               names)

    # Malformed and extreme scenarios.
    for k in range(a.cases):
        text = mutate_scenario(rng, seed)
        path = os.path.join(a.work, f"scenario-{k}.toml")
        with open(path, "w", errors="surrogateescape") as f:
            f.write(text)
        case = f"scenario-{k}.toml"
        fz.run(case + " solve", ["solve", path, "--json"], [path], json_out=True)
        if k % 4 == 0:
            fz.run(case + " optimize", ["optimize", path, "--json", "--no-lcm", "--max-evals", "30",
                                        "--max-time", "2", "--strategy", "slsqp"], [path], json_out=True)

    # Real-line keys (own generator, so that the cases above keep their seeds): exit 0, 1 or 2,
    # an exit 2 naming the file; a key given twice in one table is a TOML error, also exit 2.
    real_rng = random.Random(a.seed + 14)
    for k in range(a.cases // 4):
        path = os.path.join(a.work, f"real-{k}.toml")
        with open(path, "w") as f:
            f.write(real_line_scenario(real_rng, seed))
        fz.run(f"real-{k}.toml solve", ["solve", path, "--json"], [path], json_out=True)

    # Scenarios inside the supported ranges: solved or infeasible, never not_converged.
    for k in range(a.cases // 3):
        path = os.path.join(a.work, f"in-range-{k}.toml")
        with open(path, "w") as f:
            f.write(toml_scenario(rng))
        fz.run(f"in-range-{k}.toml solve", ["solve", path, "--json"], [path], json_out=True, in_range=True)

    # Malformed campaign specs (bounded: at most a few jobs of 30 evaluations, 2 s each).
    for k in range(a.cases // 6):
        path = os.path.join(a.work, f"spec-{k}.toml")
        with open(path, "w") as f:
            f.write(mutate_spec(rng, special))
        out = os.path.join(a.work, f"out-{k}")
        proc = fz.run(f"spec-{k}.toml campaign", ["campaign", path, "--no-lcm", "--no-plots", "--threads", "1", "--out", out],
                      [path])
        if proc is not None and proc.returncode in (0, 1):
            for name in ["summary.json"] + [os.path.join("jobs", j) for j in os.listdir(os.path.join(out, "jobs"))]:
                try:
                    with open(os.path.join(out, name)) as f:
                        no_nonfinite(f.read())
                except (OSError, ValueError) as e:
                    fz.fail(f"spec-{k}.toml campaign", f"{name}: {e}")

    print(f"{fz.runs} runs, {len(fz.failures)} failures")
    for f in fz.failures:
        print("FAIL", f)
    return 1 if fz.failures else 0


if __name__ == "__main__":
    sys.exit(main())
