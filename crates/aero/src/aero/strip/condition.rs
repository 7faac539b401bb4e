//! An operating condition: advance ratio, rotational speed and the atmosphere
//! (`docs/model.md` §1), and the scales from coefficients to thrust and power (§5).

use super::StripError;
use crate::atmosphere::Atmosphere;

/// An operating condition: advance ratio, rotational speed and the atmosphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// `J = v / (n D)`.
    pub advance_ratio: f64,
    /// Rotational speed [rev/min].
    pub rpm: f64,
    pub atmosphere: Atmosphere,
}

/// The lowest advance ratio the light wake flies, whatever the tip loss: `pi` times the
/// smallest wake pitch of Goldstein's solution (0.02). Below it the propeller is near
/// static: the light-loading rigid wake of pitch `J/pi` (the paper's, §2) no longer
/// describes its slipstream, and with Prandtl's or no tip loss the model returns a braking
/// blade absorbing power (CT < 0 at J = 1e-6). The displaced wake, whose pitch its own
/// loading sets, flies down to zero speed (`StripModel::new`).
pub const MIN_ADVANCE_RATIO: f64 = std::f64::consts::PI * crate::aero::goldstein::PITCH_RANGE.0;

impl Condition {
    /// A condition at advance ratio `advance_ratio`, `rpm` rev/min, geometric altitude [m].
    pub fn new(advance_ratio: f64, rpm: f64, altitude: f64) -> Result<Self, StripError> {
        if !(advance_ratio >= 0.0 && advance_ratio.is_finite()) {
            return Err(StripError::AdvanceRatio(advance_ratio));
        }
        if !(rpm > 0.0 && rpm.is_finite()) {
            return Err(StripError::Rpm(rpm));
        }
        Ok(Self {
            advance_ratio,
            rpm,
            atmosphere: Atmosphere::at(altitude)?,
        })
    }

    /// A condition at airspeed `speed` [m/s] for a propeller of diameter `diameter` [m].
    pub fn from_speed(
        speed: f64,
        rpm: f64,
        altitude: f64,
        diameter: f64,
    ) -> Result<Self, StripError> {
        if !(rpm > 0.0 && rpm.is_finite()) {
            return Err(StripError::Rpm(rpm));
        }
        Self::new(speed / (rpm / 60.0 * diameter), rpm, altitude)
    }

    /// Rotational speed `n` [rev/s].
    pub fn revs_per_second(&self) -> f64 {
        self.rpm / 60.0
    }

    /// Airspeed `v = J n D` [m/s].
    pub fn airspeed(&self, diameter: f64) -> f64 {
        self.advance_ratio * self.revs_per_second() * diameter
    }

    /// Helical Mach number at the tip, `n D sqrt(J^2 + pi^2)/a` (the induced velocity left
    /// out, as in the section Mach numbers).
    pub fn tip_mach(&self, diameter: f64) -> f64 {
        let j = self.advance_ratio;
        self.revs_per_second() * diameter * (j * j + std::f64::consts::PI.powi(2)).sqrt()
            / self.atmosphere.speed_of_sound
    }

    /// `rho n^2 D^4`: thrust [N] per unit `CT`.
    pub fn thrust_scale(&self, diameter: f64) -> f64 {
        let n = self.revs_per_second();
        self.atmosphere.density * n * n * diameter.powi(4)
    }

    /// `rho n^3 D^5`: power [W] per unit `CP`.
    pub fn power_scale(&self, diameter: f64) -> f64 {
        self.thrust_scale(diameter) * self.revs_per_second() * diameter
    }
}
