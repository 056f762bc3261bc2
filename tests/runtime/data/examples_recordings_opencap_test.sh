#!/usr/bin/env bash
# `kanegen recording import` on bad input: the reader's file:line message, exit 1, no recording
# written. Then examples/recordings/opencap/run on the six OpenCap drop jumps, its summaries
# checked against ../shared/data/real/README.md's event table (derived there independently: 20 N
# threshold, so +-0.01 s), the contact's peak force summed here from the .mot file, and plausible
# ranges (skipped without the reference material).
#   examples_recordings_opencap_test.sh KANEGEN WORKDIR
set -euo pipefail
kanegen=$1
work=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"

# a .trc whose header promises 3 frames but holds 2
printf 'PathFileType\t4\t(X/Y/Z)\tbad.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n100\t100\t3\t1\tm\nFrame#\tTime\tA\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\n2\t0.01\t1\t2\t3\n' > "$work/bad.trc"
set +e
"$kanegen" recording import -o "$work/bad_recording" --trc "$work/bad.trc" 2> "$work/bad.err"
rc=$?
set -e
[ $rc -eq 1 ] || { echo "bad .trc: exit $rc, expected 1"; exit 1; }
grep -q "bad.trc:[0-9]" "$work/bad.err" || { echo "bad .trc: no file:line message:"; cat "$work/bad.err"; exit 1; }
[ ! -e "$work/bad_recording" ] || { echo "bad .trc: a recording was written"; exit 1; }
ls "$work" | grep -q "bad_recording\." && { echo "bad .trc: temporary directory left behind"; exit 1; }
echo "bad input: $(cat "$work/bad.err")"

out=$work/out
"$top/examples/recordings/opencap/run" "$out" "$kanegen" | tee "$work/run.log"
grep -q '^skipped: ' "$work/run.log" && exit 0
"$kanegen" recording show "$out/s4_DJ1/recording" > "$work/show.txt"
grep -q '^events    landing 2.57 s takeoff 2.17 s touchdown 1.42 s' "$work/show.txt" || { echo "show: events line"; head -5 "$work/show.txt"; exit 1; }

python3 - "$out" "${KANEGEN_SHARED_DIR:-$top/../shared}/data/real" <<'PY'
import json, math, os, sys
out, data = sys.argv[1], sys.argv[2]
mass = {"s4": 62.6, "s11": 92.9}

def contact_peak_bw(trial, td, to):
    """max of plates 1 + 2 vertical force over [td, to] read straight from the .mot, in body weights"""
    lines = open(f"{data}/opencap_{trial}_grf.mot").read().splitlines()
    end = next(k for k, l in enumerate(lines) if l.strip() == "endheader")
    labels = lines[end + 1].split()
    c1, c2 = labels.index("ground_force_1_vy"), labels.index("ground_force_2_vy")
    rows = [list(map(float, l.split())) for l in lines[end + 2:] if l.strip()]
    peak = max(r[c1] + r[c2] for r in rows if td - 1e-9 <= r[0] <= to + 1e-9)
    return peak / (mass[trial.split("_")[0]] * 9.81)

# README.md of ../shared/data/real: touchdown, take-off, contact, flight (s), peak vertical GRF (BW;
# the whole record's peak: for subject 11 that is the landing after the jump, not the contact)
readme = {"s4_DJ1": (1.42, 2.17, 0.75, 0.40, 3.22), "s4_DJ2": (1.51, 2.22, 0.71, 0.37, 3.60),
          "s4_DJ3": (1.30, 2.08, 0.78, 0.37, 3.45), "s11_DJ1": (1.21, 1.76, 0.55, 0.59, 3.40),
          "s11_DJ4": (1.42, 1.93, 0.51, 0.62, 4.54), "s11_DJ5": (1.19, 1.76, 0.57, 0.61, 4.23)}
keys = ["touchdown_s", "takeoff_s", "contact_time_s", "flight_time_s", "jump_height_flight_m",
        "jump_height_takeoff_velocity_m", "peak_vertical_grf_bw", "touchdown_com_velocity_m_s", "com_method",
        "touchdown_angles_deg"]
bad = []
def check(ok, what):
    if not ok: bad.append(what)
for trial, (td, to, contact, flight, peak) in readme.items():
    s = json.load(open(f"{out}/{trial}/summary.json"))
    for k in keys: check(k in s, f"{trial}: no {k}")
    if bad: break
    check(os.path.isfile(f"{out}/{trial}/recording/recording.toml"), f"{trial}: no recording")
    # README's events used 20 N, these the thesis' 10 N: one sample apart at most
    check(abs(s["touchdown_s"] - td) <= 0.015, f"{trial}: touchdown {s['touchdown_s']} vs {td}")
    check(abs(s["takeoff_s"] - to) <= 0.025, f"{trial}: takeoff {s['takeoff_s']} vs {to}")
    check(abs(s["flight_time_s"] - flight) <= 0.035, f"{trial}: flight {s['flight_time_s']} vs {flight}")
    want = contact_peak_bw(trial, s["touchdown_s"], s["takeoff_s"])
    check(abs(s["peak_vertical_grf_bw"] - want) <= 1e-6 and s["peak_vertical_grf_bw"] <= peak + 0.01,
          f"{trial}: peak {s['peak_vertical_grf_bw']} BW vs {want} from the .mot (README's whole-record peak {peak})")
    hf, hv = s["jump_height_flight_m"], s["jump_height_takeoff_velocity_m"]
    check(abs(hf - 9.81 * s["flight_time_s"] ** 2 / 8) < 1e-9, f"{trial}: h_flight is not g T^2/8")
    # two independent methods; subject 4's long contacts make the impulse method ~10 cm uncertain
    check(abs(hv - hf) <= (0.10 if trial.startswith("s4") else 0.03), f"{trial}: jump heights {hf} vs {hv}")
    va, vv = s["touchdown_com_velocity_m_s"]
    check(len(s["touchdown_com_velocity_m_s"]) == 2, f"{trial}: velocity has not 2 values")
    # a drop from a 0.3-0.5 m box: sqrt(2 g h) = 2.4-3.1 m/s down, stepping forward at under 1.5 m/s
    check(-3.3 < vv < -2.2 and -0.2 < va < 1.5, f"{trial}: touchdown velocity {va}, {vv}")
    a = s["touchdown_angles_deg"]
    for k, lo, hi in [("hip", -40, 90), ("knee", -10, 60), ("ankle", -40, 60), ("shoulder", -90, 120),
                      ("elbow", -10, 150), ("trunk", 60, 110)]:
        check(k in a and lo < a[k] < hi and math.isfinite(a[k]), f"{trial}: touchdown {k} angle {a.get(k)}")
if bad:
    print("\n".join(bad)); sys.exit(1)
print("six OpenCap summaries: keys present, events and peak force as README.md, values plausible")
PY
