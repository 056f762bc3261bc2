#!/usr/bin/env bash
# kanegen simulate --input: a force ramp F = 6 t N read from a CSV (linear between rows, so exact),
# held at its last value after the table, drives a free 2 kg block: x = t^3 / 2 up to 1 s, then
# x = 1/2 + 3/2 (t - 1) + 3/2 (t - 1)^2. Bad --input arguments name what is wrong.
#   input_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
model=$src/models/mass_spring_damper/mass_spring_damper.toml
printf 'time,force\n0,0\n1,6\n' > "$work/ramp.csv"
"$kanegen" simulate "$model" --t-end 1.5 --dt 0.5 --rtol 1e-10 --atol 1e-12 --set k=0 c=0 x=0 \
  --input "F_ext=$work/ramp.csv:force" --out "$work/out.csv" > /dev/null
python3 - "$work/out.csv" <<'PY'
import csv, sys
rows = {round(float(r["time"]), 9): r for r in csv.DictReader(open(sys.argv[1]))}
def x(t): return t**3 / 2 if t <= 1 else 0.5 + 1.5 * (t - 1) + 1.5 * (t - 1)**2
def v(t): return 1.5 * t**2 if t <= 1 else 1.5 + 3 * (t - 1)
for t in (0.5, 1.0, 1.5):
    got_x, got_v = float(rows[t]["x"]), float(rows[t]["v"])
    assert abs(got_x - x(t)) < 1e-7 and abs(got_v - v(t)) < 1e-7, (t, got_x, x(t), got_v, v(t))
print("ramp input: x and v equal the closed form to 1e-7")
PY
expect_error() {  # MESSAGE_PART ARGS...
  local part=$1
  shift
  if "$kanegen" simulate "$model" --t-end 0.1 --out "$work/bad.csv" "$@" 2> "$work/bad.log"; then echo "no error for $*"; exit 1; fi
  grep -qF -e "$part" "$work/bad.log" || { echo "message lacks '$part':"; cat "$work/bad.log"; exit 1; }
}
expect_error "no column 'F_ext' (columns: time, force)" --input "F_ext=$work/ramp.csv"
expect_error "--input 'F=$work/ramp.csv:force': model 'mass_spring_damper' has no input 'F'" --input "F=$work/ramp.csv:force"
expect_error "$work/none.csv: cannot open file" --input "F_ext=$work/none.csv"
printf 'time,force\n0,0\n0.5,1\n0.4,2\n' > "$work/back.csv"
expect_error "$work/back.csv:4: time 0.4 does not increase" --input "F_ext=$work/back.csv:force"
echo "time-varying inputs: closed form matched, bad arguments named"
