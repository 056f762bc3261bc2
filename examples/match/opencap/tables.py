# The tables of examples/match/opencap/run (thesis Tables 7.6/7.11, 7.7/7.12, 7.8, 7.9, 7.10 and the
# held-out trials), as Markdown, from the run's folder.
#   python3 tables.py OUTDIR
import json
import os
import sys

out = sys.argv[1]
SUBJECTS = {"s4": ["DJ2", "DJ3"], "s11": ["DJ4", "DJ5"]}
MODELS = ["compliant", "pin"]
COMPONENTS = ["orientation", "joint_angles", "grf", "contact_time", "jump_height"]
JOINTS = ["ankle", "knee", "hip", "shoulder", "elbow"]
# Table 7.8: the §7.5.4 limits (cm), the joint ones those of the text
LIMITS = [("toe horizontal displacement", "max_horizontal_slip_m", "toe", 2.65),
          ("toe vertical compression", "max_compression_m", "toe", 1.15),
          ("MTP horizontal displacement", "max_horizontal_slip_m", "mtp", 2.65),
          ("MTP vertical compression", "max_compression_m", "mtp", 1.15),
          ("heel horizontal displacement", "max_horizontal_slip_m", "heel", 2.65),
          ("heel vertical compression", "max_compression_m", "heel", 2.42),
          ("ankle deformation", "max_deformation_m", "ankle", 2.04),
          ("knee deformation", "max_deformation_m", "knee", 0.75),
          ("hip deformation", "max_deformation_m", "hip", 0.75),
          ("mid-trunk deformation", "max_deformation_m", "mid_trunk", 3.12),
          ("shoulder deformation", "max_deformation_m", "shoulder", 1.06),
          ("shank wobbling displacement", "max_deformation_m", "shank_wobble", 3.80),
          ("thigh wobbling displacement", "max_deformation_m", "thigh_wobble", 4.90),
          ("trunk wobbling displacement", "max_deformation_m", "trunk_wobble", 4.40)]
SITES = ["distal_shank", "proximal_shank", "distal_thigh", "l5", "c7"]


def load(*parts):
    path = os.path.join(out, *parts)
    return json.load(open(path)) if os.path.exists(path) else None


def components(b):
    return b.get("components", {}).get("score", {}).get("of", {}) if b else {}


def fmt(x, digits=2):
    return "–" if x is None else f"{x:.{digits}f}"


def fit_rows():
    print("## The fits on DJ1 (Tables 7.6 and 7.11)\n")
    print("| subject | model | start % | best % | simulations | " + " | ".join(COMPONENTS) + " | penalties | take-off s (recorded) |")
    print("|---|---|---|---|---|" + "---|" * len(COMPONENTS) + "---|---|")
    for s in SUBJECTS:
        for m in MODELS:
            start = load(s, f"{m}_start_score.json")
            top = load(s, m, "DJ1", "score.json")
            b = load(s, m, "DJ1", "DJ1", "score.json")
            summ = load(s, m, "DJ1", "DJ1", "summary.json")
            rec = load("opencap", f"{s}_DJ1", "summary.json")
            if not b:
                continue
            c = components(b)
            to = summ.get("takeoff_s") if summ else None
            print(f"| {s} | {m} | {fmt(start['DJ1']['total'] if start else None)} | {fmt(b['total'])} | "
                  f"{top['simulations']} | " + " | ".join(fmt(c.get(k, {}).get("value")) for k in COMPONENTS) +
                  f" | {fmt(b.get('penalty'))} | {fmt(to, 3)} ({fmt(rec['contact_time_s'], 3) if rec else '–'}) |")
    print()


def joint_rows():
    print("## Joint-angle RMS differences on DJ1, degrees (Tables 7.7 and 7.12)\n")
    print("| subject | model | " + " | ".join(JOINTS) + " |")
    print("|---|---|" + "---|" * len(JOINTS))
    for s in SUBJECTS:
        for m in MODELS:
            b = load(s, m, "DJ1", "DJ1", "score.json")
            if b:
                j = components(b).get("joint_angles", {}).get("of", {})
                print(f"| {s} | {m} | " + " | ".join(fmt(j.get(k, {}).get("value")) for k in JOINTS) + " |")
    print()


def limit_rows():
    print("## Penalty thresholds and simulation maxima on DJ1, cm (Table 7.8)\n")
    head = [f"{s} {m}" for s in SUBJECTS for m in MODELS]
    print("| | limit | " + " | ".join(head) + " |")
    print("|---|---|" + "---|" * len(head))
    runs = [load(s, m, "DJ1", "DJ1", "summary.json") for s in SUBJECTS for m in MODELS]
    for label, metric, key, limit in LIMITS:
        vals = []
        for r in runs:
            v = (r or {}).get(metric, {}).get(key)
            vals.append("–" if v is None else f"{100 * v:.2f}" + (" *" if 100 * v > limit else ""))
        print(f"| {label} | {limit:.2f} | " + " | ".join(vals) + " |")
    print("\n(* over the limit; – the model has no such element)\n")


def acceleration_rows():
    print("## Peak resultant acceleration over the first 50 ms, % of the MTP's (Table 7.9; simulation only: OpenCap has no accelerometers)\n")
    head = [f"{s} {m}" for s in SUBJECTS for m in MODELS]
    print("| site | " + " | ".join(head) + " |")
    print("|---|" + "---|" * len(head))
    runs = [load(s, m, "DJ1", "DJ1", "summary.json") for s in SUBJECTS for m in MODELS]
    for site in SITES:
        print(f"| {site} | " + " | ".join(fmt((r or {}).get("peak_acceleration_pct_of_mtp", {}).get(site), 1) for r in runs) + " |")
    print()


def parameter_rows():
    print("## Foot-ground numbers fitted on DJ1 (Table 7.10)\n")
    names = None
    rows = []
    for s in SUBJECTS:
        for m in MODELS:
            top = load(s, m, "DJ1", "score.json")
            if not top:
                continue
            v = {k: x for k, x in top["trials"]["DJ1"].get("values", {}).items() if k.startswith("contact_group.")}
            names = names or list(v)
            rows.append((s, m, v))
    if not names:
        return
    print("| number | " + " | ".join(f"{s} {m}" for s, m, _ in rows) + " |")
    print("|---|" + "---|" * len(rows))
    for n in names:
        print(f"| {n} | " + " | ".join(f"{v.get(n, float('nan')):.4g}" for _, _, v in rows) + " |")
    print()


def held_out_rows():
    print("## Held out: foot-ground numbers frozen at DJ1's fit, activations and touchdown velocities refitted\n")
    print("| subject | model | trial | DJ1's values % | refitted % | " + " | ".join(COMPONENTS) + " | penalties |")
    print("|---|---|---|---|---|" + "---|" * len(COMPONENTS) + "---|")
    for s, trials in SUBJECTS.items():
        for m in MODELS:
            for t in trials:
                frozen = load(s, m, f"{t}_frozen_score.json")
                b = load(s, m, t, "held_out", "score.json")
                if not b:
                    continue
                c = components(b)
                print(f"| {s} | {m} | {t} | {fmt(frozen['held_out']['total'] if frozen else None)} | {fmt(b['total'])} | " +
                      " | ".join(fmt(c.get(k, {}).get("value")) for k in COMPONENTS) + f" | {fmt(b.get('penalty'))} |")
    print()


fit_rows()
joint_rows()
limit_rows()
acceleration_rows()
parameter_rows()
held_out_rows()
