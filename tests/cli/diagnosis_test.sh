#!/usr/bin/env bash
# The diagnosis suite's small version as a test (examples/diagnosis): a compliant knee hidden from
# the rigid hopper is named, and nothing is named in the null case, against each case's truth.json
# (which the engine never reads); the rule's needs follow from the seeds' spreads, the held-out
# refits' own included; the accepted candidate lowers the held-out score; a rerun resumes
# from the files and gives the same diagnosis; kanegen residuals reads the base fit; a bad
# diagnosis file is reported at its file:line:col; the lab's OpenSim files of a case, imported, are
# the recording kanegen synthesize writes directly; a step whose match file changed is refitted.
#   diagnosis_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
"$src/examples/diagnosis/run" "$work/suite" "$kanegen" | tee "$work/suite.log" | tail -5
cp "$work/suite/compliant_knee/diagnosis.json" "$work/first.json"
"$src/examples/diagnosis/run" "$work/suite" "$kanegen" > /dev/null   # every step read back
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
for case in ("compliant_knee", "null"):
    truth = json.load(open(f"{w}/suite/{case}/truth.json"))["mechanisms"]
    d = json.load(open(f"{w}/suite/{case}/diagnosis.json"))
    found = [a["mechanism"] for a in d["accepted"]]
    assert sorted(found) == sorted(truth), f"{case}: found {found}, truth {truth}"
    for r in d["rounds"]:
        assert r["control"]["fit"] > 0, r   # every round refits its base without a mechanism
        if "screening" in d:   # the leaders of the screening fits assessed in full, the others screened out
            assert len(r["candidates"]) <= d["screening"]["leaders"], r
            lead = [c["screening"]["improvement"] for c in r["candidates"]]
            assert all(o["improvement"] <= min(lead) for o in r["screened_out"]), r
        k, h = d["rule"]["candidate_seeds"], d["rule"]["held_out_seeds"]
        assert len(r["control"]["seeds"]) == k and r["control"]["fit"] == min(r["control"]["seeds"]), r["control"]
        assert len(r["control"]["held_out_seeds"]) == h, r["control"]
        rng = lambda v: max(v) - min(v)
        for c in r["candidates"]:
            assert len(c["seeds"]) == k and c["fit"] == min(c["seeds"]), c   # the best of its own seeds
            spreads = [d["base"]["spread"], max(r["control"]["seeds"]) - min(r["control"]["seeds"]), max(c["seeds"]) - min(c["seeds"])]
            assert abs(c["spread"] - max(spreads)) < 1e-12, (c, spreads)
            assert abs(c["fit_needed"] - (c["spread"] + d["rule"]["per_parameter"] * c["new_numbers"])) < 1e-12, c
            # the held-out refits' own seed ranges enter the held-out need
            assert len(c["held_out_seeds"]) == h, c
            need = max(c["spread"], rng(r["control"]["held_out_seeds"]), rng(c["held_out_seeds"]))
            assert abs(c["held_out_needed"] - need) < 1e-12, (c, need)
            assert abs(c["fit_improvement"] - (r["control"]["fit"] - c["fit"])) < 1e-12, c
            assert c["passed"] == (c["fit_improvement"] > c["fit_needed"] and c["held_out_improvement"] > c["held_out_needed"]), c
    if truth:
        assert d["after"]["held_out_mean"] < d["before"]["held_out_mean"], "the held-out score did not fall"
    print(f"{case}: found {found or 'nothing'} (truth {truth or 'nothing'}); held out "
          f"{d['before']['held_out_mean']:.3f} -> {d['after']['held_out_mean']:.3f} %")
a = json.load(open(f"{w}/first.json"))
b = json.load(open(f"{w}/suite/compliant_knee/diagnosis.json"))
assert a == b, "the resumed diagnosis differs"
PY
# a step whose match file changed is fitted again (and, deterministic, to the same diagnosis)
null=$work/suite/null
cp "$null/diagnosis.json" "$work/null_first.json"
before=$(stat -c %Y "$null/base/seed_1/score.json")
sleep 1
echo "# edited" >> "$null/match.toml"
"$kanegen" diagnose "$null/diagnosis.toml" -o "$null" --quiet > /dev/null
[ "$(stat -c %Y "$null/base/seed_1/score.json")" -gt "$before" ] || { echo "a changed match file was not refitted"; exit 1; }
python3 -c "import json, sys; a, b = (json.load(open(f)) for f in sys.argv[1:]); assert a['after'] == b['after'] and a['accepted'] == b['accepted']" \
  "$work/null_first.json" "$null/diagnosis.json"
