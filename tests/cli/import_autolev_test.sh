#!/usr/bin/env bash
# kanegen import-autolev from the command line: a misspelt command stops the import at its line
# with a suggestion and writes nothing; --permissive makes it a warning, printed before the error
# it leads to; a listing that imports writes a model that compares equal to the listing itself.
#   import_autolev_test.sh KANEGEN SOURCE_DIR WORK_DIR
set -euo pipefail
kanegen=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
cat > "$work/misspelt.al" <<'AL'
newtonian n
bodies b
constants m, l
motionvariables' q', u'
q' = u
Simprott(n, b, 3, q)
mass b = m
p_no_bo> = l*b1>
AL
if "$kanegen" import-autolev "$work/misspelt.al" -o "$work/misspelt.toml" 2> "$work/strict.log"; then
  echo "strict: the import did not fail"; exit 1
fi
grep -qF "$work/misspelt.al:6:1: unknown command 'Simprott' (did you mean SIMPROT?)" "$work/strict.log" \
  || { cat "$work/strict.log"; exit 1; }
[ ! -e "$work/misspelt.toml" ] || { echo "strict: a model was written"; exit 1; }
if "$kanegen" import-autolev "$work/misspelt.al" --permissive -o "$work/misspelt.toml" 2> "$work/permissive.log"; then
  echo "permissive: the import did not fail"; exit 1
fi
[ "$(head -1 "$work/permissive.log" | cut -c1-8)" = "warning:" ] || { cat "$work/permissive.log"; exit 1; }
grep -qF "$work/misspelt.al:2:8: frame 'b' has no orientation" "$work/permissive.log" || { cat "$work/permissive.log"; exit 1; }
# a listing that imports: the model file and the listing are the same system
listing="$src/tests/generator/autolev/listings/body_rates.al"
"$kanegen" import-autolev "$listing" -o "$work/body_rates.toml" 2> "$work/ok.log" || { cat "$work/ok.log"; exit 1; }
"$kanegen" compare "$listing" "$work/body_rates.toml" -n 3 > "$work/compare.txt"
grep -qE "mass_matrix +0\.000e\+00  same" "$work/compare.txt" && grep -qE "forcing +0\.000e\+00  same" "$work/compare.txt" \
  || { cat "$work/compare.txt"; exit 1; }
echo "import-autolev: errors located, --permissive warnings first, an import equal to its listing"
