"""The Dask example: a sweep split into shards run as tasks on a LocalCluster, merged by
the same merge as `proptrade merge`, byte for byte the unsharded sweep."""

import sys
from pathlib import Path

import pytest

distributed = pytest.importorskip("dask.distributed")

import proptrade  # noqa: E402
from conftest import REPO, TBM_MISSION  # noqa: E402

sys.path.insert(0, str(REPO / "python/examples"))
from dask_sweep import sweep_on_dask  # noqa: E402


def test_sharded_on_dask_equals_the_unsharded_sweep(tmp_path):
    vary = {"dash.speed": "220kt..320kt:4", "loiter.duration": "1h..6h:3"}
    whole = tmp_path / "whole"
    proptrade.sweep(proptrade.Mission.from_toml(TBM_MISSION), vary, out=whole, threads=1)
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    with distributed.Client(cluster) as client:
        merged = sweep_on_dask(client, str(TBM_MISSION), vary, 5, str(tmp_path / "merged"),
                               str(tmp_path / "parts"))
    cluster.close()
    assert merged == tmp_path / "merged" / "sweep.csv"
    assert merged.read_bytes() == (whole / "sweep.csv").read_bytes()
    # Every part ran: five shards of a 12-point grid.
    assert len(list(Path(tmp_path / "parts").glob("part*/part.json"))) == 5
