#!/usr/bin/env bash
# kanegen cache: list shows the libraries, the model files' records and leftovers; clean removes
# libraries and records unused for the given days and every leftover of an unfinished compile,
# --all everything; a model loaded from the cache counts as used. A model loaded from its record
# gives the derivation's numbers, and an edit to any file the model includes is seen.
#   cache_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work/cache"; chmod 700 "$work/cache"
export KANEGEN_CACHE_DIR=$work/cache
printf '{"q": {"q1": 0.1}}\n' > "$work/state.json"
"$kanegen" eval "$src/models/pendulum/pendulum.toml" --state "$work/state.json" > /dev/null   # compiles pendulum
used=$(ls "$work/cache"/pendulum-*.so)
touch -d '40 days ago' "$used" "$work/cache/old-0123456789abcdef.so"
"$kanegen" eval "$src/models/pendulum/pendulum.toml" --state "$work/state.json" > /dev/null   # loads it: used now
touch "$work/cache/fresh-fedcba9876543210.so" "$work/cache/half-0123.4567.cpp"
"$kanegen" cache list > "$work/list.txt"
grep -q "half-0123.4567.cpp .*left by an unfinished compile" "$work/list.txt" || { cat "$work/list.txt"; exit 1; }
grep -q "old-0123456789abcdef.so .*used 40.0 days ago" "$work/list.txt" || { cat "$work/list.txt"; exit 1; }
grep -q "^record-[0-9a-f]*.json .*record of a model file, used 0.0 days ago" "$work/list.txt" || { cat "$work/list.txt"; exit 1; }
record=$(ls "$work/cache"/record-*.json)
"$kanegen" cache clean --unused-days 30 > /dev/null
left=$(cd "$work/cache" && ls | sort | tr '\n' ' ')
want=$(printf '%s\n' "$(basename "$used")" "$(basename "$record")" fresh-fedcba9876543210.so | sort | tr '\n' ' ')
[ "$left" = "$want" ] || { echo "after clean: $left (expected $want)"; exit 1; }
"$kanegen" cache clean --all > /dev/null
[ -z "$(ls "$work/cache")" ] || { echo "after clean --all: $(ls "$work/cache")"; exit 1; }
# a parameter's default and the initial state are data: changing them compiles nothing, and the
# loaded model has the new values (u1' = -(g / l) sin q1 for the point pendulum)
model=$work/pendulum.toml
cp "$src/models/pendulum/pendulum.toml" "$model"
printf '{}\n' > "$work/empty.json"
"$kanegen" eval "$model" --state "$work/empty.json" > "$work/before.json"
sed -i 's/^value = 9.81$/value = 4.0/; s/^initial = 0.*$/initial = 0.3/' "$model"
"$kanegen" eval "$model" --state "$work/state.json" > "$work/after.json"
[ "$(ls "$work/cache" | grep -c '\.so$')" = 1 ] || { echo "a changed default compiled again: $(ls "$work/cache")"; exit 1; }
udot=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["udot"][0])' "$work/after.json")
python3 -c 'import math,sys; u=float(sys.argv[1]); w=-4.0*math.sin(0.1); assert abs(u-w)<1e-12, (u, w)' "$udot"
"$kanegen" simulate "$model" --t-end 0.01 --out "$work/sim.csv" > /dev/null
[ "$(sed -n 2p "$work/sim.csv" | cut -d, -f2)" = 0.3 ] || { echo "initial q1: $(sed -n 2p "$work/sim.csv")"; exit 1; }
[ "$(ls "$work/cache" | grep -c '\.so$')" = 1 ] || { echo "compiled again: $(ls "$work/cache")"; exit 1; }
# loaded from its record: the same numbers as derived; an edit to the included file is seen
mkdir -p "$work/inc"
cp "$src/models/pendulum/pendulum.toml" "$work/inc/base.toml"
printf 'include = ["base.toml"]\n' > "$work/inc/variant.toml"
"$kanegen" eval "$work/inc/variant.toml" --state "$work/state.json" > "$work/derived.json"
[ "$(ls "$work/cache" | grep -c '^record-')" = 2 ] || { echo "no record of the variant: $(ls "$work/cache")"; exit 1; }
"$kanegen" eval "$work/inc/variant.toml" --state "$work/state.json" > "$work/recorded.json"
cmp "$work/derived.json" "$work/recorded.json" || { echo "loaded from its record, the model differs"; exit 1; }
sed -i 's/^value = 9.81$/value = 2.5/' "$work/inc/base.toml"
"$kanegen" eval "$work/inc/variant.toml" --state "$work/state.json" > "$work/edited.json"
udot=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["udot"][0])' "$work/edited.json")
python3 -c 'import math,sys; u=float(sys.argv[1]); w=-2.5*math.sin(0.1); assert abs(u-w)<1e-12, ("the included file edit was not seen", u, w)' "$udot"
echo "cache: listed, cleaned by last use, emptied; defaults changed without compiling; records current"
