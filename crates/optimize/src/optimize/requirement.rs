//! A power or thrust that a blade must meet, as the user gives it (shaft power, thrust,
//! or their coefficients), and what it means at a condition: the pitch target of a given
//! blade (`docs/model.md` §7) or the optimum to design (§6). The one place where power
//! and thrust become `CP = P/(rho n^3 D^5)` and `CT = T/(rho n^2 D^4)`.

use super::Objective;
use crate::aero::strip::{PitchTarget, StripModel};

/// A power or thrust requirement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Requirement {
    /// Shaft power [W].
    Power(f64),
    PowerCoefficient(f64),
    /// Thrust [N].
    Thrust(f64),
    ThrustCoefficient(f64),
}

impl Requirement {
    /// The requirement as a coefficient at `model`'s condition.
    pub fn pitch_target(self, model: &StripModel) -> PitchTarget {
        let (c, d) = (&model.condition, model.propeller.diameter);
        match self {
            Requirement::Power(p) => PitchTarget::PowerCoefficient(p / c.power_scale(d)),
            Requirement::PowerCoefficient(cp) => PitchTarget::PowerCoefficient(cp),
            Requirement::Thrust(t) => PitchTarget::ThrustCoefficient(t / c.thrust_scale(d)),
            Requirement::ThrustCoefficient(ct) => PitchTarget::ThrustCoefficient(ct),
        }
    }

    /// The optimum that meets it: maximum thrust at a power (Eq. 29), minimum power at a
    /// thrust.
    pub fn objective(self, model: &StripModel) -> Objective {
        match self.pitch_target(model) {
            PitchTarget::PowerCoefficient(power_coefficient) => {
                Objective::MaxThrust { power_coefficient }
            }
            PitchTarget::ThrustCoefficient(thrust_coefficient) => {
                Objective::MinPower { thrust_coefficient }
            }
            PitchTarget::BladeAngle75(_) => unreachable!("pitch_target gives CP or CT only"),
        }
    }
}

impl Requirement {
    /// An optimiser error for this requirement, in its own terms: where a shaft power or
    /// a thrust (not a coefficient) is out of the optimum family's reach, the target and
    /// the family's range in kW and hp, or N and lbf, with what would bring it in reach
    /// (`CP = P/(rho n^3 D^5)`, `CT = T/(rho n^2 D^4)`: more rpm or diameter lowers both
    /// coefficients). Other errors pass unchanged.
    pub fn explain(self, model: &StripModel, e: super::OptimizeError) -> super::OptimizeError {
        let super::OptimizeError::Unreachable {
            target, min, max, ..
        } = e
        else {
            return e;
        };
        let (c, d) = (&model.condition, model.propeller.diameter);
        let (quantity, scale) = match self {
            Requirement::Power(_) => ("power", c.power_scale(d)),
            Requirement::Thrust(_) => ("thrust", c.thrust_scale(d)),
            _ => return e,
        };
        let hint = match (quantity, target > max) {
            ("power", true) => {
                "raise the rpm or the diameter (CP = P/(rho n^3 D^5) falls), or ask less power"
            }
            ("power", false) => "lower the rpm or the diameter, or ask more power",
            (_, true) => {
                "raise the rpm or the diameter (CT = T/(rho n^2 D^4) falls), fly slower, or ask less thrust"
            }
            _ => "lower the rpm or the diameter, or ask more thrust",
        };
        super::OptimizeError::UnreachableRequirement {
            quantity,
            target: target * scale,
            min: min * scale,
            max: max * scale,
            hint,
        }
    }
}

/// A power [W] in kW and hp, or a thrust [N] in N and lbf (`quantity` `power` or `thrust`).
pub(super) fn shown(quantity: &str, v: f64) -> String {
    if quantity == "power" {
        format!("{:.1} kW ({:.1} hp)", v / 1e3, v / crate::units::HORSEPOWER)
    } else {
        format!("{v:.1} N ({:.1} lbf)", v / crate::units::POUND_FORCE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::strip::beech_takeoff_model;

    #[test]
    fn dimensional_requirements_become_coefficients() {
        let model = beech_takeoff_model();
        let (c, d) = (&model.condition, model.propeller.diameter);
        // 1000 hp and 5000 N at the take-off condition, by the definitions of CP and CT.
        let cp = 745_699.87 / (c.atmosphere.density * c.revs_per_second().powi(3) * d.powi(5));
        let ct = 5000.0 / (c.atmosphere.density * c.revs_per_second().powi(2) * d.powi(4));
        match Requirement::Power(745_699.87).objective(&model) {
            Objective::MaxThrust { power_coefficient } => {
                assert!((power_coefficient - cp).abs() < 1e-12 * cp)
            }
            other => panic!("{other:?}"),
        }
        match Requirement::Thrust(5000.0).pitch_target(&model) {
            PitchTarget::ThrustCoefficient(v) => assert!((v - ct).abs() < 1e-12 * ct),
            other => panic!("{other:?}"),
        }
        assert_eq!(
            Requirement::ThrustCoefficient(0.05).objective(&model),
            Objective::MinPower {
                thrust_coefficient: 0.05
            }
        );
    }
}
