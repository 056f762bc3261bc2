#!/usr/bin/env bash
# kanegen linearize: the mass-spring-damper about rest (A = [[0, 1], [-k/m, -c/m]], M = m, C = c,
# K = k, H = 1, eigenvalues of s^2 m + c s + k), the output file written whole, and a bad
# operating point named.
#   linearize_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
model=$src/models/mass_spring_damper/mass_spring_damper.toml
echo '{"q": {"x": 0.2}, "parameters": {"m": 2.0, "k": 50.0, "c": 3.0}}' > "$work/at.json"
"$kanegen" linearize "$model" --at "$work/at.json" -o "$work/lin.json"
python3 - "$work/lin.json" <<'PY'
import cmath, json, sys
d = json.load(open(sys.argv[1]))
m, k, c = 2.0, 50.0, 3.0
assert d["state_names"] == ["x", "v"], d["state_names"]
close = lambda a, b: abs(a - b) < 1e-12 * (1 + abs(b))
assert close(d["A"][1][0], -k / m) and close(d["A"][1][1], -c / m) and d["A"][0] == [0, 1], d["A"]
assert close(d["M"][0][0], m) and close(d["C"][0][0], c) and close(d["K"][0][0], k), (d["M"], d["C"], d["K"])
s = (-c + cmath.sqrt(c * c - 4 * m * k)) / (2 * m)
ev = [complex(*e) for e in d["eigenvalues"]]
assert any(abs(e - s) < 1e-12 for e in ev) and any(abs(e - s.conjugate()) < 1e-12 for e in ev), ev
for key in ("B", "H", "operating_point", "seconds"):
    assert key in d, key
print("linearize: mass-spring-damper A, M, C, K and eigenvalues equal the closed form")
PY
expect_error() {  # MESSAGE_PART JSON
  local part=$1
  echo "$2" > "$work/bad.json"
  if "$kanegen" linearize "$model" --at "$work/bad.json" -o "$work/bad_out.json" 2> "$work/bad.log"; then
    echo "no error for $2"; exit 1
  fi
  grep -qF -e "$part" "$work/bad.log" || { echo "message lacks '$part':"; cat "$work/bad.log"; exit 1; }
  if [ -e "$work/bad_out.json" ]; then echo "an output file after an error"; exit 1; fi
}
expect_error "\"q\": the model has no coordinate 'y'" '{"q": {"y": 1}}'
expect_error "unknown key \"state\"" '{"state": {}}'
expect_error "not valid JSON" '{"q": '
echo "linearize: bad operating points named, no output written"
