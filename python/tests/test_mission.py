"""Mission studies and sweeps from Python against the command line: every table of
`mission --out` (every column, every value), the JSON summary, the sweep table."""

import io
import threading
import time

import polars as pl
import pytest
from polars.testing import assert_frame_equal

import proptrade
from conftest import TBM_MISSION, cli_json, run_cli

@pytest.fixture(scope="module")
def tbm_study():
    return proptrade.Mission.from_toml(TBM_MISSION).run()


def test_tables_equal_the_files_of_mission_out(tbm_study, tmp_path):
    out = tmp_path / "tbm"
    run_cli("mission", TBM_MISSION, "--out", out)
    written = sorted(p.stem for p in out.glob("*.csv"))
    assert sorted(tbm_study.tables) == written
    for name, table in tbm_study.tables.items():
        csv = pl.read_csv(out / f"{name}.csv", infer_schema_length=None)
        # CSV holds no types: compare the values, each exactly (the CSV is written with
        # the shortest text that reads back to the same float).
        assert_frame_equal(table, csv, check_dtypes=False, check_exact=True), name
        # The Parquet file is the same table, types and all.
        assert_frame_equal(table, pl.read_parquet(out / f"{name}.parquet")), name
    assert tbm_study.designs.equals(tbm_study.tables["designs"])


def test_a_fuel_mission_with_mechanisms_equals_the_command_line(tmp_path):
    # The ISR patrol: a take-off run, climb, cruise and loiter legs in fuel, engine limits,
    # mechanisms (the displaced wake: a take-off starts from rest, which the light wake
    # cannot fly).
    from conftest import REPO

    isr = REPO / "missions/tbm850-isr-patrol.toml"
    study = proptrade.Mission.from_toml(isr).run()
    run_cli("mission", isr, "--out", tmp_path / "isr")
    assert "takeoff" in study.tables
    assert sorted(study.tables) == sorted(p.stem for p in (tmp_path / "isr").glob("*.csv"))
    for name, table in study.tables.items():
        csv = pl.read_csv(tmp_path / "isr" / f"{name}.csv", infer_schema_length=None)
        assert_frame_equal(table, csv, check_dtypes=False, check_exact=True)
    assert study.verdict["measure"] == "fuel"
    assert study.summary == cli_json("mission", isr)


def test_summary_and_verdict_equal_the_command_line(tbm_study):
    assert tbm_study.summary == cli_json("mission", TBM_MISSION)
    assert tbm_study.verdict == tbm_study.summary["verdict"]
    assert tbm_study.verdict["shaft_energy_saving_percent"] > 0


def test_study_writes_the_report(tbm_study, tmp_path):
    out = tbm_study.write(tmp_path / "report")
    assert (out / "report.md").is_file() and (out / "twist.svg").is_file()
    with pytest.raises(proptrade.InputError, match="units"):
        tbm_study.write(tmp_path / "other", units="imperial")
    assert "Variable twist saves" in tbm_study.text()


def test_from_dict_and_overrides(tbm_study):
    import tomllib

    table = tomllib.loads(TBM_MISSION.read_text())
    study = proptrade.Mission.from_dict(table, base=TBM_MISSION.parent).run()
    assert study.summary == tbm_study.summary
    displaced = proptrade.Mission.from_toml(TBM_MISSION).run(wake="displaced", stations=24)
    assert displaced.summary == cli_json("mission", TBM_MISSION, "--wake", "displaced", "--stations", "24")


def test_mechanisms_and_authority_equal_the_command_line(tmp_path):
    study = proptrade.Mission.from_toml(TBM_MISSION).run(authority=[1, 4])
    assert study.summary == cli_json("mission", TBM_MISSION, "--authority", "1,4")
    run_cli("mission", TBM_MISSION, "--authority", "1,4", "--out", tmp_path / "a")
    for name in ("mechanisms", "mechanism_segments", "authority"):
        csv = pl.read_csv(tmp_path / "a" / f"{name}.csv", infer_schema_length=None)
        assert_frame_equal(study.tables[name], csv, check_dtypes=False, check_exact=True)


def test_sweep_equals_the_command_line():
    vary = {"dash.speed": "220kt..320kt:3", "loiter.duration": "1h..3h:2"}
    table = proptrade.sweep(proptrade.Mission.from_toml(TBM_MISSION), vary, threads=2)
    csv = run_cli("sweep", TBM_MISSION, "--vary", "dash.speed=220kt..320kt:3",
                  "--vary", "loiter.duration=1h..3h:2", "--format", "csv")
    assert_frame_equal(table, pl.read_csv(io.StringIO(csv), infer_schema_length=None),
                       check_dtypes=False, check_exact=True)
    assert table.height == 6


def test_the_engine_runs_without_the_gil():
    # While a sweep runs in one Python thread, another keeps running Python code: with
    # the GIL held through the engine's call it could not take a step until the end.
    mission = proptrade.Mission.from_toml(TBM_MISSION)
    steps = []
    done = threading.Event()

    def work():
        mission.sweep({"dash.speed": "220kt..320kt:24"}, threads=1, wake="displaced")
        done.set()

    worker = threading.Thread(target=work)
    start = time.perf_counter()
    worker.start()
    while not done.is_set():
        steps.append(time.perf_counter() - start)
        time.sleep(0.001)
    worker.join()
    took = time.perf_counter() - start
    # The sweep takes well over 50 ms; a thread that ran along took a step in every
    # millisecond or so of it (a tenth of them is ample against a busy machine).
    assert took > 0.05
    assert len(steps) > took / 0.001 / 10


def test_maps_are_a_stage_of_the_study(tmp_path):
    """Issue 35: the blades' maps are computed by the study (``maps=True``), not by the
    report: the study's ``blade_maps`` table holds, for each blade, the rows that
    ``mission --out`` draws in ``maps/BLADE.csv``, value for value."""
    study = proptrade.Mission.from_toml(TBM_MISSION).run(maps=True)
    maps = study.tables["blade_maps"]
    out = tmp_path / "tbm"
    run_cli("mission", TBM_MISSION, "--out", out)
    blades = sorted(maps["blade"].unique().to_list())
    assert blades == sorted(p.stem for p in (out / "maps").glob("*.csv"))
    for blade in blades:
        csv = pl.read_csv(out / "maps" / f"{blade}.csv", infer_schema_length=None)
        mine = maps.filter(pl.col("blade") == blade).drop("blade")
        assert_frame_equal(mine, csv, check_dtypes=False, check_exact=True), blade
    # Without maps=True the study has none (they cost a map per blade).
    assert "blade_maps" not in proptrade.Mission.from_toml(TBM_MISSION).run().tables


def test_mission_function_is_the_command(tmp_path):
    study = proptrade.mission(TBM_MISSION, out=tmp_path / "report")
    assert study.summary == cli_json("mission", TBM_MISSION)
    assert (tmp_path / "report" / "report.md").exists()
    with pytest.raises(TypeError, match="mission must be a proptrade.Mission"):
        proptrade.mission(3)