base=$work/suite/compliant_knee/base/seed_1
"$kanegen" residuals "$work/suite/compliant_knee/match.toml" --match-set "scenario=$base/best.toml" \
  --phase impact=0:0.05 --phase rest=0.05:end -o "$work/where.json"
python3 -c "import json; t = json.load(open('$work/where.json'))['trials']['trial_0']; assert t['cells'] and t['channels'], t"
# a bad diagnosis file NAME (its lines after the common head) is refused with MESSAGE
head='format = "kanegen.diagnosis/1"\nmatch = "m.toml"\ntrial_specific = ["initial.*"]\n'
expect_refused() {
  local name=$1 lines=$2 message=$3
  printf "$head$lines" > "$work/$name.toml"
  if "$kanegen" diagnose "$work/$name.toml" -o "$work/bad" 2> "$work/$name.log"; then echo "$name.toml was accepted"; exit 1; fi
  grep -qF "$message" "$work/$name.log" || { echo "$name.toml: expected '$message'"; cat "$work/$name.log"; exit 1; }
}
expect_refused bad 'mechanisms = ["."]\nseeds = [1]\n' "bad.toml:5:9: diagnosis: give at least two seeds"
expect_refused bad2 'mechanisms = ["."]\nbudgets = 3\n' "bad2.toml:5:1: diagnosis: unknown key 'budgets'"
mkdir -p "$work/lib/half"
printf 'format = "kanegen.mechanism/1"\ndescription = "d"\nsignature = "s"\nadds_coordinates = ["x"]\n' > "$work/lib/half/mechanism.toml"
expect_refused bad3 'mechanisms = ["lib"]\n' "half/mechanism.toml: mechanism 'half' has no model.toml"
expect_refused bad4 'mechanisms = ["."]\ncandidate_seeds = 3\n' \
  "bad4.toml:5:1: diagnosis: candidate_seeds must be a whole number from 1 to the 2 seeds"
expect_refused bad6 'mechanisms = ["."]\nheld_out_seeds = 0\n' \
  "bad6.toml:5:1: diagnosis: held_out_seeds must be a whole number from 1 to the 2 seeds"
expect_refused bad5 'mechanisms = ["."]\n\n[screening]\nbudget = 10\nleaders = 0\n' \
  "bad5.toml:8:1: diagnosis.screening: leaders must be a whole number >= 1"
# the lab files of the null case's first trial against the recording written directly
"$kanegen" synthesize "$src/examples/diagnosis/truth/null.toml" "$src/examples/diagnosis/synthesis.toml" \
  -o "$work/direct" --set initial.com_velocity.y=-2.43 > /dev/null
python3 - "$work/direct" "$work/suite/null/recordings/trial_0" <<'PY'
import csv, math, sys, tomllib
def read(d):
    meta = tomllib.load(open(f"{d}/recording.toml", "rb"))
    values = {}
    for c in meta["channel"]:
        rows = list(csv.DictReader(open(f"{d}/{c['file']}")))
        values[c["name"]] = (c["unit"], [float(r["time"]) for r in rows], [float(r[c["name"]]) for r in rows])
    return meta["events"], values
(ev_a, a), (ev_b, b) = read(sys.argv[1]), read(sys.argv[2])
assert ev_a == ev_b, (ev_a, ev_b)
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
for name, (unit, t, v) in a.items():
    _, tb, vb = b[name]
    assert t == tb, name
    scale = 180 / math.pi if unit == "rad" else 1.0
    for x, y in zip(v, vb):
        assert abs(x * scale - y) <= 1e-12 * max(1.0, abs(y)), (name, x * scale, y)
print(f"lab files: {len(a)} channels and the events as the recording written directly")
PY
if "$kanegen" recording import -o "$work/bad_events" --mot "$work/suite/null/lab/trial_0/trial_0_1000hz.mot" \
  --event touchdown=soon 2> "$work/bad_event.log"; then echo "a bad --event was accepted"; exit 1; fi
