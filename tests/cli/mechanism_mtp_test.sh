#!/usr/bin/env bash
# The drop-jump library's MTP joint (mechanisms/drop_jump/mtp_joint) laid over the rigid-foot base
# (models/drop_jump/rigid_foot.toml and the suite's base_scenario_rigid_foot.toml, which removes the
# MTP's joint, generators, activations, passive moment and touchdown clearance) gives back the pin
# base: the same run, column for column, as the pin base with Appendix 5's MTP activations; the
# rigid foot alone runs otherwise.
#   mechanism_mtp_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
mech=$src/mechanisms/drop_jump/mtp_joint
printf 'name = "drop_jump_rigid_foot_mtp_joint"\ninclude = ["%s", "%s"]\n' "$src/models/drop_jump/rigid_foot.toml" "$mech/model.toml" \
  > "$work/model.toml"
printf 'format = "kanegen.scenario/1"\ninclude = ["%s", "%s"]\n\n[model]\nfile = "model.toml"\n' \
  "$src/examples/diagnosis/thesis/base_scenario_rigid_foot.toml" "$mech/scenario.toml" > "$work/with_mtp.toml"
"$kanegen" run "$work/with_mtp.toml" -o "$work/overlay" > /dev/null
"$kanegen" run "$src/examples/diagnosis/thesis/base_scenario_rigid_foot.toml" -o "$work/rigid_foot" > /dev/null
a5=()
for g in mtp_flexion mtp_extension; do
  for k in a0 a1 a2 ts1 tr1 tp tr2; do
    v=$(sed -n "/^\[activation.$g\]/,/^\[/p" "$src/models/drop_jump/data/activation_appendix5.toml" | awk -v k=$k '$1 == k {print $3}')
    a5+=(--set "activation.$g.$k=$v")
  done
done
"$kanegen" run "$src/examples/diagnosis/thesis/base_scenario.toml" "${a5[@]}" -o "$work/pin" > /dev/null
python3 - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
a, b, c = (json.load(open(f"{w}/{d}/summary.json")) for d in ("overlay", "pin", "rigid_foot"))
for s in (a, b, c): s.pop("wall_time_s")
assert a == b, "the MTP joint over the rigid foot is not the pin base"
ra, rb = (list(csv.DictReader(open(f"{w}/{d}/timeseries.csv"))) for d in ("overlay", "pin"))
assert sorted(ra[0]) == sorted(rb[0]), "other columns"
assert all(x[k] == y[k] for x, y in zip(ra, rb) for k in x), "other values"
assert abs(a["contact_time_s"] - c["contact_time_s"]) > 1e-3, "the rigid foot runs as the pin base"
print(f"MTP joint over the rigid foot = pin base: contact {a['contact_time_s']:.4f} s (rigid foot {c['contact_time_s']:.4f} s)")
PY
