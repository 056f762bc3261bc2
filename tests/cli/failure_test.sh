#!/usr/bin/env bash
# kanegen simulate when the simulation fails: the message names the cause in the model's terms (a
# derivative that is not finite; the state with the largest local error when the steps collapse),
# the samples computed are kept as OUT.incomplete.csv, and OUT.csv is not written; kanegen run
# keeps its time series as timeseries.incomplete.csv.
#   failure_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
expect_failure() {  # NAME MESSAGE_PART SIMULATE_ARGS...
  local name=$1 part=$2
  shift 2
  if "$kanegen" simulate "$@" --out "$work/$name.csv" 2> "$work/$name.log"; then echo "$name: the run did not fail"; exit 1; fi
  grep -qF "$part" "$work/$name.log" || { echo "$name: message lacks '$part':"; cat "$work/$name.log"; exit 1; }
  [ ! -e "$work/$name.csv" ] || { echo "$name: the complete-run file was written"; exit 1; }
  [ "$(head -1 "$work/$name.incomplete.csv" | cut -d, -f1)" = time ] || { echo "$name: no incomplete CSV"; exit 1; }
  grep -qF "in $work/$name.incomplete.csv" "$work/$name.log" || { cat "$work/$name.log"; exit 1; }
}
expect_failure nan_gravity "u1' is not finite at t = 0 (an input, a parameter or the state is not finite)" \
  "$src/models/pendulum/pendulum.toml" --t-end 1 --set g=nan
expect_failure stiff_adams "CV_TOO_MUCH_WORK" "$src/models/mass_spring_damper/mass_spring_damper.toml" --t-end 1 \
  --set k=1e15 --method adams --rtol 1e-12 --atol 1e-14
grep -qE "the largest local error is in (x|v) " "$work/stiff_adams.log" || { cat "$work/stiff_adams.log"; exit 1; }
# a scenario run that fails keeps its time series as timeseries.incomplete.csv, and nothing else
if "$kanegen" run "$src/examples/thesis/drop_jump.toml" -o "$work/run" --set integrator.max_steps=30 2> "$work/run.log"; then
  echo "run: did not fail"; exit 1
fi
grep -qF "CV_TOO_MUCH_WORK" "$work/run.log" && grep -qF "the largest local error is in" "$work/run.log" \
  && grep -qF "in $work/run/timeseries.incomplete.csv" "$work/run.log" || { cat "$work/run.log"; exit 1; }
[ "$(ls "$work/run")" = timeseries.incomplete.csv ] || { echo "run wrote: $(ls "$work/run")"; exit 1; }
[ "$(head -1 "$work/run/timeseries.incomplete.csv" | cut -d, -f1)" = time_s ] || exit 1
echo "failed simulations: causes named, samples kept as .incomplete.csv"