grep -q "\-\-event 'touchdown=soon': 'soon' is not a time in seconds" "$work/bad_event.log" || { cat "$work/bad_event.log"; exit 1; }
# MPI = threads: the null case diagnosed with its fits' islands on two MPI worker ranks, which
# build each fit's problem from the match file rank 0 writes, gives the threads' diagnosis
if command -v mpirun > /dev/null && "$kanegen" diagnose --help | grep -q -- --mpi; then
  mpi=$work/mpi_null
  mkdir -p "$mpi"
  cp -r "$null/diagnosis.toml" "$null/match.toml" "$null/recordings" "$mpi/"
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 3 --oversubscribe \
    "$kanegen" diagnose "$mpi/diagnosis.toml" -o "$mpi" --mpi --quiet > "$work/mpi.log" 2>&1 || { cat "$work/mpi.log"; exit 1; }
  python3 - "$null/diagnosis.json" "$mpi/diagnosis.json" "$null" "$mpi" <<'PY'
import json, sys
a, b = (open(f).read() for f in sys.argv[1:3])
a = json.loads(a.replace(sys.argv[3], sys.argv[4]))
b = json.loads(b)
assert a == b, "the MPI diagnosis differs from the threads'"
print("MPI diagnosis: the same as the threads'")
PY
fi
# a mechanism that frees a number of the base (the torque generators' strength): a candidate on a
# base whose match holds the number fixed, its match varying it; skipped on a base that varies it
st=$work/strength
mkdir -p "$st"
cp -r "$null/match.toml" "$null/recordings" "$st/"
printf 'format = "kanegen.match/1"\ninclude = ["match.toml"]\n\n[[parameter]]\nname = "actuators.bilateral_factor"\nlower = 1\nupper = 3\n' \
  > "$st/match_varied.toml"
for m in match match_varied; do
  printf 'format = "kanegen.diagnosis/1"\nmatch = "%s.toml"\nmechanisms = ["%s/mechanisms/torque_generators"]\ntrial_specific = ["initial.*", "activation.*"]\nseeds = [1, 2]\nmax_rounds = 1\n\n[budget]\nfit = 48\nheld_out = 32\n\n[acceptance]\nper_parameter = 0.05\nmin_spread = 0.01\n' \
    "$m" "$src" > "$st/$m.diagnosis.toml"
  "$kanegen" diagnose "$st/$m.diagnosis.toml" -o "$st/$m" --quiet > /dev/null
done
python3 - "$st" <<'PY'
import json, sys, tomllib
st = sys.argv[1]
held, varied = (json.load(open(f"{st}/{m}/diagnosis.json"))["rounds"][0] for m in ("match", "match_varied"))
assert [c["mechanism"] for c in held["candidates"]] == ["strength"] and held["candidates"][0]["new_numbers"] == 1, held
fitted = tomllib.load(open(f"{st}/match/round_1/strength/fit/best.toml", "rb"))["actuators"]["bilateral_factor"]
assert 0.5 <= fitted <= 4, fitted   # the fit varies it (the hopper's start: 2)
assert not varied["candidates"] and varied["skipped"] == [{"mechanism": "strength", "reason": "the base has it"}], varied
print("strength: a candidate where the base holds its factor, skipped where the base varies it")
PY
# screened, the strength's fit re-tunes the base's activation levels it couples to (the base's
# other varied numbers removed), with the candidate's bounds
sed 's/^max_rounds = 1$/max_rounds = 1\n\n[screening]\nbudget = 16\nleaders = 1/' "$st/match.diagnosis.toml" > "$st/screened.diagnosis.toml"
"$kanegen" diagnose "$st/screened.diagnosis.toml" -o "$st/screened" --quiet > /dev/null
python3 - "$st/screened/round_1/strength/screening/match.toml" <<'PY'
import sys, tomllib
m = tomllib.load(open(sys.argv[1], "rb"))
coupled = sorted(p["name"] for p in m["parameter"])
assert coupled == ["activation.ankle_plantar_flexor.a0", "activation.hip_extensor.a1", "activation.knee_extensor.a1"], coupled
removed = m["remove"]["parameter"]
assert "initial.com_velocity.y" in removed and "contact_group.forefoot.k1" in removed, removed
print(f"strength screened with {len(coupled)} coupled activation levels")
PY
echo "diagnosis: both cases named right, resumed to the same result; residuals read; bad files located; lab files read; a freed number"
