#!/usr/bin/env bash
# Regenerates the committed reference outputs under reports/ from the bundled inputs.
# The test suite (tests/it/reports.rs) fails when these are stale: run this script and
# commit the result after any change that moves a number. The TBM missions' authority
# curves are evaluated at 0.5, 1, 2, 4 and 8 deg.
set -euo pipefail
cd "$(dirname "$0")/.."
run() { cargo run --quiet -- "$@"; }
run mission missions/tbm850-loiter-dash.toml --authority 0.5,1,2,4,8 --out reports/tbm850-loiter-dash > /dev/null
run mission missions/beech1900d-takeoff-climb-cruise.toml --out reports/beech1900d-takeoff-climb-cruise > /dev/null
run mission missions/beech1900d-field.toml --out reports/beech1900d-field > /dev/null
run mission missions/tbm850-isr-patrol.toml --authority 0.5,1,2,4,8 --out reports/tbm850-isr-patrol > /dev/null
run paper missions/props/beech1900d.toml --out reports/paper > /dev/null
echo "reports regenerated: reports/tbm850-loiter-dash, reports/beech1900d-takeoff-climb-cruise, reports/beech1900d-field, reports/tbm850-isr-patrol, reports/paper"
