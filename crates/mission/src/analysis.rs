//! A blade at a condition, with every result in the units people read: the record that
//! `analyze` and `optimize` print (`docs/model.md` §5: `eta = J CT/CP`, `CQ = CP/(2 pi)`,
//! `T = CT rho n^2 D^4`, `P = CP rho n^3 D^5`).

use crate::aero::section::Compressibility;
use crate::aero::strip::{Blade, Regime, StripModel, Wake};
use crate::aero::tiploss::TipLoss;
use crate::units::{HORSEPOWER, KNOT};
use serde::Serialize;

/// One station of the result table (angles in degrees).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StationRow {
    pub x: f64,
    pub beta_deg: f64,
    /// `beta(x) - beta(1)`.
    pub twist_deg: f64,
    pub alpha_deg: f64,
    pub alpha_i_deg: f64,
    pub phi_deg: f64,
    pub mach: f64,
    /// Reynolds number `rho V0 c/mu`.
    pub reynolds: f64,
    /// Beyond the section's stall bounds (parametric sections).
    pub stalled: bool,
    /// At a stall bound (where the optimiser stops; parametric sections).
    pub at_lift_bound: bool,
    pub g0: f64,
    pub cl: f64,
    pub cd: f64,
    pub dct_dx: f64,
    pub dcp_dx: f64,
}

/// The advance ratio up to which the static figure of merit is reported.
pub const NEAR_STATIC: f64 = 0.3;

/// A blade at a condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BladePerformance {
    pub advance_ratio: f64,
    pub rpm: f64,
    pub altitude_m: f64,
    pub density: f64,
    pub speed_of_sound: f64,
    pub airspeed_m_s: f64,
    pub airspeed_kt: f64,
    pub ct: f64,
    pub cp: f64,
    pub cq: f64,
    /// `J CT/CP`; `None` unless the blade is propulsive (see `regime`).
    pub efficiency: Option<f64>,
    /// The static figure of merit `CT^1.5/(sqrt(pi/2) CP)` near static (`J <= 0.3`, where
    /// it rates a take-off or hover propeller); `None` above, or unless CT and CP are
    /// positive.
    pub figure_of_merit: Option<f64>,
    /// `propulsive`, `braking` (CT <= 0) or `windmilling` (CP <= 0).
    pub regime: Regime,
    /// Helical tip Mach number `n D sqrt(J^2 + pi^2)/a`.
    pub tip_mach: f64,
    pub thrust_n: f64,
    pub power_w: f64,
    pub power_hp: f64,
    pub beta75_deg: f64,
    /// Activity factor per blade, `(10^5/16) int (c/D) x^3 dx` (`docs/model.md` §6c).
    pub activity_factor: f64,
    /// Solidity of the disc, `(B/pi) int (c/R) dx`.
    pub solidity: f64,
    pub tip_loss: TipLoss,
    pub compressibility: Compressibility,
    /// `light` or `displaced` (`docs/model.md` §4d).
    pub wake: Wake,
    /// The wake's advance ratio `l_w` (`J/pi` for the light wake).
    pub wake_advance_ratio: f64,
    /// Where the result lies outside the model's comfort (see `aero::warning`).
    pub warnings: Vec<String>,
    pub stations: Vec<StationRow>,
}

impl BladePerformance {
    /// Analyses `blade` (its angles at the model's stations) at the model's condition.
    pub fn evaluate(model: &StripModel, blade: &Blade) -> Self {
        let c = model.coefficients(&blade.beta, 0.0);
        let cond = &model.condition;
        let d = model.propeller.diameter;
        let j = cond.advance_ratio;
        let power_w = c.cp * cond.power_scale(d);
        let stations = model
            .states(&blade.beta, 0.0)
            .into_iter()
            .map(|s| StationRow {
                x: s.x,
                beta_deg: s.blade_angle.to_degrees(),
                twist_deg: (s.blade_angle - blade.beta_tip).to_degrees(),
                alpha_deg: s.angle_of_attack.to_degrees(),
                alpha_i_deg: s.induced_angle.to_degrees(),
                phi_deg: s.helix_angle.to_degrees(),
                mach: s.mach,
                reynolds: s.reynolds,
                stalled: s.stalled,
                at_lift_bound: s.at_lift_bound,
                g0: s.tip_loss,
                cl: s.cl,
                cd: s.cd,
                dct_dx: s.dct_dx,
                dcp_dx: s.dcp_dx,
            })
            .collect();
        Self {
            advance_ratio: j,
            rpm: cond.rpm,
            altitude_m: cond.atmosphere.altitude,
            density: cond.atmosphere.density,
            speed_of_sound: cond.atmosphere.speed_of_sound,
            airspeed_m_s: cond.airspeed(d),
            airspeed_kt: cond.airspeed(d) / KNOT,
            ct: c.ct,
            cp: c.cp,
            cq: c.cq(),
            efficiency: c.propulsive_efficiency(j),
            figure_of_merit: c.figure_of_merit().filter(|_| j <= NEAR_STATIC),
            regime: c.regime(),
            tip_mach: cond.tip_mach(d),
            thrust_n: c.ct * cond.thrust_scale(d),
            power_w,
            power_hp: power_w / HORSEPOWER,
            beta75_deg: blade.beta_75.to_degrees(),
            activity_factor: crate::optimize::chord::activity_factor(model),
            solidity: crate::optimize::chord::solidity(model),
            tip_loss: model.options.tip_loss,
            compressibility: model.options.compressibility,
            wake: model.options.wake,
            wake_advance_ratio: model.wake_advance,
            warnings: model
                .warnings(&blade.beta, 0.0)
                .iter()
                .map(ToString::to_string)
                .collect(),
            stations,
        }
    }
}
