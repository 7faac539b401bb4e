#!/usr/bin/env bash
# Writes the built-in nodes of Goldstein's table (data/goldstein/nodes.bin) with the
# program's own solver. Run after changing the solver, its panels or the table's nodes;
# the test `the_built_in_nodes_are_the_solvers` fails until then.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release --quiet --example goldstein_nodes -- data/goldstein/nodes.bin
chmod 644 data/goldstein/nodes.bin
