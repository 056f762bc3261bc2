#!/usr/bin/env bash
# The drop-jump library's series elastic component (mechanisms/drop_jump/series_elastic): its
# scenario overlay laid over the pin base gives the run of the base with the series-elastic
# formulation chosen by name (--set actuators.formulation=sec), and not the direct one.
#   mechanism_sec_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
base=$src/examples/diagnosis/thesis/base_scenario.toml
printf 'format = "kanegen.scenario/1"\ninclude = ["%s", "%s"]\n' "$base" "$src/mechanisms/drop_jump/series_elastic/scenario.toml" \
  > "$work/with_sec.toml"
"$kanegen" run "$work/with_sec.toml" -o "$work/overlay" > /dev/null
"$kanegen" run "$base" --set actuators.formulation=sec -o "$work/set" > /dev/null
"$kanegen" run "$base" -o "$work/direct" > /dev/null
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
a, b, c = (json.load(open(f"{w}/{d}/summary.json")) for d in ("overlay", "set", "direct"))
for s in (a, b, c): s.pop("wall_time_s")
assert a == b, "the overlay's run is not the series-elastic one"
assert abs(a["jump_height_m"] - c["jump_height_m"]) > 1e-3, "the overlay changed nothing"
print(f"series elastic overlay: jump {a['jump_height_m']:.4f} m (direct {c['jump_height_m']:.4f} m)")
PY
