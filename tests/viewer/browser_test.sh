#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest `viewer_in_chromium` (label viewer): flies short missions (4 MDs with uSD logs, 2 MDs of
# LPS, 128 MDs), replays one MD's log, writes view.html for each with `landloc view`, and opens
# them in headless Chromium (browser_test.mjs). Skipped (77) with a notice where Chromium, node,
# puppeteer-core or the viewer bundle is missing (scripts/setup.sh installs what it needs).
# Usage: browser_test.sh LANDLOC_BINARY SOURCE_DIR NODE_MODULES WORK_DIR [all|small]
# (small: without the 128-MD mission, for the sanitizer build)
set -euo pipefail
landloc=$1 src=$2 node_modules=$3 work=$4 which=${5:-all}
chromium=${LANDLOC_CHROMIUM:-/usr/bin/chromium}
skip() { echo "SKIP: viewer_in_chromium: $*"; exit 77; }
[ -x "$chromium" ] || skip "no Chromium at $chromium (Debian package chromium: scripts/setup.sh)"
command -v node >/dev/null || skip "no node (Debian package nodejs: scripts/setup.sh)"
[ -f "$node_modules/puppeteer-core/package.json" ] ||
  skip "puppeteer-core was not installed at build time (npm unreachable?) in $node_modules"

rm -rf "$work"
mkdir -p "$work"
cd "$work"
cat > four.yaml <<'EOF'
system: automatic-landing
mission_drones: 4
seed: 3
circle: {duration_s: 12}
EOF
cat > lps.yaml <<'EOF'
system: lps
mission_drones: 2
seed: 1
circle: {duration_s: 12}
EOF
cat > large.yaml <<'EOF'
system: automatic-landing
mission_drones: 128
seed: 1
circle: {duration_s: 12}
EOF
"$landloc" run four.yaml --out four --usd-logs >/dev/null
set +e
"$landloc" view four
rc=$?
set -e
[ $rc -eq 3 ] && skip "this landloc has no viewer bundle (see the build's NOTICE)"
[ $rc -eq 0 ] || { echo "FAIL: landloc view four exited $rc"; exit 1; }
"$landloc" run lps.yaml --out lps >/dev/null
"$landloc" view lps
"$landloc" replay four/md0.usdlog --anchors four/md0_anchors.csv --tag-offset 0,0,-0.032 --twr-offset 0 --no-tof-lever-arm --out replay --no-figures >/dev/null
"$landloc" view replay
large=""
if [ "$which" = all ]; then
  "$landloc" run large.yaml --out large >/dev/null
  "$landloc" view large
  large=", {\"name\": \"run-128md\", \"html\": \"$work/large/view.html\", \"mds\": 128, \"anchors\": 4, \"setpoints\": 128, \"ranges\": true, \"decimated\": true}"
fi

cases=$(cat <<EOF
[{"name": "run-4md", "html": "$work/four/view.html", "mds": 4, "anchors": 4, "setpoints": 4, "ranges": true, "decimated": false},
 {"name": "run-lps", "html": "$work/lps/view.html", "mds": 2, "anchors": 6, "setpoints": 2, "ranges": true, "decimated": false},
 {"name": "replay", "html": "$work/replay/view.html", "mds": 1, "anchors": 4, "setpoints": 0, "ranges": false, "decimated": false}$large]
EOF
)
exec node "$src/tests/viewer/browser_test.mjs" \
  "{\"nodeModules\": \"$node_modules\", \"chromium\": \"$chromium\", \"shots\": \"$work/screenshots\", \"cases\": $cases}"
