#!/usr/bin/env python3
"""Runs the examples of README.md against the built ttsep, so that the manual cannot drift.

Every fenced block of the README is handled by its language:

  ```toml  fed to ttsep as what it is: a scenario (it has a [track] table) to `ttsep solve`, a
           campaign spec (anything else) to `ttsep campaign --no-lcm`; both must exit 0.
  ```sh    each command runs with bash in a fresh temporary folder (one per block, shared by
           its commands, FIXTURES written into it; no shell variables carry from one command
           to the next: ENVIRONMENT sets those a block relies on) and must exit 0, or with the
           code its comment documents ("# exit 2"). A command ending in `&` runs in the
           background until the block's other commands are done. Which commands run, and
           how, is decided by PROGRAMS (run, the program replaced by the one under test) and
           NOT_RUN (not run, with the reason); REWRITES lists every change made to a command
           before it runs.
  ```      (no language) not run: the block's first line must be listed in TEXT_BLOCKS (usage
           synopses, layouts), or in MESSAGE_SAMPLES (sample error messages, each reproduced).

A block in another language, an untagged block or a command that these tables do not cover
fails the test: classifying a new example is a one-line change of a table below.

usage: readme_examples.py README TTSEP [JAVA LCM_JAR]   (JAVA, LCM_JAR: LCM's TCP hub)
"""
import os
import re
import shlex
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import tomllib

# --- the classification: one line per README example -------------------------------------------

# Commands that run: the README's program name -> what runs (None: the ttsep under test).
PROGRAMS = {
    "build/app/ttsep": None,
    "ttsep": None,
    "lcm-logger": "lcm-logger",
}

# Commands (by their first words) that the test does not run, and why.
NOT_RUN = {
    "./scripts/setup-and-run.sh": "installs Debian packages as root and builds: the CI job (.ci/run) runs it",
    "./scripts/test.sh": "runs the whole ctest suite, which includes this test",
    "scripts/lcm-spy": "a Swing window: needs a display and a full JRE",
    "ttsep-lcm-spy": "a Swing window: needs a display and a full JRE",
    "cmake --install build --prefix ~/.local": "installs into the user's home; the test install_prefix_runs installs into the build tree and runs the installed ttsep",
    "export PATH=": "sets PATH for the Slurm recipe's next line",
    "build/tools/ttsep_random_windows": "10^5 window sets take many minutes; ctest random_windows_tool_runs runs the tool on a small seeded sample",
    "scripts/slurm/submit.sh": "submits to a Slurm cluster; the test slurm_cluster_campaign runs it on a cluster it starts",
}

# Untagged blocks that are not commands, by their first line.
TEXT_BLOCKS = {
    "ttsep optimize [SCENARIO]": "usage synopsis",
    "ttsep solve [SCENARIO]": "usage synopsis",
    "ttsep campaign SPEC.toml": "usage synopsis",
    "ttsep reference [SCENARIO]": "usage synopsis",
    '{ "scenario": name,': "layout of the JSON output",
}

# Untagged blocks of sample error messages, by their first line: each line of the block must be
# what `ttsep solve line.toml` prints on stderr when line.toml is the README's scenario example
# with the edit (old text, new text) listed for that message.
MESSAGE_SAMPLES = {
    "ttsep: error: line.toml: leader.power = -3": {
        "leader.power = -3": ("power = 3.0 ", "power = -3 "),
        "unknown key 'leader.powr'": ("power = 3.0 ", "powr = 3.0 "),
        "times.s has 5 entries": ("s = [0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0]",
                                  "s = [0.0, 1200.0, 3600.0, 7200.0, 8400.0]"),
    },
}

# Every change made to a command before it runs, and why.
REWRITES = [
    ("udpm://239.255.76.67:7667?ttl=0", "{tcp_hub}",
     "tests never multicast: LCM's own TCP hub on the loopback stands in for the UDP group"),
    (" data/ttobench/", " {repo}/data/ttobench/",
     "the commands run in a temporary folder; the TTOBench copy is in the repository (README's folder)"),
]
# The repository (the README's folder), for REWRITES.
REPO = "."
# Environment of every command: LCM's default URL (UDP multicast) would leave the machine.
ENVIRONMENT = {"LCM_DEFAULT_URL": "memq://"}

