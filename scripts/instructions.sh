#!/usr/bin/env bash
# Instruction counts of fixed commands (valgrind's callgrind, Debian's `valgrind`): unlike
# times, they do not depend on the machine's load, so anyone can reproduce them.
# Whole process, one thread (RAYON_NUM_THREADS=1), release build.
#
#   scripts/instructions.sh            # every command
#   scripts/instructions.sh tbm isr    # some of them (tbm, tbm-fixed, tbm-mechanism-1..3, isr,
#                                      # isr-fixed, sweep, map, isr-displaced,
#                                      # isr-fixed-displaced, map-displaced,
#                                      # beech-parametric[-displaced],
#                                      # beech-tables[-displaced], isr-sweep,
#                                      # isr-takeoff)
# The ISR patrol and the map choose no wake: they are measured in both (the light
# figures are the ones issue 19's targets were set on).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || {
    echo "valgrind is missing (Debian: apt-get install valgrind)" >&2
    exit 2
}
# PROPTRADE_BIN=path measures that binary instead (another commit's, for a comparison).
target="${CARGO_TARGET_DIR:-target}"
if [ -n "${PROPTRADE_BIN:-}" ]; then
    bin="$PROPTRADE_BIN"
else
    cargo build --release --quiet
    bin="$target/release/proptrade"
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# The bundled TBM missions carry mechanisms (issue 20); tbm-fixed and isr-fixed are the
# same missions without them (issue 19's targets were set on those), and tbm-mechanism-K
# the TBM mission with only its K-th mechanism (issue 20 asks that one cost no more than
# the best fixed blade's optimisation), written beside them.
trap 'rm -rf "$out" missions/.tbm850-*-fixed.toml missions/.tbm850-isr-patrol-landed.toml missions/.tbm850-loiter-dash-mechanism-*.toml missions/.beech1900d-*.toml' EXIT
# The ISR patrol is measured as it was before it took off (issue 41), so that its counts
# compare across sessions (and the light wake can fly it); isr-takeoff is the bundled
# patrol with its take-off run.
awk '/^# Take-off from a sea-level field/ { skip = 1 }
     skip && /^name = "climb"/ { skip = 0; print "[[segment]]" }
     !skip' missions/tbm850-isr-patrol.toml > missions/.tbm850-isr-patrol-landed.toml
sed '/^\[\[mechanism\]\]/,$d' missions/tbm850-loiter-dash.toml > missions/.tbm850-loiter-dash-fixed.toml
sed '/^\[\[mechanism\]\]/,$d' missions/.tbm850-isr-patrol-landed.toml > missions/.tbm850-isr-patrol-fixed.toml
for k in 1 2 3; do
    awk -v k="$k" '/^\[\[mechanism\]\]/ { n++ } n == 0 || n == k' \
        missions/tbm850-loiter-dash.toml > "missions/.tbm850-loiter-dash-mechanism-$k.toml"
done
# The bundled Beech mission with the blade's parametric (XROTOR) section and with its NACA
# 4412 tables (issue 37: table sections at most 3x their parametric twin).
for section in parametric naca4412; do
    sed "s#props/beech1900d.toml#props/beech1900d-$section.toml#" \
        missions/beech1900d-takeoff-climb-cruise.toml > "missions/.beech1900d-$section.toml"
done
declare -A commands=(
    [tbm]="mission missions/tbm850-loiter-dash.toml --format json"
    [tbm-fixed]="mission missions/.tbm850-loiter-dash-fixed.toml --format json"
    [tbm-mechanism-1]="mission missions/.tbm850-loiter-dash-mechanism-1.toml --format json"
    [tbm-mechanism-2]="mission missions/.tbm850-loiter-dash-mechanism-2.toml --format json"
    [tbm-mechanism-3]="mission missions/.tbm850-loiter-dash-mechanism-3.toml --format json"
    [isr]="mission missions/.tbm850-isr-patrol-landed.toml --wake light --format json"
    [isr-fixed]="mission missions/.tbm850-isr-patrol-fixed.toml --wake light --format json"
    [isr-displaced]="mission missions/.tbm850-isr-patrol-landed.toml --wake displaced --format json"
    [isr-takeoff]="mission missions/tbm850-isr-patrol.toml --format json"
    [isr-fixed-displaced]="mission missions/.tbm850-isr-patrol-fixed.toml --wake displaced --format json"
    [sweep]="sweep missions/tbm850-loiter-dash.toml --vary dash.speed=220kt..320kt:8 --vary loiter.duration=1h..6h:5 --threads 1 --format csv"
    [map]="map missions/props/beech1900d.toml -J 0.2..2.2:401 --pitch 26deg --rpm 1725 --wake light --format csv"
    [isr-sweep]="sweep missions/.tbm850-isr-patrol-fixed.toml --vary dash.speed=250kt..300kt:6 --vary loiter.duration=1h..4h:4 --threads 1 --format csv"
    [beech-parametric]="mission missions/.beech1900d-parametric.toml --format json"
    [beech-tables]="mission missions/.beech1900d-naca4412.toml --format json"
    [beech-parametric-displaced]="mission missions/.beech1900d-parametric.toml --wake displaced --format json"
    [beech-tables-displaced]="mission missions/.beech1900d-naca4412.toml --wake displaced --format json"
    [map-displaced]="map missions/props/beech1900d.toml -J 0.2..2.2:401 --pitch 26deg --rpm 1725 --wake displaced --format csv"
)
order=(tbm tbm-fixed tbm-mechanism-1 tbm-mechanism-2 tbm-mechanism-3 isr isr-fixed sweep map
    isr-displaced isr-fixed-displaced map-displaced beech-parametric beech-tables
    beech-parametric-displaced beech-tables-displaced isr-sweep isr-takeoff)
[ "$#" -gt 0 ] && order=("$@")

# Inclusive instructions of one function in a callgrind profile (0 when it is not there).
inclusive() {
    local count
    count="$(callgrind_annotate --inclusive=yes "$1" 2>/dev/null |
        awk -v f="$2" '!found && (index($0, f " ") || index($0, f "[")) { gsub(",", "", $1); print $1; found = 1 }')"
    echo "${count:-0}"
}

printf '%-16s %15s  %s\n' name instructions command
for name in "${order[@]}"; do
    args="${commands[$name]:?unknown command $name (tbm, tbm-fixed, tbm-mechanism-1..3, isr, isr-fixed, sweep, map, isr-displaced, isr-fixed-displaced, map-displaced, beech-parametric, beech-tables, beech-parametric-displaced, beech-tables-displaced, isr-sweep)}"
    # shellcheck disable=SC2086
    RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out/$name.out" \
        "$bin" $args >/dev/null 2>"$out/$name.log"
    total="$(sed -nE 's/.*Collected : ([0-9]+).*/\1/p' "$out/$name.log")"
    printf '%-16s %15s  proptrade %s\n' "$name" "$(printf "%'d" "$total")" "$args"
    if [[ "$name" == tbm-mechanism-* ]]; then
        # The mechanism's design against the best fixed blade's, in the same process.
        fixed="$(inclusive "$out/$name.out" 'settled::best_fixed_twist_settled::{{closure}}')"
        mechanism="$(inclusive "$out/$name.out" 'settled::best_mechanism_settled::{{closure}}')"
        printf '%-16s %15s  of it the mechanism (best_mechanism_settled), against %s for the best fixed blade\n' \
            "" "$(printf "%'d" "$mechanism")" "$(printf "%'d" "$fixed")"
    fi
done
