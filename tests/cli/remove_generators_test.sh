#!/usr/bin/env bash
# A scenario overlay that removes included generators ([remove] actuator and activation, the thesis
# pin drop jump without its two MTP generators) runs as the base with those generators' activation
# levels at zero, and not as the base itself.
#   remove_generators_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
base=$src/examples/thesis/drop_jump_pin.toml
printf 'format = "kanegen.scenario/1"\ninclude = ["%s"]\n\n[remove]\nactuator = ["mtp_flexion", "mtp_extension"]\nactivation = ["mtp_flexion", "mtp_extension"]\n' \
  "$base" > "$work/no_mtp.toml"
"$kanegen" run "$work/no_mtp.toml" -o "$work/removed" > /dev/null
zero=()
for g in mtp_flexion mtp_extension; do for level in a0 a1 a2; do zero+=(--set "activation.$g.$level=0"); done; done
"$kanegen" run "$base" "${zero[@]}" -o "$work/silenced" > /dev/null
"$kanegen" run "$base" -o "$work/base" > /dev/null
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
a, b, c = (json.load(open(f"{w}/{d}/summary.json")) for d in ("removed", "silenced", "base"))
for s in (a, b, c): s.pop("wall_time_s")
assert a == b, "removing the MTP generators is not silencing them"
assert abs(a["contact_time_s"] - c["contact_time_s"]) > 1e-4, "the removal changed nothing"
print(f"MTP generators removed: contact {a['contact_time_s']:.4f} s (with them {c['contact_time_s']:.4f} s)")
PY
