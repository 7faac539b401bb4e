"""analyze, optimize, map, polar and goldstein against the command line's JSON for the same
input: equal to the last digit (the same engine; this checks that every keyword reaches
it as the flag does)."""

import io

import polars as pl
import pytest
from polars.testing import assert_frame_equal

import proptrade
from conftest import BEECH_PROP, TBM_PROP, cli_json, run_cli


def csv_frame(text: str, schema: pl.Schema | None = None) -> pl.DataFrame:
    """The CSV as a frame; with `schema`, read as those types (a column with no value, such
    as the figure of merit of a map above J = 0.3, has no type of its own in CSV)."""
    return pl.read_csv(io.StringIO(text), infer_schema_length=None, schema=schema)


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        (dict(advance_ratio=1.0, rpm=2000, pitch="30 deg"), ["-J", "1.0", "--rpm", "2000", "--pitch", "30 deg"]),
        (
            dict(speed="150 kt", rpm=2000, altitude="5000 ft", thrust="3000 N", wake="light"),
            ["--speed", "150 kt", "--rpm", "2000", "--altitude", "5000 ft", "--thrust", "3000 N", "--wake", "light"],
        ),
        (
            dict(advance_ratio=0.8, rpm=2000, power_coefficient=0.1, tip_loss="prandtl", stations=24),
            ["-J", "0.8", "--rpm", "2000", "--power-coefficient", "0.1", "--tip-loss", "prandtl", "--stations", "24"],
        ),
    ],
)
def test_analyze_equals_the_command_line(tbm, kwargs, flags):
    result = tbm.analyze(**kwargs)
    assert result.data == cli_json("analyze", TBM_PROP, *flags)
    assert_frame_equal(result.stations, csv_frame(run_cli("analyze", TBM_PROP, *flags, "--format", "csv")))


def test_si_numbers_are_the_unit_strings_in_si(tbm):
    # 150 kt = 77.1666... m/s; 5000 ft = 1524 m; 3000 N. The same condition either way.
    by_text = tbm.analyze(speed="150 kt", rpm=2000, altitude="5000 ft", thrust="3000 N")
    by_si = tbm.analyze(speed=150 * 1852 / 3600, rpm=2000, altitude=1524.0, thrust=3000.0)
    assert by_si.ct == pytest.approx(by_text.ct, rel=1e-12)
    assert by_si.beta75_deg == pytest.approx(by_text.beta75_deg, rel=1e-12)


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        (dict(advance_ratio=1.0, rpm=2000), ["-J", "1.0", "--rpm", "2000"]),
        (dict(speed="300 kt", rpm=2000, power="850 hp", wake="light"), ["--speed", "300 kt", "--rpm", "2000", "--power", "850 hp", "--wake", "light"]),
        (dict(advance_ratio=1.0, rpm=2000, thrust_coefficient=0.08), ["-J", "1.0", "--rpm", "2000", "--thrust-coefficient", "0.08"]),
        (dict(advance_ratio=1.0, rpm=2000, multiplier=0.9), ["-J", "1.0", "--rpm", "2000", "--multiplier", "0.9"]),
    ],
)
def test_optimize_equals_the_command_line(tbm, kwargs, flags):
    result = tbm.optimize(**kwargs)
    assert result.data == cli_json("optimize", TBM_PROP, *flags)


def test_written_optimum_analyses_back_to_its_figures(tbm, tmp_path):
    optimum = tbm.optimize(advance_ratio=1.0, rpm=2000, thrust="3000 N")
    path = optimum.write(tmp_path / "blade.toml")
    # The blade file that the command line writes is the same text.
    run_cli("optimize", TBM_PROP, "-J", "1.0", "--rpm", "2000", "--thrust", "3000 N",
            "--write-blade", tmp_path / "cli.toml")
    assert path.read_text() == (tmp_path / "cli.toml").read_text()
    again = proptrade.Propeller.from_toml(path).analyze(advance_ratio=1.0, rpm=2000)
    # The file holds the blade angles to the digits written; the re-analysis agrees to
    # the solver's tolerance, far below any figure printed.
    assert again.ct == pytest.approx(optimum.ct, rel=1e-6)
    assert again.cp == pytest.approx(optimum.cp, rel=1e-6)
    # The command line's policy (api::write_new_file), in Python's terms.
    with pytest.raises(proptrade.InputError, match=r"^path: .*exists; add force to replace it"):
        optimum.write(path)
    with pytest.raises(proptrade.InputError, match="is a folder"):
        optimum.write(tmp_path)
    assert optimum.write(path, force=True) == path


