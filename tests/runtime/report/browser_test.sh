#!/usr/bin/env bash
# The report of a small simulation (the hopper's landing with its stick-figure columns) in a real
# browser: headless Chromium (playwright-core) loads it offline and checks every plot, table and
# stick figure (browser_check.js), with a recording of the same landing beside it (its markers 1 s
# later and 2 m further forward in the lab, imported from a .trc written here: drawn back onto the
# simulated points); the screenshot is WORK_DIR/report.png. Skips (exit 77) where
# Chromium, node or playwright-core is missing.
#   browser_test.sh KANEGEN SOURCE_DIR WORK_DIR [CHROMIUM]
set -euo pipefail
kanegen=$1 src=$2 work=$3 chromium=${4:-/usr/bin/chromium}
here=$src/tests/runtime/report
if [ ! -x "$chromium" ]; then echo "skipped: no Chromium at $chromium (Debian: chromium; tools/setup installs it)"; exit 77; fi
if ! command -v node > /dev/null; then echo "skipped: no node (tools/setup installs it)"; exit 77; fi
if [ ! -f "$src/node_modules/playwright-core/package.json" ]; then
  echo "skipped: no playwright-core in $src/node_modules (tools/setup runs npm ci)"; exit 77
fi
rm -rf "$work"; mkdir -p "$work"
"$kanegen" run "$here/hopper_figure.toml" -o "$work/run" > /dev/null
# the simulated leg's points as markers TOE ... HIP of a .trc, tau = t + 1 s, X = x + 2 m, Y = y, Z = 0
awk -F, -v CONVFMT=%.9g -v OFMT=%.9g 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $1 + 0 > last || NR == 2 { last = $1 + 0; n++; row = n "\t" $1 + 1
    split("toe heel ankle knee hip", p, " ")
    for (k = 1; k <= 5; k++) row = row "\t" $col["point_leg_" p[k] "_x_m"] + 2 "\t" $col["point_leg_" p[k] "_y_m"] "\t0"
    print row }' "$work/run/timeseries.csv" > "$work/rows.tsv"
{ printf 'PathFileType\t4\t(X/Y/Z)\tlanding.trc\n'
  printf 'DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n'
  printf '1000\t1000\t%s\t5\tm\t1000\t1\t%s\n' "$(wc -l < "$work/rows.tsv")" "$(wc -l < "$work/rows.tsv")"
  printf 'Frame#\tTime\tTOE\t\t\tHEEL\t\t\tANKLE\t\t\tKNEE\t\t\tHIP\n'
  printf '\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\tX4\tY4\tZ4\tX5\tY5\tZ5\n\n'
  cat "$work/rows.tsv"; } > "$work/landing.trc"
touchdown=$(sed -n 's/.*"first_touchdown_s": *\([-0-9.e]*\).*/\1/p' "$work/run/summary.json")
"$kanegen" recording import -o "$work/recording" --trc "$work/landing.trc" \
  --event "touchdown=$(awk -v t="$touchdown" 'BEGIN { print t + 1 }')" 2> /dev/null
"$kanegen" report "$work/run" -o "$work/report.html" --recording "$work/recording"
# offline: nothing the page would fetch
if grep -Eq '<(script|link|img)[^>]+(src|href)=' "$work/report.html"; then echo "the page loads a file"; exit 1; fi
node "$here/browser_check.js" "$work/report.html" "$work/report.png" "$chromium" "$src/node_modules/playwright-core"
