#!/usr/bin/env bash
# kanegen match on MPI ranks (loopback): the hopper twin match on 2 and on 3 ranks gives exactly the
# threads' result (same seed, same islands); on 3 ranks with one worker failing its first island,
# the failure is reported, the island done by another rank, and the result is still the same. The
# same when a worker process dies (SIGKILL) on its first island, under mpirun --enable-recovery:
# on 3 ranks the other worker does its work, on 2 ranks rank 0 does it.
#   mpi_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
rm -rf "$work"; mkdir -p "$work"
twin=$src/examples/match/hopper_twin
"$kanegen" synthesize "$twin/truth.toml" "$twin/synthesis.toml" -o "$work/recording" > /dev/null
match=(match "$twin/match.toml" --match-set "trial.twin.recording=$work/recording" --budget 300 --quiet)
"$kanegen" "${match[@]}" -o "$work/threads" > /dev/null
mpirun -n 2 --oversubscribe "$kanegen" "${match[@]}" -o "$work/mpi2" --mpi > /dev/null
KANEGEN_MPI_FAIL_ONCE=2 mpirun -n 3 --oversubscribe -x KANEGEN_MPI_FAIL_ONCE "$kanegen" "${match[@]}" -o "$work/mpi3" --mpi \
  > /dev/null 2> "$work/mpi3.err"
grep -q "rank 2 failed island" "$work/mpi3.err" || { echo "the injected failure was not reported:"; cat "$work/mpi3.err"; exit 1; }
for n in 3 2; do
  KANEGEN_MPI_DIE_ONCE=$((n - 1)) mpirun --enable-recovery -n $n --oversubscribe -x KANEGEN_MPI_DIE_ONCE "$kanegen" \
    "${match[@]}" -o "$work/die$n" --mpi --mpi-silence 5 > /dev/null 2> "$work/die$n.err"
  grep -q "rank $((n - 1)) silent for .* taken for dead" "$work/die$n.err" \
    || { echo "the dead worker was not reported ($n ranks):"; cat "$work/die$n.err"; exit 1; }
done
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
t = json.load(open(f"{w}/threads/score.json"))
for run in ("mpi2", "mpi3", "die3", "die2"):
    m = json.load(open(f"{w}/{run}/score.json"))
    assert m["fitted_mean"] == t["fitted_mean"], f"{run}: {m['fitted_mean']} != {t['fitted_mean']}"
    assert m["trials"]["twin"]["values"] == t["trials"]["twin"]["values"], f"{run}: other values"
print("MPI on 2 and 3 ranks (a worker failing once, a worker dying) = threads: best", t["fitted_mean"])
PY
