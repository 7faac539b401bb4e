"""The OpenMDAO components: their finite-difference partials against OpenMDAO's own check
(another step and another difference: it fails where the engine's outputs are noisy or
kinked at the scale of the steps), and a problem that drives the blade angle to a thrust
with Newton's method, against `analyze --thrust`."""

import pytest

om = pytest.importorskip("openmdao.api")
from openmdao.utils.assert_utils import assert_check_partials  # noqa: E402

from conftest import TBM_PROP, cli_json  # noqa: E402
from proptrade.openmdao import PropellerAnalysis, TwistDesign  # noqa: E402


def problem(component, **values):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", component, promotes=["*"])
    prob.setup()
    for name, value in values.items():
        prob.set_val(name, value)
    prob.run_model()
    return prob


@pytest.mark.parametrize("wake", ["displaced", "light"])
@pytest.mark.parametrize("altitude", [0.0, 3000.0])
def test_analysis_partials(tbm, wake, altitude):
    prob = problem(
        PropellerAnalysis(propeller=tbm, wake=wake),
        advance_ratio=1.0, rpm=2000.0, altitude=altitude, blade_angle=30.0,
    )
    # OpenMDAO's check by central differences with absolute steps of 1e-4 (in J, rpm, m,
    # deg) against the component's relative steps of 1e-4 (1 m in altitude): default
    # tolerances (1e-6). A smaller step drowns the altitude derivative (-45 W/m of 485 kW)
    # in rounding: 1e-16 x 5e5 W / 1e-6 m is already 1e-6 of it.
    data = prob.check_partials(method="fd", form="central", step=1e-4, step_calc="abs",
                               out_stream=None)
    assert_check_partials(data)
    assert prob.get_val("thrust")[0] == pytest.approx(
        tbm.analyze(advance_ratio=1.0, rpm=2000, altitude=altitude, pitch="30 deg", wake=wake).thrust_n,
        rel=1e-15,
    )


@pytest.mark.parametrize("mode, value", [("thrust", 3000.0), ("power", 300e3)])
def test_design_partials(tbm, mode, value):
    prob = problem(
        TwistDesign(propeller=tbm, mode=mode),
        advance_ratio=1.0, rpm=2000.0, altitude=1000.0, **{mode: value},
    )
    data = prob.check_partials(method="fd", form="central", step=1e-6, step_calc="rel_avg",
                               out_stream=None)
    assert_check_partials(data)
    optimum = tbm.optimize(advance_ratio=1.0, rpm=2000, altitude=1000.0, **{mode: value})
    assert list(prob.get_val("beta")) == optimum.stations["beta_deg"].to_list()


def test_newton_drives_the_blade_angle_to_a_thrust(tbm):
    prob = om.Problem(reports=False)
    model = prob.model
    model.add_subsystem("prop", PropellerAnalysis(propeller=tbm), promotes=["*"])
    model.add_subsystem(
        "balance",
        om.BalanceComp("blade_angle", units="deg", eq_units="N", lhs_name="thrust",
                       rhs_val=3000.0, val=35.0),
        promotes=["*"],
    )
    model.nonlinear_solver = om.NewtonSolver(solve_subsystems=False, atol=1e-9, rtol=1e-14,
                                             maxiter=30, iprint=-1, err_on_non_converge=True)
    model.linear_solver = om.DirectSolver()
    prob.setup()
    prob.set_val("advance_ratio", 1.0)
    prob.set_val("rpm", 2000.0)
    prob.run_model()
    reference = cli_json("analyze", TBM_PROP, "-J", "1.0", "--rpm", "2000", "--thrust", "3000 N")
    # Newton stops at a thrust residual of 1e-9 N, dT/dbeta is about 600 N/deg: the pitch
    # agrees to about 1e-12 deg; 1e-9 deg leaves room for the re-pitch's own tolerance.
    assert prob.get_val("blade_angle")[0] == pytest.approx(reference["beta75_deg"], abs=1e-9)
    assert prob.get_val("thrust")[0] == pytest.approx(3000.0, abs=1e-8)


def test_the_example_converges_to_the_command_lines_pitch():
    import subprocess
    import sys

    from conftest import REPO

    done = subprocess.run([sys.executable, "python/examples/openmdao_thrust.py"], cwd=REPO,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lines = [l for l in done.stdout.splitlines() if "deg" in l]
    ours, reference = (l.split("deg")[0].split()[-1] for l in lines[-2:])
    assert ours == reference, done.stdout