def test_map_polar_and_goldstein_equal_the_command_line(tbm):
    beech = proptrade.Propeller.from_toml(BEECH_PROP)
    result = beech.map(advance_ratio="0.4..2.0:5", rpm=1725, pitch=["20 deg", "26 deg"], wake="light")
    assert result.data == cli_json(
        "map", BEECH_PROP, "-J", "0.4..2.0:5", "--rpm", "1725", "--pitch", "20 deg", "--pitch", "26 deg", "--wake", "light"
    )
    assert_frame_equal(
        result.table,
        csv_frame(run_cli("map", BEECH_PROP, "-J", "0.4..2.0:5", "--rpm", "1725", "--pitch", "20 deg",
                          "--pitch", "26 deg", "--wake", "light", "--format", "csv"), result.table.schema),
    )
    polar = tbm.polar(x=0.6, rpm=2000, advance_ratio=1.2, alpha=[-4, 12, 1])
    assert polar.data == cli_json("polar", TBM_PROP, "--x", "0.6", "--rpm", "2000", "-J", "1.2",
                                  "--alpha", "-4", "12", "1")
    flap = tbm.polar(reynolds=2e6, mach=0.3, flap_chord=0.2, flap_deflection="5 deg")
    assert flap.data == cli_json("polar", TBM_PROP, "--reynolds", "2e6", "--mach", "0.3",
                                 "--flap-chord", "0.2", "--flap-deflection", "5 deg")
    g = proptrade.goldstein(3, inv_pitch=2.5, x=[0.5, 0.9, 1.0])
    assert g.data == cli_json("goldstein", "--blades", "3", "--inv-pitch", "2.5", "--x", "0.5,0.9,1.0")
    assert g.table["goldstein_g0"].to_list() == [p["goldstein_g0"] for p in g.data["points"]]


def test_from_dict_is_the_file(tbm):
    import tomllib

    table = tomllib.loads(TBM_PROP.read_text())
    from_dict = proptrade.Propeller.from_dict(table, base=TBM_PROP.parent)
    assert from_dict.name == tbm.name
    a = from_dict.analyze(advance_ratio=1.0, rpm=2000)
    assert a.data == tbm.analyze(advance_ratio=1.0, rpm=2000).data
    # The [propeller] table alone is the same propeller.
    alone = proptrade.Propeller.from_dict(table["propeller"])
    assert alone.diameter == tbm.diameter


def test_optimize_writes_the_blade_as_the_command_does(tmp_path):
    flags = dict(advance_ratio=1.0, rpm=2000, thrust="3000 N")
    proptrade.optimize(TBM_PROP, **flags, write_blade=tmp_path / "py.toml")
    run_cli("optimize", TBM_PROP, "-J", "1.0", "--rpm", "2000", "--thrust", "3000 N",
            "--write-blade", tmp_path / "cli.toml")
    assert (tmp_path / "py.toml").read_text() == (tmp_path / "cli.toml").read_text()
    # Refused before the optimisation, as the command refuses it.
    with pytest.raises(proptrade.InputError, match="exists; add force"):
        proptrade.optimize(TBM_PROP, **flags, write_blade=tmp_path / "py.toml")
    proptrade.optimize(TBM_PROP, **flags, write_blade=tmp_path / "py.toml", force=True)


def test_design_equals_the_command_line_and_analyses_back(tmp_path):
    from conftest import REPO

    prop = REPO / "missions/props/beech1900d-parametric.toml"
    flags = ["--speed", "180 kt", "--rpm", "1580", "--altitude", "7500 ft", "--power", "1000 hp",
             "--design-cl", "0.8,0.4"]
    designed = proptrade.design(prop, speed="180 kt", rpm=1580, altitude="7500 ft",
                                power="1000 hp", design_cl="0.8,0.4",
                                write_blade=tmp_path / "blade.toml", plot=tmp_path / "blade.svg")
    assert designed.data == cli_json("design", prop, *flags)
    assert_frame_equal(designed.stations, csv_frame(run_cli("design", prop, *flags, "--format", "csv")))
    assert (tmp_path / "blade.svg").read_text().startswith("<svg")
    again = proptrade.Propeller.from_toml(tmp_path / "blade.toml").analyze(
        speed="180 kt", rpm=1580, altitude="7500 ft", power="1000 hp")
    assert again.ct == pytest.approx(designed.data["ct"], rel=1e-6)
    with pytest.raises(proptrade.InputError, match="design-cl|design_cl"):
        proptrade.design(prop, speed="180 kt", rpm=1580, power="1000 hp", design_cl="9")