# Files in every block's folder (names the examples use): README text blocks by what they are.
#   my-line.toml, line.toml: the README's scenario example; line.toml without its `name` line,
#   so that it is named after its file and is not a second "seed-example" beside "default".
#   spec.toml: the README's campaign spec example.
#   fleet.toml: the README's fleet scenario example ([[train]]).
FIXTURES = {
    "my-line.toml": ("scenario", None),
    "line.toml": ("scenario", r'^name = .*\n'),
    "spec.toml": ("campaign", None),
    "fleet.toml": ("fleet", None),
}

# Checks after a block, by the program of a command: what it must have produced.
#   lcm-logger: its log file holds ttsep's progress messages and its one result.


# --- the README ---------------------------------------------------------------------------------

def fenced_blocks(readme_text):
    """(first line number, language, text) of every fenced block."""
    blocks, lines, i = [], readme_text.split("\n"), 0
    while i < len(lines):
        m = re.match(r"^\s*```(\S*)\s*$", lines[i])
        if m:
            start, lang, body = i + 1, m.group(1), []
            i += 1
            while i < len(lines) and not re.match(r"^\s*```\s*$", lines[i]):
                body.append(lines[i])
                i += 1
            if i == len(lines):
                raise SystemExit(f"README.md:{start}: unterminated fenced block")
            blocks.append((start, lang, "\n".join(body) + "\n"))
        i += 1
    return blocks


def commands(block_text):
    """Commands of an sh block: continuation lines joined, comment lines (#!, #SBATCH) dropped."""
    out, pending = [], ""
    for line in block_text.split("\n"):
        if not pending and (not line.strip() or line.lstrip().startswith("#")):
            continue
        if line.rstrip().endswith("\\"):
            pending += line.rstrip()[:-1] + " "
            continue
        out.append(pending + line)
        pending = ""
    return out


def toml_kind(text):
    return "scenario" if "track" in tomllib.loads(text) else "campaign"


# --- running ------------------------------------------------------------------------------------

class Failures:
    def __init__(self):
        self.items = []

    def add(self, where, what):
        self.items.append(f"README.md:{where}: {what}")
        print(f"FAIL README.md:{where}: {what}", flush=True)


