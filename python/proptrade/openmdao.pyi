import openmdao.api as om

class PropellerAnalysis(om.ExplicitComponent):
    """Inputs: advance_ratio (or speed [m/s] with use_speed=True), rpm, altitude [m],
    blade_angle [deg]. Outputs: ct, cp, efficiency, thrust [N], power [W]. Options:
    propeller, tip_loss, compressibility, stations, wake, use_speed."""

class TwistDesign(om.ExplicitComponent):
    """Inputs: advance_ratio, rpm, altitude [m], and thrust [N] (mode="thrust") or power
    [W] (mode="power"). Outputs: cp or ct, efficiency, beta [deg] at the stations."""
