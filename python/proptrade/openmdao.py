"""proptrade as OpenMDAO components.

- :class:`PropellerAnalysis`: a propeller file's blade at one condition and collective
  setting; inputs advance ratio (or airspeed), rpm, altitude and the blade angle at
  x = 0.75; outputs CT, CP, efficiency, thrust and power.
- :class:`TwistDesign`: the optimum twist at one condition for a thrust (minimum power)
  or a shaft power (maximum thrust); outputs the optimum's CP or CT, its efficiency and
  its blade angles at the stations.

The engine has no analytic derivatives of these outputs, so both components declare
their partials by finite differences (central, with a step that lies well above the
engine's solver tolerances: its wake and re-pitch iterations settle to about 1e-10).

    import openmdao.api as om
    import proptrade
    from proptrade.openmdao import PropellerAnalysis

    prob = om.Problem()
    prob.model.add_subsystem("prop", PropellerAnalysis(
        propeller=proptrade.Propeller.from_toml("missions/props/tbm850.toml")), promotes=["*"])
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import Propeller, analyze, optimize

# Central differences with a relative step of 1e-4 (3e-3 deg on a 30-deg blade angle, 0.2 rpm
# at 2000 rpm): the truncation error of the derivative is then near 1e-8 relative, and the
# engine's iteration noise (its wake and re-pitch iterations settle to about 1e-10) far
# below it. The altitude, often 0, takes an absolute step of 1 m instead (ISA is smooth on
# that scale; a relative step at 0 would be none).
_FD = dict(method="fd", form="central", step=1e-4, step_calc="rel_avg")
_FD_ALTITUDE = dict(method="fd", form="central", step=1.0, step_calc="abs")


def _declare_fd(component: om.ExplicitComponent, inputs) -> None:
    for name in inputs:
        component.declare_partials("*", name, **(_FD_ALTITUDE if name == "altitude" else _FD))


def _model_options(component: om.ExplicitComponent) -> dict:
    return {
        name: component.options[name]
        for name in ("tip_loss", "compressibility", "stations", "wake")
        if component.options[name] is not None
    }


def _declare_model_options(component: om.ExplicitComponent) -> None:
    component.options.declare("propeller", types=Propeller, desc="the propeller")
    component.options.declare(
        "tip_loss", default=None, allow_none=True, desc="goldstein, prandtl or none"
    )
    component.options.declare(
        "compressibility",
        default=None,
        allow_none=True,
        desc="kaplan, prandtl-glauert or none",
    )
    component.options.declare(
        "stations", default=None, allow_none=True, desc="Gauss-Legendre stations (default 40)"
    )
    component.options.declare(
        "wake", default=None, allow_none=True, desc="displaced (default) or light"
    )


class PropellerAnalysis(om.ExplicitComponent):
    """A propeller file's blade at one condition, re-pitched to a blade angle at x = 0.75.

    Inputs: ``advance_ratio`` (or ``speed`` [m/s] with ``use_speed=True``), ``rpm``,
    ``altitude`` [m], ``blade_angle`` [deg]. Outputs: ``ct``, ``cp``, ``efficiency``,
    ``thrust`` [N], ``power`` [W].
    """

    def initialize(self):
        _declare_model_options(self)
        self.options.declare(
            "use_speed", default=False, types=bool, desc="airspeed input instead of J"
        )

    def setup(self):
        if self.options["use_speed"]:
            self.add_input("speed", val=50.0, units="m/s", desc="airspeed")
        else:
            self.add_input("advance_ratio", val=1.0, desc="J = V/(n D)")
        self.add_input("rpm", val=2000.0, units="rpm", desc="rotational speed")
        self.add_input("altitude", val=0.0, units="m", desc="geometric altitude, ISA 1976")
        self.add_input("blade_angle", val=30.0, units="deg", desc="blade angle at x = 0.75")
        self.add_output("ct", val=0.1, desc="thrust coefficient T/(rho n^2 D^4)")
        self.add_output("cp", val=0.1, desc="power coefficient P/(rho n^3 D^5)")
        self.add_output("efficiency", val=0.8, desc="J CT/CP")
        self.add_output("thrust", val=1000.0, units="N")
        self.add_output("power", val=1e5, units="W")
        speed = "speed" if self.options["use_speed"] else "advance_ratio"
        _declare_fd(self, (speed, "rpm", "altitude", "blade_angle"))

    def compute(self, inputs, outputs):
        condition = (
            {"speed": float(inputs["speed"][0])}
            if self.options["use_speed"]
            else {"advance_ratio": float(inputs["advance_ratio"][0])}
        )
        result = analyze(
            self.options["propeller"],
            rpm=float(inputs["rpm"][0]),
            altitude=float(inputs["altitude"][0]),
            pitch=f"{float(inputs['blade_angle'][0])!r} deg",
            **condition,
            **_model_options(self),
        )
        outputs["ct"] = result.ct
        outputs["cp"] = result.cp
        # Braking and windmilling points have no propulsive efficiency; 0 keeps the
        # output defined there (the thrust and power carry the sign).
        outputs["efficiency"] = result.efficiency if result.efficiency is not None else 0.0
        outputs["thrust"] = result.thrust_n
        outputs["power"] = result.power_w


class TwistDesign(om.ExplicitComponent):
    """The optimum twist at one condition, by the Euler-Lagrange equation.

    ``mode="thrust"`` (minimum power at the input ``thrust`` [N]) or ``mode="power"``
    (maximum thrust at the input ``power`` [W]). Inputs also ``advance_ratio``, ``rpm``,
    ``altitude`` [m]. Outputs: ``cp`` (thrust mode) or ``ct`` (power mode),
    ``efficiency``, and ``beta`` [deg], the optimum blade angles at the stations
    ``stations`` (default 40; their radii are the output's metadata ``x``).
    """

    def initialize(self):
        _declare_model_options(self)
        self.options.declare("mode", default="thrust", values=("thrust", "power"))

    def setup(self):
        n = self.options["stations"] or 40
        self.add_input("advance_ratio", val=1.0, desc="J = V/(n D)")
        self.add_input("rpm", val=2000.0, units="rpm")
        self.add_input("altitude", val=0.0, units="m")
        if self.options["mode"] == "thrust":
            self.add_input("thrust", val=1000.0, units="N", desc="thrust to give")
            self.add_output("cp", val=0.1, desc="power coefficient of the optimum")
        else:
            self.add_input("power", val=1e5, units="W", desc="shaft power to absorb")
            self.add_output("ct", val=0.1, desc="thrust coefficient of the optimum")
        self.add_output("efficiency", val=0.8)
        self.add_output("beta", val=np.zeros(n), units="deg", desc="optimum blade angles")
        _declare_fd(self, ("advance_ratio", "rpm", "altitude", self.options["mode"]))

    def compute(self, inputs, outputs):
        mode = self.options["mode"]
        target = {mode: float(inputs[mode][0])}
        result = optimize(
            self.options["propeller"],
            advance_ratio=float(inputs["advance_ratio"][0]),
            rpm=float(inputs["rpm"][0]),
            altitude=float(inputs["altitude"][0]),
            **target,
            **_model_options(self),
        )
        if mode == "thrust":
            outputs["cp"] = result.cp
        else:
            outputs["ct"] = result.ct
        outputs["efficiency"] = result.efficiency if result.efficiency is not None else 0.0
        outputs["beta"] = result.stations["beta_deg"].to_numpy()
