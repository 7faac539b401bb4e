#!/usr/bin/env bash
# A sharded proptrade sweep on a Slurm cluster: one array task per part, then one job that
# merges the parts. Submit from the repository (or wherever MISSION and proptrade are):
#
#   sbatch scripts/slurm-sweep.sh            # the array of parts, then the merge
#
# Each task runs `proptrade sweep --shard auto`, which reads its part I/N from
# SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_MIN/MAX (or _COUNT), and writes
# $OUT/part-$SLURM_ARRAY_TASK_ID with a part.json; the merge job (submitted by task 0 with
# a dependency on the whole array) joins them into $OUT/merged, refusing missing or
# duplicate parts and parts of another sweep. Edit the variables below for your study.
#SBATCH --job-name=proptrade-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=proptrade-sweep-%A_%a.log
set -euo pipefail

MISSION="${MISSION:-missions/tbm850-loiter-dash.toml}"
OUT="${OUT:-sweep-parts}"
PROPTRADE="${PROPTRADE:-proptrade}"   # or: cargo run --release --
VARY=(--vary "dash.speed=220kt..320kt:40" --vary "loiter.duration=1h..6h:25")

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
    echo "run this with sbatch (it is a job array script); locally: $PROPTRADE sweep $MISSION ${VARY[*]} --shard 1/8 --out $OUT/part-0" >&2
    exit 2
fi

mkdir -p "$OUT"
$PROPTRADE sweep "$MISSION" "${VARY[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --shard auto --out "$OUT/part-$SLURM_ARRAY_TASK_ID"

# The first task submits the merge, to run when every task of the array has succeeded.
if [ "$SLURM_ARRAY_TASK_ID" = "${SLURM_ARRAY_TASK_MIN:-0}" ]; then
    sbatch --dependency="afterok:$SLURM_ARRAY_JOB_ID" --job-name=proptrade-merge \
        --output=proptrade-merge-%j.log \
        --wrap="$PROPTRADE merge $OUT/merged $OUT/part-*"
fi
