#!/usr/bin/env bash
# The thesis twin experiment, short version (examples/match/twin/match_small.toml): the compliant
# drop jump's three touchdown velocities and three stiffnesses hidden, fitted in 200 simulations of
# CMA-ES and 120 of the least-squares polish with the thesis score; the score falls at least
# fourfold to under 1 % (the truth itself scores 0.22 %: the recording's noise) and the velocities
# come back within 0.01 m/s (vy 0.03) and 0.02 rad/s.
#   thesis_twin_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
twin=$src/examples/match/twin
rm -rf "$work"; mkdir -p "$work"
"$kanegen" synthesize "$twin/truth.toml" "$twin/synthesis.toml" -o "$work/recording" > /dev/null
"$kanegen" run "$twin/truth.toml" -o "$work/truth_run" > /dev/null
jump=$(python3 -c "import json; print(json.load(open('$work/truth_run/summary.json'))['jump_height_m'])")
sets=(--match-set "trial.twin.recording=$work/recording" --match-set "scalars.jump_height_m=$jump")
"$kanegen" score "$twin/match_small.toml" "${sets[@]}" > "$work/start.json"
"$kanegen" match "$twin/match_small.toml" -o "$work/match" "${sets[@]}" --quiet
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
start = json.load(open(f"{w}/start.json"))["twin"]["total"]
best = json.load(open(f"{w}/match/score.json"))
v = best["trials"]["twin"]["values"]
print(f"thesis twin (short): score {start:.3f} % -> {best['fitted_mean']:.3f} % in {best['simulations']} simulations; "
      f"vx {v['initial.com_velocity.x']:.4f} (0.70), vy {v['initial.com_velocity.y']:.4f} (-3.30), "
      f"u3 {v['initial.speeds.u3']:.4f} (-0.45), toe/MTP k1 {v['contact_group.toe_mtp.k1']:.4g} (4e4), "
      f"heel k1 {v['contact_group.heel.k1']:.4g} (1.3e5), knee {v['model.ks11']:.4g} (2e10)")
assert best["fitted_mean"] < start / 4 and best["fitted_mean"] < 1.0, "the score did not fall fourfold to under 1 %"
assert abs(v["initial.com_velocity.x"] - 0.70) < 0.01 and abs(v["initial.com_velocity.y"] + 3.30) < 0.03
assert abs(v["initial.speeds.u3"] + 0.45) < 0.02
assert best["simulations"] <= 200 + 16 + 120, best["simulations"]
PY
