"""OpenMDAO: drive a propeller's blade angle to a thrust with Newton's method.

PropellerAnalysis flies the TBM 850 blade at J = 1, 2000 rpm; a BalanceComp sets its blade
angle at x = 0.75 so that the thrust is 3000 N. The pitch it converges to is the one that
`proptrade analyze missions/props/tbm850.toml -J 1 --rpm 2000 --thrust "3000 N"` finds.

    python python/examples/openmdao_thrust.py      (from the repository root)
"""

import openmdao.api as om

import proptrade
from proptrade.openmdao import PropellerAnalysis

prop = proptrade.Propeller.from_toml("missions/props/tbm850.toml")

prob = om.Problem(reports=False)
model = prob.model
model.add_subsystem("prop", PropellerAnalysis(propeller=prop), promotes=["*"])
model.add_subsystem(
    "balance",
    om.BalanceComp("blade_angle", units="deg", eq_units="N", lhs_name="thrust", rhs_val=3000.0, val=35.0),
    promotes=["*"],
)
model.nonlinear_solver = om.NewtonSolver(solve_subsystems=False, atol=1e-9, rtol=1e-14, maxiter=30, iprint=2)
model.linear_solver = om.DirectSolver()
prob.setup()
prob.set_val("advance_ratio", 1.0)
prob.set_val("rpm", 2000.0, units="rpm")
prob.run_model()

print(f"blade angle {prob.get_val('blade_angle', units='deg')[0]:.9f} deg, "
      f"thrust {prob.get_val('thrust', units='N')[0]:.6f} N, CP {prob.get_val('cp')[0]:.6f}")
reference = prop.analyze(advance_ratio=1.0, rpm=2000, thrust="3000 N")
print(f"analyze --thrust:  {reference.beta75_deg:.9f} deg")
