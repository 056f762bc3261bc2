#!/usr/bin/env bash
# kanegen as a package: installed into a prefix, the prefix moved (relocatable), a separate project
# built against it (find_package(kanegen), kanegen_add_model with the installed generator), its
# program's dynamics compared with the installed `kanegen eval` of the same model and state.
#   install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
mv "$work/prefix" "$work/moved"
model=$src/models/double_pendulum/double_pendulum.toml
cmake -S "$src/tests/install/project" -B "$work/project" -DCMAKE_PREFIX_PATH="$work/moved" \
  -DKANEGEN_TEST_MODEL="$model" > "$work/configure.log"
cmake --build "$work/project" > "$work/build.log"
"$work/project/user" > "$work/user.json"
printf '{"q": {"q1": 0.3, "q2": -0.5}, "u": {"u1": 0.2, "u2": 0.1}}\n' > "$work/state.json"
KANEGEN_CACHE_DIR="$work/cache" "$work/moved/bin/kanegen" eval "$model" --state "$work/state.json" > "$work/eval.json"
python3 - "$work/user.json" "$work/eval.json" <<'PY'
import json, sys
user, ev = (json.load(open(f)) for f in sys.argv[1:3])
flat = [x for row in ev["mass_matrix"] for x in row]
for name, a, b in (("mass_matrix", user["mass_matrix"], flat), ("forcing", user["forcing"], ev["forcing"]),
                   ("udot", user["udot"], ev["udot"])):
    assert len(a) == len(b) and all(abs(x - y) <= 1e-14 * max(1.0, abs(y)) for x, y in zip(a, b)), (name, a, b)
print(f"installed package: the user's program and kanegen eval agree (udot {user['udot']})")
PY
