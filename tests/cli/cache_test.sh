#!/usr/bin/env bash
# kanegen cache: list shows the libraries and leftovers; clean removes libraries unused for the
# given days and every leftover of an unfinished compile, --all everything; a model loaded from the
# cache counts as used.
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
"$kanegen" cache clean --unused-days 30 > /dev/null
left=$(cd "$work/cache" && ls | sort | tr '\n' ' ')
want=$(printf '%s\n' "$(basename "$used")" fresh-fedcba9876543210.so | sort | tr '\n' ' ')
[ "$left" = "$want" ] || { echo "after clean: $left (expected $want)"; exit 1; }
"$kanegen" cache clean --all > /dev/null
[ -z "$(ls "$work/cache")" ] || { echo "after clean --all: $(ls "$work/cache")"; exit 1; }
echo "cache: listed, cleaned by last use, emptied"
