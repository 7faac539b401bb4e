from typing import Any

import openmdao.api as om

class PropellerAnalysis(om.ExplicitComponent):
    """Inputs: advance_ratio (or speed [m/s] with use_speed=True), rpm, altitude [m],
    blade_angle [deg]. Outputs: ct, cp, efficiency, thrust [N], power [W]. Options:
    propeller, tip_loss, compressibility, stations, wake, use_speed."""

    def initialize(self) -> None: ...
    def setup(self) -> None: ...
    def compute(self, inputs: Any, outputs: Any) -> None: ...

class TwistDesign(om.ExplicitComponent):
    """Inputs: advance_ratio, rpm, altitude [m], and thrust [N] (mode="thrust") or power
    [W] (mode="power"). Outputs: cp or ct, efficiency, beta [deg] at the stations."""

    def initialize(self) -> None: ...
    def setup(self) -> None: ...
    def compute(self, inputs: Any, outputs: Any) -> None: ...
