#!/usr/bin/env bash
# The Slurm recipe on a real Slurm: starts a single-node cluster (munged, slurmctld, slurmd; all
# their files in WORK_DIR), installs ttsep into WORK_DIR/prefix, submits tests/campaign_slurm.toml
# with scripts/slurm/submit.sh, requeues one task mid-run, waits for the merge job and compares
# the merged folder with a single-machine run: runs.csv identical but for wall_s, summary.json
# identical. Then a merge job over an incomplete set of shards must fail and name the shard.
# The daemons are stopped by their PIDs on every exit. Where the cluster cannot start, the test
# says why (with the daemons' logs) and fails.
#   usage: slurm_cluster.sh SOURCE_DIR BUILD_DIR WORK_DIR       (as root; slurm-wlm and munge)
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) work=$3
spec="$src/tests/campaign_slurm.toml"
shards=3
budget_s=200  # every wait below ends by then; ctest's TIMEOUT is above it
deadline=$((SECONDS + budget_s))

fail() {
  echo "slurm_cluster: FAIL: $*" >&2
  exit 1
}
[ "$(id -u)" -eq 0 ] || fail "needs root (slurmd starts the jobs as the submitting user); run the suite as root"
for tool in munged mungekey munge unmunge slurmctld slurmd sbatch scontrol squeue sinfo scancel python3 cmake; do
  command -v "$tool" > /dev/null || fail "'$tool' not found: install slurm-wlm and munge (scripts/install-deps.sh)"
done

rm -rf "$work" && mkdir -p "$work"
work=$(cd "$work" && pwd)
mkdir -p "$work"/{state,spool,log,run}
# munged wants every folder above its socket searchable by all (and not writable by others): in
# a build tree under e.g. /root (mode 700) its files go to a fresh folder in /tmp instead.
munge_dir="$work/munge" munge_tmp=""
chmod 755 "$work"
d=$work
while [ "$d" != / ]; do
  d=$(dirname "$d")
  mode=$(stat -c %A "$d")
  case "${mode:9:1}" in x | t) continue ;; esac
  munge_tmp=$(mktemp -d /tmp/ttsep-slurm-munge.XXXXXX)
  chmod 755 "$munge_tmp"
  munge_dir=$munge_tmp
  echo "munge's socket and key in $munge_dir: $d ($mode) is not searchable by all"
  break
done
mkdir -p "$munge_dir"
# Where even /tmp's ancestors are not searchable by all (a chroot whose root folder is mode 700,
# as mktemp makes it), munged refuses its socket unless forced. Every client here runs as root
# (SlurmUser=root), so nobody else needs to reach it; --force turns that refusal into a warning.
munge_force=()
d=$munge_dir
while [ "$d" != / ]; do
  d=$(dirname "$d")
  mode=$(stat -c %A "$d")
  case "${mode:9:1}" in x | t) continue ;; esac
  munge_force=(--force)
  echo "munged runs with --force: $d ($mode) above its socket is not searchable by all"
  break
done

