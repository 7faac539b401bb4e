#!/usr/bin/env bash
# Instruction counts of fixed commands (valgrind's callgrind, Debian's `valgrind`): unlike
# times, they do not depend on the machine's load, so anyone can reproduce them.
# Whole process, one thread (RAYON_NUM_THREADS=1), release build.
#
#   scripts/instructions.sh            # every command
#   scripts/instructions.sh tbm isr    # some of them (tbm, tbm-fixed, isr, isr-fixed, sweep, map,
#                                      # isr-displaced, isr-fixed-displaced, map-displaced)
# The ISR patrol and the map choose no wake: they are measured in both (the light
# figures are the ones issue 19's targets were set on).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || {
    echo "valgrind is missing (Debian: apt-get install valgrind)" >&2
    exit 2
}
target="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet
bin="$target/release/proptrade"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# The bundled TBM missions carry mechanisms (issue 20); tbm-fixed and isr-fixed are the
# same missions without them (issue 19's targets were set on those), written beside them.
for m in tbm850-loiter-dash tbm850-isr-patrol; do
    sed '/^\[\[mechanism\]\]/,$d' "missions/$m.toml" > "missions/.$m-fixed.toml"
done
trap 'rm -rf "$out" missions/.tbm850-loiter-dash-fixed.toml missions/.tbm850-isr-patrol-fixed.toml' EXIT
declare -A commands=(
    [tbm]="mission missions/tbm850-loiter-dash.toml --format json"
    [tbm-fixed]="mission missions/.tbm850-loiter-dash-fixed.toml --format json"
    [isr]="mission missions/tbm850-isr-patrol.toml --wake light --format json"
    [isr-fixed]="mission missions/.tbm850-isr-patrol-fixed.toml --wake light --format json"
    [isr-displaced]="mission missions/tbm850-isr-patrol.toml --wake displaced --format json"
    [isr-fixed-displaced]="mission missions/.tbm850-isr-patrol-fixed.toml --wake displaced --format json"
    [sweep]="sweep missions/tbm850-loiter-dash.toml --vary dash.speed=220kt..320kt:8 --vary loiter.duration=1h..6h:5 --threads 1 --format csv"
    [map]="map missions/props/beech1900d.toml -J 0.2..2.2:401 --pitch 26deg --rpm 1725 --wake light --format csv"
    [map-displaced]="map missions/props/beech1900d.toml -J 0.2..2.2:401 --pitch 26deg --rpm 1725 --wake displaced --format csv"
)
order=(tbm tbm-fixed isr isr-fixed sweep map isr-displaced isr-fixed-displaced map-displaced)
[ "$#" -gt 0 ] && order=("$@")

printf '%-10s %15s  %s\n' name instructions command
for name in "${order[@]}"; do
    args="${commands[$name]:?unknown command $name (tbm, tbm-fixed, isr, isr-fixed, sweep, map, isr-displaced, isr-fixed-displaced, map-displaced)}"
    # shellcheck disable=SC2086
    RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out/$name.out" \
        "$bin" $args >/dev/null 2>"$out/$name.log"
    total="$(sed -nE 's/.*Collected : ([0-9]+).*/\1/p' "$out/$name.log")"
    printf '%-10s %15s  proptrade %s\n' "$name" "$(printf "%'d" "$total")" "$args"
done
