#!/usr/bin/env bash
# kanegen match on MPI ranks (loopback): the hopper twin match on 2 and on 3 ranks gives exactly the
# threads' result (same seed, same islands); on 3 ranks with one worker failing its first island,
# the failure is reported, the island done by another rank, and the result is still the same. The
# same when a worker process dies (SIGKILL) on its first island, under mpirun --enable-recovery:
# on 3 ranks the other worker does its work, on 2 ranks rank 0 does it; and when a worker stalls,
# silent, long enough to be taken for dead and then comes back, or for good (hung): the job still
# ends, same result.
# Each run has its own time limit; a run that does not end is named, with what it printed. A machine
# whose OpenMPI does not survive a dead process (the probe) skips the dying and stalling cases (77).
#   mpi_test.sh KANEGEN SOURCE_DIR WORK_DIR RECOVERY_PROBE
set -euo pipefail
kanegen=$1 src=$2 work=$3 probe=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
rm -rf "$work"; mkdir -p "$work"
twin=$src/examples/match/hopper_twin
"$kanegen" synthesize "$twin/truth.toml" "$twin/synthesis.toml" -o "$work/recording" > /dev/null
match=(match "$twin/match.toml" --match-set "trial.twin.recording=$work/recording" --budget 300 --quiet)

# run NAME SECONDS COMMAND...: the command, its output in $work/NAME.log, within the time limit
run() {
  local name=$1 limit=$2; shift 2
  local start=$SECONDS rc=0
  timeout -k 10 "$limit" "$@" > "$work/$name.log" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ]; then
    [ "$rc" -eq 124 ] && echo "$name: did not end within $limit s" || echo "$name: exit code $rc"
    [ -f "$work/$name/score.json" ] && echo "$name: rank 0 had written score.json"
    cat "$work/$name.log"; exit 1
  fi
  echo "$name: $((SECONDS - start)) s"
}
expect() {  # expect NAME PATTERN: the run's output reports it
  grep -q "$2" "$work/$1.log" || { echo "$1: '$2' was not reported:"; cat "$work/$1.log"; exit 1; }
}
same_as_threads() {  # same_as_threads NAME...: score.json's best as the threads'
  python3 - "$work" "$@" <<'PY'
import json, sys
w = sys.argv[1]
t = json.load(open(f"{w}/threads/score.json"))
for run in sys.argv[2:]:
    m = json.load(open(f"{w}/{run}/score.json"))
    assert m["fitted_mean"] == t["fitted_mean"], f"{run}: {m['fitted_mean']} != {t['fitted_mean']}"
    assert m["trials"]["twin"]["values"] == t["trials"]["twin"]["values"], f"{run}: other values"
print(" = ".join(sys.argv[2:]), "= threads: best", t["fitted_mean"])
PY
}

run threads 120 "$kanegen" "${match[@]}" -o "$work/threads"
run mpi2 120 mpirun -n 2 --oversubscribe "$kanegen" "${match[@]}" -o "$work/mpi2" --mpi
run mpi3 120 env KANEGEN_MPI_FAIL_ONCE=2 mpirun -n 3 --oversubscribe -x KANEGEN_MPI_FAIL_ONCE "$kanegen" "${match[@]}" \
  -o "$work/mpi3" --mpi
expect mpi3 "rank 2 failed island"
same_as_threads mpi2 mpi3

if ! timeout -k 5 30 mpirun --enable-recovery -n 2 --oversubscribe "$probe" > "$work/probe.log" 2>&1; then
  echo "this machine's OpenMPI does not end a job under mpirun --enable-recovery after one of its processes"
  echo "died (a two-rank MPI program, rank 1 killed, did not end in 30 s); the dying and stalling cases skipped:"
  cat "$work/probe.log"; exit 77
fi
for n in 3 2; do
  run die$n 120 env KANEGEN_MPI_DIE_ONCE=$((n - 1)) mpirun --enable-recovery -n $n --oversubscribe -x KANEGEN_MPI_DIE_ONCE \
    "$kanegen" "${match[@]}" -o "$work/die$n" --mpi --mpi-silence 5
  expect die$n "rank $((n - 1)) silent for .* taken for dead"
  # silent for 4 s, taken for dead after 3, then back while rank 0 still runs (its late result dropped)
  run stall$n 120 env KANEGEN_MPI_STALL_ONCE=1:4 mpirun --enable-recovery -n $n --oversubscribe -x KANEGEN_MPI_STALL_ONCE \
    "$kanegen" "${match[@]}" -o "$work/stall$n" --mpi --mpi-silence 3
  expect stall$n "rank 1 silent for .* taken for dead"
  # silent for good (alive, hung): the outputs written, the job is ended all the same
  run hang$n 120 env KANEGEN_MPI_STALL_ONCE=1:100000 mpirun --enable-recovery -n $n --oversubscribe -x KANEGEN_MPI_STALL_ONCE \
    "$kanegen" "${match[@]}" -o "$work/hang$n" --mpi --mpi-silence 3
  expect hang$n "rank 1 did not end; the outputs are written, and the job is ended with MPI_Abort (exit code 0)"
done
same_as_threads die3 die2 stall3 stall2 hang3 hang2