def run(cmd, cwd, env, timeout=120):
    return subprocess.run(["bash", "-c", cmd], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


def lcm_log_channels(path):
    """Channel of every event in an LCM log file (the format of lcm's eventlog.c)."""
    channels, data = [], open(path, "rb").read()
    pos = 0
    while pos + 28 <= len(data):
        sync, _, _, chan_len, data_len = struct.unpack(">IqqII", data[pos:pos + 28])
        if sync != 0xEDA1DA01:
            raise ValueError(f"{path}: bad sync word at byte {pos}")
        pos += 28
        channels.append(data[pos:pos + chan_len].decode())
        pos += chan_len + data_len
    return channels


class TcpHub:
    """LCM's TCP hub (lcm.lcm.TCPService) on a free loopback port."""

    def __init__(self, java, lcm_jar):
        self.proc, self.url = None, None
        if not (java and lcm_jar):
            return
        for _ in range(5):
            with socket.socket() as s:
                s.bind(("127.0.0.1", 0))
                port = s.getsockname()[1]
            self.proc = subprocess.Popen([java, "-cp", lcm_jar, "lcm.lcm.TCPService", str(port)],
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            for _ in range(100):
                try:
                    socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
                    self.url = f"tcpq://127.0.0.1:{port}"
                    return
                except OSError:
                    if self.proc.poll() is not None:
                        break
                    time.sleep(0.1)
            self.stop()

    def stop(self):
        if self.proc and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def scenario_example(blocks):
    for _, lang, text in blocks:
        if lang == "toml" and toml_kind(text) == "scenario":
            return text
    raise SystemExit("README.md: no scenario example (a ```toml block with [track])")


def campaign_example(blocks):
    for _, lang, text in blocks:
        if lang == "toml" and toml_kind(text) == "campaign":
            return text
    raise SystemExit("README.md: no campaign spec example (a ```toml block without [track])")


def fleet_example(blocks):
    for _, lang, text in blocks:
        if lang == "toml" and "train" in tomllib.loads(text):
            return text
    raise SystemExit("README.md: no fleet scenario example (a ```toml block with [[train]])")


def write_fixtures(folder, blocks):
    texts = {}
    for kind, example in (("scenario", scenario_example), ("campaign", campaign_example), ("fleet", fleet_example)):
        try:
            texts[kind] = example(blocks)
        except SystemExit:
            pass  # a README without that example: no such fixture (its commands then fail)
    for name, (kind, drop) in FIXTURES.items():
        if kind not in texts:
            continue
        text = texts[kind]
        if drop:
            text = re.sub(drop, "", text, count=1, flags=re.M)
        with open(os.path.join(folder, name), "w") as f:
            f.write(text)


def program_of(cmd):
    words = shlex.split(cmd, comments=True)
    if not words:
        return None, None
    for prefix in sorted(NOT_RUN, key=len, reverse=True):
        if " ".join(words).startswith(prefix):
            return "skip", prefix
    if words[0] in PROGRAMS:
        return "run", words[0]
    return "unknown", words[0]


def expected_exit(cmd):
    m = re.search(r"#.*\bexits?\s+(?:code\s+|with\s+)?(\d)\b", cmd)
    return int(m.group(1)) if m else 0


def run_sh_block(line, text, blocks, ttsep, hub, failures):
    with tempfile.TemporaryDirectory(prefix="ttsep_readme_") as folder:
        write_fixtures(folder, blocks)
        env = dict(os.environ, **ENVIRONMENT)
        background, loggers = [], []
        for cmd in commands(text):
            what, program = program_of(cmd)
            if what == "skip":
                print(f"  README.md:{line}: not run ({NOT_RUN[program]}): {cmd.strip()}")
                continue
            if what == "unknown":
                failures.add(line, f"command '{program}' is not classified (PROGRAMS or NOT_RUN in "
                                   f"tests/readme_examples.py): {cmd.strip()}")
                continue
            target = PROGRAMS[program] or ttsep
            run_cmd = re.sub(r"^\s*" + re.escape(program) + r"(?=\s|$)", shlex.quote(target), cmd, count=1)
            for old, new, _ in REWRITES:
                if old in run_cmd:
                    if "{tcp_hub}" in new and not hub.url:
                        failures.add(line, f"needs LCM's TCP hub (java and lcm.jar): {cmd.strip()}")
                        run_cmd = None
                        break
                    run_cmd = run_cmd.replace(old, new.format(tcp_hub=hub.url, repo=shlex.quote(REPO)))
            if run_cmd is None:
                continue
            bare = shlex.split(cmd, comments=True)
            if bare and bare[-1] == "&":
                body = run_cmd[:run_cmd.rindex("&")]
                proc = subprocess.Popen(["bash", "-c", "exec " + body], cwd=folder, env=env,
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                        start_new_session=True)
                background.append((cmd, proc))
                if program == "lcm-logger":
                    loggers.append((cmd, bare[1:-1]))
                time.sleep(1.0)  # let it subscribe before the next command publishes
                print(f"  README.md:{line}: started: {cmd.strip()}")
                continue
            want = expected_exit(cmd)
            try:
                r = run(run_cmd, folder, env)
            except subprocess.TimeoutExpired:
                failures.add(line, f"timed out: {cmd.strip()}")
                continue
            if r.returncode != want:
                failures.add(line, f"exit {r.returncode}, documented {want}: {cmd.strip()}\n"
                                   f"    stderr: {r.stderr.strip()[-500:]}")
            else:
                print(f"  README.md:{line}: exit {r.returncode}: {cmd.strip()}")
        time.sleep(0.5)
        for cmd, proc in background:
            if proc.poll() is not None:
                failures.add(line, f"background command ended early (exit {proc.returncode}): {cmd.strip()}\n"
                                   f"    stderr: {proc.stderr.read().decode()[-500:]}")
                continue
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        for cmd, args in loggers:
            files = [a for a in args if not a.startswith("-")]
            if len(files) != 1:
                failures.add(line, f"lcm-logger needs exactly one log file name: {cmd.strip()}")
                continue
            path = os.path.join(folder, files[0])
            if not os.path.exists(path):
                failures.add(line, f"lcm-logger wrote no {files[0]}: {cmd.strip()}")
                continue
            channels = lcm_log_channels(path)
            progress, result = channels.count("TTSEP_PROGRESS"), channels.count("TTSEP_RESULT")
            if progress < 1 or result != 1:
                failures.add(line, f"{files[0]} holds {progress} progress and {result} result messages "
                                   f"(expected >= 1 and 1): {cmd.strip()}")
            else:
                print(f"  README.md:{line}: {files[0]} recorded {progress} progress messages and the result")


def run_toml_block(line, text, blocks, ttsep, failures):
    try:
        kind = toml_kind(text)
    except tomllib.TOMLDecodeError as e:
        failures.add(line, f"not valid TOML: {e}")
        return
    with tempfile.TemporaryDirectory(prefix="ttsep_readme_") as folder:
        write_fixtures(folder, blocks)
        path = os.path.join(folder, "example.toml")
        with open(path, "w") as f:
            f.write(text)
        if kind == "scenario":
            args = [ttsep, "solve", path]
        else:
            args = [ttsep, "campaign", path, "--no-lcm", "--out", os.path.join(folder, "out")]
        r = subprocess.run(args, cwd=folder, env=dict(os.environ, **ENVIRONMENT), capture_output=True,
                           text=True, timeout=120)
        if r.returncode != 0:
            failures.add(line, f"the {kind} example is not accepted: `ttsep {args[1]}` exits "
                               f"{r.returncode}: {r.stderr.strip()[-500:]}")
        else:
            print(f"  README.md:{line}: {kind} example accepted by `ttsep {args[1]}`")


def check_messages(line, text, samples, blocks, ttsep, failures):
    scenario = scenario_example(blocks)
    for message in [m for m in text.split("\n") if m.strip()]:
        edit = [e for key, e in samples.items() if key in message]
        if len(edit) != 1:
            failures.add(line, f"sample message without an edit in MESSAGE_SAMPLES: {message}")
            continue
        old, new = edit[0]
        if old not in scenario:
            failures.add(line, f"the scenario example has no '{old}' to edit for: {message}")
            continue
        with tempfile.TemporaryDirectory(prefix="ttsep_readme_") as folder:
            with open(os.path.join(folder, "line.toml"), "w") as f:
                f.write(scenario.replace(old, new, 1))
            r = subprocess.run([ttsep, "solve", "line.toml"], cwd=folder, capture_output=True, text=True,
                               timeout=60)
        if r.returncode != 2 or r.stderr.strip() != message.strip():
            failures.add(line, f"sample message not reproduced: exit {r.returncode}, stderr "
                               f"'{r.stderr.strip()}', README '{message.strip()}'")
        else:
            print(f"  README.md:{line}: reproduced: {message.strip()}")


def main():
    if not 3 <= len(sys.argv) <= 5:
        print(__doc__, file=sys.stderr)
        return 2
    global REPO
    readme, ttsep = sys.argv[1], os.path.abspath(sys.argv[2])
    REPO = os.path.dirname(os.path.abspath(readme))
    java, lcm_jar = (sys.argv[3], sys.argv[4]) if len(sys.argv) == 5 else (None, None)  # else: no hub
    blocks = fenced_blocks(open(readme, encoding="utf-8").read())
    failures = Failures()
    hub = TcpHub(java, lcm_jar)
    started = time.monotonic()
    try:
        for line, lang, text in blocks:
            first = text.split("\n", 1)[0].strip()
            if lang == "toml":
                run_toml_block(line, text, blocks, ttsep, failures)
            elif lang == "sh":
                run_sh_block(line, text, blocks, ttsep, hub, failures)
            elif lang == "":
                text_keys = [k for k in TEXT_BLOCKS if first.startswith(k)]
                sample_keys = [k for k in MESSAGE_SAMPLES if first.startswith(k)]
                if sample_keys:
                    check_messages(line, text, MESSAGE_SAMPLES[sample_keys[0]], blocks, ttsep, failures)
                elif text_keys:
                    print(f"  README.md:{line}: not run ({TEXT_BLOCKS[text_keys[0]]})")
                else:
                    failures.add(line, f"untagged block not in TEXT_BLOCKS or MESSAGE_SAMPLES "
                                       f"(tests/readme_examples.py): {first}")
            else:
                failures.add(line, f"block language '{lang}' is not handled (toml, sh, or none)")
    finally:
        hub.stop()
    print(f"{len(blocks)} blocks, {len(failures.items)} failures, {time.monotonic() - started:.1f} s")
    return 1 if failures.items else 0


if __name__ == "__main__":
    sys.exit(main())
