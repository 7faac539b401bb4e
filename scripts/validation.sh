#!/usr/bin/env bash
# Regenerates docs/validation.md and its plots (docs/validation/*.svg): proptrade against
# XROTOR 7.55's free wake and against the measured APC propellers of data/experiments,
# both wake models. The test validation::validation_page_is_fresh fails when they are stale.
set -euo pipefail
cd "$(dirname "$0")/.."
VALIDATION_WRITE=1 cargo test --release --quiet --test it validation::validation_page_is_fresh
echo "wrote docs/validation.md and docs/validation/"
