#!/usr/bin/env bash
# kanegen run --opensim: the hopper's landing as OpenSim motion files; every angle of the kinematics
# file is the time series' value in degrees and every force and torque of the other file its value,
# at the same times, and both headers count their rows and columns.
#   run_opensim_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
"$kanegen" run "$src/examples/hopper/landing.toml" -o "$work/run" --opensim
python3 - "$work/run" <<'PY'
import csv, math, sys
run = sys.argv[1]
rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
by_time = {round(float(r["time_s"]), 9): r for r in rows}

def motion(path):
    lines = open(path).read().splitlines()
    end = lines.index("endheader")
    header = dict(l.split("=", 1) for l in lines[1:end] if "=" in l)
    labels = lines[end + 1].split("\t")
    data = [list(map(float, l.split("\t"))) for l in lines[end + 2:] if l]
    assert int(header["nRows"]) == len(data) and int(header["nColumns"]) == len(labels), path
    return header, labels, data

def check(path, scale, in_degrees):
    header, labels, data = motion(path)
    assert (header.get("inDegrees") == "yes") == in_degrees, path
    assert labels[0] == "time" and len(labels) > 1, path
    for row in data:
        ts = by_time[round(row[0], 9)]   # a sample of the simulation itself
        for name, v in zip(labels[1:], row[1:]):
            want = float(ts[name]) * scale
            assert math.isclose(v, want, rel_tol=1e-12, abs_tol=1e-9), (path, name, row[0], v, want)
    return labels, len(data)

angles, n = check(f"{run}/opensim/simulation_ik_1000hz.mot", 180 / math.pi, True)
forces, _ = check(f"{run}/opensim/simulation_1000hz.mot", 1, False)
assert angles[1:] == [c for c in rows[0] if c.endswith("_rad")], angles
assert "grf_y_N" in forces and "torque_knee_Nm" in forces, forces
print(f"opensim: {len(angles) - 1} angles and {len(forces) - 1} forces and torques, {n} rows each, equal to timeseries.csv")
PY
