"""`proptrade.paper` writes the report `proptrade paper` writes (issue 38: every command
goes through the library's api, paper included)."""

import pytest

import proptrade
from conftest import BEECH_PROP, run_cli


def test_paper_writes_the_commands_report(tmp_path):
    report = proptrade.paper(BEECH_PROP, out=tmp_path / "py")
    assert report == tmp_path / "py" / "paper.md"
    run_cli("paper", BEECH_PROP, "--out", tmp_path / "cli")
    written = sorted(p.name for p in (tmp_path / "py").iterdir())
    assert written == sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert "paper.md" in written
    for name in written:
        if name.endswith((".md", ".csv")):
            assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text(), name


def test_paper_refuses_the_displaced_wake(tmp_path):
    with pytest.raises(proptrade.InputError, match="^wake: .*light"):
        proptrade.paper(BEECH_PROP, out=tmp_path / "p", wake="displaced")