pids=() names=()
dump_logs() {
  for f in "$work"/log/*; do
    [ -s "$f" ] || continue
    echo "--- tail of $f ---" >&2
    tail -n 25 "$f" >&2
  done
}
cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ] && ((${#pids[@]} > 1)); then
    if ((rc != 0)); then
      echo "--- the cluster's jobs at the failure ---" >&2
      timeout 5 scontrol -o show job >&2 || true
    fi
    timeout 10 scancel --full --user=root > /dev/null 2>&1 || true
    for _ in $(seq 50); do
      [ -z "$(timeout 5 squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.1
    done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  ((rc == 0)) || dump_logs
  [ -z "$munge_tmp" ] || rm -rf "$munge_tmp"
  exit "$rc"
}
trap cleanup EXIT

# wait_for SECONDS WHAT COMMAND...: polls COMMAND until it succeeds; never past the deadline.
wait_for() {
  local limit=$((SECONDS + $1)) what=$2
  shift 2
  ((limit < deadline)) || limit=$deadline
  until "$@"; do
    ((SECONDS < limit)) || fail "timed out waiting for $what"
    sleep 0.1
  done
}

# --- ttsep as a user installs it, called by name in the jobs ---
cmake --install "$build" --prefix "$work/prefix" > "$work/log/install.txt"
export PATH="$work/prefix/bin:$PATH"
unset TTSEP
[ "$(command -v ttsep)" = "$work/prefix/bin/ttsep" ] || fail "the installed ttsep is not first on PATH"

# --- munge, with a key and socket of its own ---
mungekey --create --keyfile="$munge_dir/munge.key" > /dev/null 2>&1 ||
  { dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 2> /dev/null && chmod 400 "$munge_dir/munge.key"; }
socket="$munge_dir/munge.socket"
munged --foreground "${munge_force[@]}" --key-file="$munge_dir/munge.key" --socket="$socket" --pid-file="$work/run/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$munge_dir/munged.seed" > "$work/log/munged.out" 2>&1 &
pids+=($!) names+=(munged)
munge_works() { munge -n -S "$socket" 2> /dev/null | unmunge -S "$socket" > /dev/null 2>&1; }
wait_for 15 "munged to answer on $socket" munge_works

# --- slurm.conf: every path in $work, unprivileged free ports, this host as the one node ---
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" << EOF
ClusterName=ttseptest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=ttsep Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
# Slurm 22.05's slurmd initialises its cgroup plugin even when nothing uses cgroups (linuxproc,
# task/none), and fails where /sys/fs/cgroup is not mounted (a chroot). Point it at an empty
# folder of the test's own: the cluster never touches the host's cgroups, and starts either way.
mkdir -p "$work/cgroup"
cat > "$work/cgroup.conf" << EOF
CgroupPlugin=cgroup/v1
CgroupMountpoint=$work/cgroup
CgroupAutomount=no
EOF
slurmctld -D -i -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
pids+=($!) names+=(slurmctld)
slurmd -D -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 &
pids+=($!) names+=(slurmd)
node_idle() {
  for i in "${!pids[@]}"; do
    kill -0 "${pids[i]}" 2> /dev/null || fail "${names[i]} (pid ${pids[i]}) exited at start; see its log below"
  done
  [ "$(timeout 5 sinfo -h -n "$host" -o %t 2> /dev/null)" = "idle" ]
}
wait_for 40 "node $host to be idle (slurmctld port $ctld_port, slurmd port $slurmd_port)" node_idle
echo "cluster up: node $host, $cpus CPUs, slurmctld on port $ctld_port (${SECONDS} s)"

# --- the single-machine run to compare with (exit 1: the spec has infeasible jobs) ---
rc=0
ttsep campaign "$spec" --no-lcm --threads "$cpus" --out "$work/single" > "$work/single.log" 2>&1 || rc=$?
[ "$rc" -eq 1 ] || { cat "$work/single.log"; fail "single-machine campaign exited $rc, expected 1 (infeasible jobs)"; }

# --- the recipe: submit.sh, one task requeued mid-run, wait for the merge job ---
out="$work/cluster"
"$src/scripts/slurm/submit.sh" "$spec" --shards "$shards" --out "$out" --cpus 1 > "$work/submit.log" ||
  { cat "$work/submit.log"; fail "submit.sh failed"; }
cat "$work/submit.log"
array=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' "$work/submit.log")
merge=$(sed -n 's/^merge job \([0-9]*\):.*/\1/p' "$work/submit.log")
[ -n "$array" ] && [ -n "$merge" ] || fail "submit.sh printed no job ids"

field() {  # field JOB NAME: a field of `scontrol show job`, e.g. JobState
  timeout 5 scontrol -o show job "$1" 2> /dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1
}
victim=2 victim_dir="$out.shards/2"
in_shard=$(python3 -c "print(len([k for k in range($(($(wc -l < "$work/single/runs.csv") - 1))) if k % $shards + 1 == $victim]))")
records() { find "$victim_dir/jobs" -name '*.json' 2> /dev/null | wc -l; }
# Two records: the shard's infeasible job (at once) and a first real one; four remain to run.
victim_mid_run() { [ "$(records)" -ge 2 ] && [ "$(field "${array}_$victim" JobState)" = RUNNING ]; }
wait_for 60 "task $victim to finish two jobs" victim_mid_run
# Freeze the task's ttsep (SIGSTOP) before asking Slurm to requeue it: a fast shard would
# otherwise finish its remaining jobs while scontrol and slurmd act, and the requeue would no
# longer land mid-run. The requeue kills the stopped process as it would a running one.
victim_pid=$(pgrep -f -- "campaign .* --out $victim_dir( |\$)" | head -n 1) ||
  fail "no ttsep process of task $victim found"
kill -STOP "$victim_pid" || fail "could not stop task $victim's ttsep (pid $victim_pid)"
before=$(records)
((before < in_shard)) || fail "task $victim finished its shard before it could be stopped"
timeout 10 scontrol requeue "${array}_$victim" || fail "scontrol requeue ${array}_$victim failed"
echo "requeued task $victim after $before finished jobs"
# A requeued job waits two minutes before it may start again: once it is pending (after its
# killed run has completed), let it start at once.
victim_id=$(field "${array}_$victim" JobId)
victim_restarted() {
  case "$(field "$victim_id" JobState)" in
    PENDING)
      timeout 5 scontrol update jobid="$victim_id" StartTime=now > /dev/null 2>&1 || true
      return 1
      ;;
    RUNNING | COMPLETED | FAILED) [ "$(field "$victim_id" Restarts)" -ge 1 ] ;;
    *) return 1 ;;
  esac
}
wait_for 60 "the requeued task $victim_id to start again" victim_restarted

