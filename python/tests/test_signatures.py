"""Every long option of the command line is a keyword of the Python function of the same
name (issue 38: one schema per request; dashes as underscores; `--help` and `--format`
are the command line's own), and the stubs list the same keywords as the functions."""

import ast
import inspect
import re
from pathlib import Path

import pytest

import proptrade
from conftest import run_cli

COMMANDS = ["analyze", "optimize", "design", "map", "polar", "goldstein", "mission", "sweep", "paper"]


@pytest.mark.parametrize("command", COMMANDS)
def test_every_option_is_a_keyword(command):
    flags = set(re.findall(r"--([a-z][a-z0-9-]*)", run_cli(command, "--help")))
    flags -= {"help", "format"}
    assert flags, command
    keywords = set(inspect.signature(getattr(proptrade, command)).parameters)
    missing = sorted(f for f in flags if f.replace("-", "_") not in keywords)
    assert not missing, f"{command}: options without a keyword: {missing}"


def test_the_stubs_list_the_functions_keywords():
    stub = ast.parse((Path(proptrade.__file__).parent / "__init__.pyi").read_text())
    stubbed = {
        f.name: [a.arg for a in f.args.args + f.args.kwonlyargs]
        for f in stub.body
        if isinstance(f, ast.FunctionDef)
    }
    for name in COMMANDS + ["merge"]:
        assert name in stubbed, name
        assert stubbed[name] == list(inspect.signature(getattr(proptrade, name)).parameters), name
