#!/usr/bin/env python3
# A trial's recorded touchdown state, the [initial] tables of the subject scaled on that trial
# (`kanegen scale`), as a scenario overlay or as a match trial's `set` assignments.
#   touchdown.py SCALED.toml --overlay OUT.toml
#   touchdown.py SCALED.toml --sets          (prints a TOML list of "name=value" strings)
import json, sys, tomllib

scaled, mode = sys.argv[1], sys.argv[2]
initial = tomllib.load(open(scaled, "rb"))["initial"]
if mode == "--sets":
    sets = [f"initial.{table}.{k}={v!r}" for table, values in initial.items() for k, v in values.items()]
    print("[" + ", ".join(json.dumps(s) for s in sets) + "]")
else:
    lines = [f"# the touchdown state of {scaled}", 'format = "kanegen.scenario/1"', ""]
    for table, values in initial.items():
        lines.append(f"[initial.{table}]")
        lines += [f"{k} = {v!r}" for k, v in values.items()]
        lines.append("")
    open(sys.argv[3], "w").write("\n".join(lines))