merge_done() {
  case "$(field "$merge" JobState)" in
    COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE) return 0 ;;
    *) return 1 ;;
  esac
}
wait_for 150 "merge job $merge to end" merge_done
logs="$out.shards/logs"
for f in "$logs"/*; do echo "--- $f"; cat "$f"; done
state=$(field "$merge" JobState) code=$(field "$merge" ExitCode)
[ "$state" = COMPLETED ] && [ "$code" = "0:0" ] || fail "merge job $merge ended $state with exit code $code"

# The array really had a task that exited 1 (so afterok would never have run the merge).
exit_one=0
for i in $(seq "$shards"); do
  c=$(field "${array}_$i" ExitCode)
  echo "task $i: $(field "${array}_$i" JobState), exit code $c, restarts $(field "${array}_$i" Restarts)"
  [ "$c" = "1:0" ] && exit_one=$((exit_one + 1))
done
((exit_one >= 1)) || fail "no array task exited 1; the test spec should have infeasible jobs in some shards"
# The requeued task ran twice and its second run kept the jobs its first one had finished.
[ "$(field "${array}_$victim" Restarts)" = 1 ] || fail "task $victim was not restarted once"
log="$logs/task-${array}_$victim.out"
[ "$(grep -c '^ttsep-campaign: task' "$log")" -eq 2 ] || fail "$log does not show two runs of task $victim"
resumed=$(grep -o '[0-9]* resumed' "$log" | tail -n 1 | cut -d' ' -f1)
[ -n "$resumed" ] && ((resumed >= before && resumed < in_shard)) ||
  fail "the requeued task resumed ${resumed:-no} jobs; expected $before..$((in_shard - 1)) of its $in_shard"
echo "task $victim: requeued after $before jobs, its second run resumed $resumed of $in_shard"

# --- the merged folder equals the single-machine run ---
mask() {
  python3 - "$1" << 'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline='')))
w = rows[0].index('wall_s')
for r in rows:
    r[w] = '-'
    print(','.join(r))
PY
}
diff <(mask "$work/single/runs.csv") <(mask "$out/runs.csv") || fail "runs.csv differs from the single-machine run"
cmp "$work/single/summary.json" "$out/summary.json" || fail "summary.json differs from the single-machine run"
echo "merged folder = single-machine run ($(($(wc -l < "$out/runs.csv") - 1)) rows)"

# --- a merge job over incomplete shards fails and names what is missing ---
partial="$work/partial"
mkdir -p "$partial.shards"
cp -r "$out.shards/1" "$out.shards/3" "$partial.shards/"
rc=0
timeout $((deadline - SECONDS > 5 ? deadline - SECONDS : 5)) \
  sbatch --wait --quiet --output="$work/partial-merge.out" "$src/scripts/slurm/campaign-merge.sbatch" \
  "$partial" "$partial.shards" "$shards" || rc=$?
cat "$work/partial-merge.out"
[ "$rc" -ne 0 ] || fail "the merge job over shards 1 and 3 of 3 succeeded"
grep -q "shard 2/$shards is not among the folders given" "$work/partial-merge.out" ||
  fail "the failed merge job does not name the missing shard 2/$shards"
[ ! -e "$partial/runs.csv" ] || fail "the failed merge wrote $partial/runs.csv"
echo "slurm_cluster: OK (${SECONDS} s)"
