"""Errors as Python exceptions of their kind, with the library's messages in Python's
terms: InputError (bad input, naming the field as its keyword; also a ValueError),
InfeasibleError and ConvergenceError, each a proptrade.Error."""

import pytest

import proptrade
from conftest import TBM_PROP


def test_bad_input_names_the_field(tbm):
    assert issubclass(proptrade.InputError, proptrade.Error)
    with pytest.raises(proptrade.InputError, match=r"^pitch: 'km' is a unit of length"):
        tbm.analyze(advance_ratio=1.0, rpm=2000, pitch="30 km")
    with pytest.raises(proptrade.InputError, match="advance_ratio"):
        tbm.analyze(advance_ratio=1.0, speed="100 kt", rpm=2000)
    with pytest.raises(proptrade.InputError, match="stations: 2 must be from 4 to 2000"):
        tbm.analyze(advance_ratio=1.0, rpm=2000, stations=2)
    with pytest.raises(proptrade.InputError, match="not one of goldstein"):
        tbm.analyze(advance_ratio=1.0, rpm=2000, tip_loss="betz")
    with pytest.raises(proptrade.InputError, match="cannot be given with"):
        tbm.optimize(advance_ratio=1.0, rpm=2000, thrust="3000 N", power="500 hp")


def test_unknown_keywords_are_refused():
    # The package's functions have explicit keywords (a TypeError in Python); the native
    # layer under them refuses a field it does not know by name too.
    from proptrade import _native

    source = ("file", str(TBM_PROP), "", "")
    with pytest.raises(proptrade.InputError, match="bogus: is not an option of analyze"):
        _native.analyze(source, '{"rpm": 2000, "advance_ratio": 1.0, "bogus": 1}')
    with pytest.raises(TypeError):
        proptrade.analyze(proptrade.Propeller.from_toml(TBM_PROP), rpm=2000, bogus=1)


def test_bad_tables_and_files():
    with pytest.raises(proptrade.InputError, match="hub_ratio"):
        proptrade.Propeller.from_dict(
            {"blades": 3, "diameter": "2 m", "hub_ratio": 1.2, "span": {"x": [0.2, 1.0], "chord": [0.1, 0.1]}}
        )
    with pytest.raises(proptrade.InputError, match="cannot read the file"):
        proptrade.Propeller.from_toml("no/such/file.toml")
    with pytest.raises(proptrade.InputError, match="no null"):
        proptrade.Propeller.from_dict({"blades": None})


def test_errors_have_kinds_and_python_terms(tbm):
    # Issue 38: a negative rpm is bad input (the strip model refuses it), raised as
    # InputError, a ValueError, naming the keyword and no command-line flag.
    for kind in (proptrade.InputError, proptrade.InfeasibleError, proptrade.ConvergenceError):
        assert issubclass(kind, proptrade.Error)
    assert issubclass(proptrade.InputError, ValueError)
    with pytest.raises(proptrade.InputError) as caught:
        proptrade.analyze(tbm, rpm=-5, advance_ratio=1)
    assert isinstance(caught.value, ValueError)
    assert "rpm" in str(caught.value) and "--" not in str(caught.value), str(caught.value)
    # A hint that names an option gives its keyword.
    with pytest.raises(proptrade.InputError) as caught:
        proptrade.optimize(tbm, rpm=2000, advance_ratio=0.0, wake="displaced")
    assert "--" not in str(caught.value), str(caught.value)


def test_a_malformed_keyword_is_named_without_json_positions(tbm):
    for kwargs, field in [
        (dict(rpm="abc", advance_ratio=1), "rpm"),
        (dict(rpm=2000, advance_ratio="x"), "advance_ratio"),
        (dict(rpm=2000, advance_ratio=1, stations=2.5), "stations"),
        (dict(rpm=2000, advance_ratio=1, wake="heavy"), "wake"),
    ]:
        with pytest.raises(proptrade.InputError) as caught:
            proptrade.analyze(tbm, **kwargs)
        message = str(caught.value)
        assert message.startswith(f"{field}: "), message
        assert "line 1" not in message and "column" not in message, message


def test_a_propeller_is_an_object_or_a_path(tbm):
    by_path = proptrade.analyze(str(TBM_PROP), rpm=2000, advance_ratio=1.0)
    by_object = proptrade.analyze(tbm, rpm=2000, advance_ratio=1.0)
    assert by_path.data == by_object.data
    assert proptrade.analyze(TBM_PROP, rpm=2000, advance_ratio=1.0).data == by_object.data
    with pytest.raises(TypeError, match="propeller must be a proptrade.Propeller"):
        proptrade.analyze(42, rpm=2000, advance_ratio=1.0)


def test_infeasible_target_is_an_engine_error(tbm):
    with pytest.raises(proptrade.InfeasibleError) as caught:
        tbm.optimize(advance_ratio=1.0, rpm=2000, thrust="200 kN")
    assert "thrust" in str(caught.value).lower()
