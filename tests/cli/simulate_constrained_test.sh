#!/usr/bin/env bash
# kanegen simulate on a constrained model: the coordinates set (the bicycle's roll and steer) are
# kept and the dependent one (its pitch) solved from the configuration constraint, the same pitch
# as kanegen linearize solves (independent of the simulation: GiNaC's Newton at 40 digits).
#   simulate_constrained_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
model=$src/examples/bicycle/whipple.toml
"$kanegen" simulate "$model" --t-end 0.01 --dt 0.01 --set phi=0.2 delta=0.3 --out "$work/out.csv" > /dev/null
echo '{"q": {"phi": 0.2, "delta": 0.3}}' > "$work/at.json"
"$kanegen" linearize "$model" --at "$work/at.json" -o "$work/lin.json"
python3 - "$work/out.csv" "$work/lin.json" <<'PY'
import csv, json, sys
row = next(csv.DictReader(open(sys.argv[1])))
pitch = json.load(open(sys.argv[2]))["operating_point"]["q"]["theta"]
assert float(row["phi"]) == 0.2 and float(row["delta"]) == 0.3, row
assert abs(pitch) > 1e-3, pitch  # leaning and steering pitch the frame
assert abs(float(row["theta"]) - pitch) < 1e-12, (row["theta"], pitch)
print(f"simulate: the pitch solved at roll 0.2, steer 0.3 is {pitch:.15f}, as linearize's")
PY
