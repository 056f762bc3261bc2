#!/usr/bin/env bash
# The hopper twin experiment as a test (examples/match/hopper_twin): the match brings the score from
# 4 % to below 1 % and recovers the hidden numbers within tolerances; the same match killed with
# SIGKILL after a few rounds and resumed ends with exactly the uninterrupted result; so does a run
# with the same seed and islands (thread timing does not enter); a match with nothing left to vary
# is refused at its file:line:col.
#   hopper_twin_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
twin=$src/examples/match/hopper_twin
"$twin/run" "$work/a" "$kanegen" --quiet > "$work/a.log"
cat "$work/a.log" | tail -8
python3 - "$work/a/match/score.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
v = s["trials"]["twin"]["values"]
assert s["fitted_mean"] <= 1.0, f"score {s['fitted_mean']} > 1 %"
tol = {"initial.com_velocity.y": (-2.30, 0.03), "contact_group.forefoot.k1": (4.0e4, 0.25 * 4.0e4),
       "activation.knee_extensor.a1": (0.85, 0.05), "activation.knee_extensor.ts1": (0.035, 0.005),
       "activation.hip_extensor.a1": (0.75, 0.05), "activation.ankle_plantar_flexor.a0": (0.40, 0.03)}
for n, (t, d) in tol.items():
    assert abs(v[n] - t) <= d, f"{n}: {v[n]} not within {d} of the truth {t}"
print("twin: score", s["fitted_mean"], "- every number within its tolerance of the truth")
PY
# killed after round 5, resumed
match=(match "$twin/match.toml" --match-set "trial.twin.recording=$work/a/recording")
"$kanegen" "${match[@]}" -o "$work/b" > "$work/b.log" 2>&1 &
pid=$!
for _ in $(seq 1 3000); do
  grep -q "^round    5:" "$work/b.log" 2>/dev/null && break
  sleep 0.01
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
grep -q "^round    5:" "$work/b.log" || { echo "the run ended before round 5"; cat "$work/b.log"; exit 1; }
if grep -q "best score" "$work/b.log"; then echo "the run finished before it was killed"; exit 1; fi
killed_at=$(grep -c "^round" "$work/b.log")
"$kanegen" "${match[@]}" -o "$work/b" --resume --quiet > "$work/b2.log"
# the same seed and islands again, uninterrupted
"$kanegen" "${match[@]}" -o "$work/c" --quiet > /dev/null
python3 - "$work/a/match/score.json" "$work/b/score.json" "$work/c/score.json" "$killed_at" <<'PY'
import json, sys
a, b, c = (json.load(open(p)) for p in sys.argv[1:4])
for name, other in (("killed and resumed", b), ("run again", c)):
    assert other["fitted_mean"] == a["fitted_mean"], f"{name}: {other['fitted_mean']} != {a['fitted_mean']}"
    assert other["trials"]["twin"]["values"] == a["trials"]["twin"]["values"], f"{name}: other values"
    assert other["simulations"] == a["simulations"], f"{name}: {other['simulations']} simulations"
print(f"killed after {sys.argv[4]} rounds and resumed: the same best ({a['fitted_mean']}) and values; so is a second run")
PY
# a match with nothing left to vary is refused at its parameter list, not by the optimiser
python3 - "$twin/match.toml" "$work/nothing.toml" <<'PY'
import json, sys, tomllib
names = [p["name"] for p in tomllib.load(open(sys.argv[1], "rb"))["parameter"]]
open(sys.argv[2], "w").write(f'format = "kanegen.match/1"\ninclude = ["{sys.argv[1]}"]\n\n[remove]\nparameter = {json.dumps(names)}\n')
PY
if "$kanegen" match "$work/nothing.toml" --match-set "trial.twin.recording=$work/a/recording" -o "$work/nothing" 2> "$work/nothing.log"; then
  echo "a match with nothing to vary was run"; exit 1
fi
grep -q "\.toml:[0-9]*:[0-9]*: no \[\[parameter\]\] is left to vary" "$work/nothing.log" || { cat "$work/nothing.log"; exit 1; }
echo "a match with nothing to vary: $(cat "$work/nothing.log")"
