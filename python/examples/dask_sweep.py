"""A proptrade sweep split into shards that run as Dask tasks, then merged.

Each task runs one part of the grid (``sweep(..., shard="I/N", out=PART)``, as
``proptrade sweep --shard I/N --out PART`` does on a Slurm array) and the parts are joined
by the same merge as ``proptrade merge``: the merged sweep.csv is byte for byte the
unsharded sweep's.

    python dask_sweep.py ../../missions/tbm850-loiter-dash.toml out/sweep \\
        --vary dash.speed=220kt..320kt:8 --vary loiter.duration=1h..6h:5 --shards 4

Without ``--scheduler`` it starts a LocalCluster on this machine; with
``--scheduler tcp://host:8786`` it runs on that Dask cluster (its workers need proptrade
installed and the mission file at the same path).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path
from typing import Dict, List

import proptrade


def run_part(mission: str, vary: Dict[str, str], shard: str, out: str) -> str:
    """One Dask task: one part of the sweep, written to ``out``; returns ``out``."""
    import proptrade  # imported on the worker

    # One engine thread per task: Dask runs the tasks side by side.
    proptrade.sweep(proptrade.Mission.from_toml(mission), vary, shard=shard, out=out, threads=1)
    return out


def sweep_on_dask(
    client, mission: str, vary: Dict[str, str], shards: int, out: str, parts_dir: str
) -> Path:
    """Runs the sweep as ``shards`` Dask tasks and merges their parts into ``out``;
    returns the merged sweep.csv."""
    mission = str(Path(mission).resolve())
    futures = [
        client.submit(
            run_part,
            mission,
            vary,
            f"{i}/{shards}",
            str(Path(parts_dir) / f"part{i}"),
            pure=False,
        )
        for i in range(1, shards + 1)
    ]
    parts: List[str] = client.gather(futures)
    return proptrade.merge(out, parts)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mission", help="mission file (TOML)")
    parser.add_argument("out", help="folder for the merged sweep")
    parser.add_argument(
        "--vary", action="append", required=True, help="SEGMENT.FIELD=START..END:COUNT"
    )
    parser.add_argument("--shards", type=int, default=4, help="parts (Dask tasks)")
    parser.add_argument("--scheduler", help="a Dask scheduler's address (default: a LocalCluster)")
    args = parser.parse_args()
    vary = dict(v.split("=", 1) for v in args.vary)

    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
    with client, tempfile.TemporaryDirectory() as parts_dir:
        merged = sweep_on_dask(client, args.mission, vary, args.shards, args.out, parts_dir)
    print(f"wrote {merged}")


if __name__ == "__main__":
    main()
