#!/usr/bin/env bash
# The report of a small simulation (the hopper's landing with its stick-figure columns) in a real
# browser: headless Chromium (playwright-core) loads it offline and checks every plot, table and
# stick figure (browser_check.js); the screenshot is WORK_DIR/report.png. Skips (exit 77) where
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
"$kanegen" report "$work/run" -o "$work/report.html"
# offline: nothing the page would fetch
if grep -Eq '<(script|link|img)[^>]+(src|href)=' "$work/report.html"; then echo "the page loads a file"; exit 1; fi
node "$here/browser_check.js" "$work/report.html" "$work/report.png" "$chromium" "$src/node_modules/playwright-core"
