"""Shared fixtures: the repository's inputs and the command line to compare against.

The command is ``$PROPTRADE_BIN`` when set (`.ci/run` points it at the build it tested),
else ``cargo run --quiet --`` in the repository.
"""

import json
import os
import shlex
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
TBM_PROP = REPO / "missions/props/tbm850.toml"
BEECH_PROP = REPO / "missions/props/beech1900d.toml"
TBM_MISSION = REPO / "missions/tbm850-loiter-dash.toml"


def _command():
    given = os.environ.get("PROPTRADE_BIN")
    return shlex.split(given) if given else ["cargo", "run", "--quiet", "--"]


def run_cli(*args: str) -> str:
    """The command's stdout; fails the test with its stderr when it fails."""
    done = subprocess.run(
        _command() + [str(a) for a in args],
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def cli_json(*args: str):
    return json.loads(run_cli(*args, "--format", "json"))


@pytest.fixture(scope="session")
def tbm():
    import proptrade

    return proptrade.Propeller.from_toml(TBM_PROP)
