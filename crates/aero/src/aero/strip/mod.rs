//! Blade-element strip theory with Goldstein's vortex theory: one blade at one operating
//! condition (`docs/model.md` §§2, 3, 5, 7).
//!
//! Per station (Eqs. 3, 6, 8): `phi0 = atan(J/(pi x))`, `tau = (sigma pi/8)(J^2 + pi^2 x^2)`,
//! `xi = pi x tau`, `b = sigma/(8 x G0 sin(phi0))`, `M = n D sqrt(J^2 + pi^2 x^2)/a`.
//! Given a blade angle the lift is linear (Eqs. 8, 9, 14, 15):
//! `Cl = a (beta - phi0 - alpha_ZL)/(1 + b a)` with `a = Cl_alpha Kc`, `alpha_i = b Cl`,
//! `phi = phi0 + alpha_i`; the integrands are `Tc = tau (Cl cos phi - Cd sin phi)` and
//! `Pc = xi (Cl sin phi + Cd cos phi)` (Eqs. 2, 5), integrated by Gauss-Legendre quadrature.
//!
//! - [`condition`]: the operating condition; [`station`]: one blade element;
//!   [`blade`]: blade angles and coefficients; [`pitch`]: collective pitch solvers;
//!   this module: the options, the errors and the model over all stations.

use super::section::Compressibility;
use super::tiploss::{TipLoss, TipLossFactor};
use crate::numerics;
use crate::propeller::Propeller;
use serde::Serialize;
use thiserror::Error;

pub mod blade;
pub mod condition;
mod nonlinear;
pub mod pitch;
pub mod settle;
pub mod station;
pub mod wake;

pub use blade::{Blade, Coefficients, Regime};
pub use condition::Condition;
pub use pitch::{PitchStep, PitchTarget};
pub use station::{LiftSensitivities, Station, StationState};
pub use wake::Wake;

/// Default number of quadrature stations.
pub const DEFAULT_STATIONS: usize = 40;
/// Numbers of quadrature stations accepted.
pub const STATION_RANGE: std::ops::RangeInclusive<usize> = 4..=2000;

/// Errors of the strip analysis.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StripError {
    #[error("advance ratio J = {0} must be positive (J = V/(n D))")]
    AdvanceRatio(f64),
    #[error(
        "advance ratio J = {advance_ratio:.4} is below {min:.4}, the lowest the light wake flies (a near-static propeller: its wake is no longer a helix of pitch J/pi); the displaced wake (wake = \"displaced\", --wake displaced) flies down to zero speed"
    )]
    NearStatic { advance_ratio: f64, min: f64 },
    #[error("rpm = {0} must be positive")]
    Rpm(f64),
    #[error("stations = {0} must be from 4 to 2000")]
    Stations(usize),
    #[error(
        "section at x = {x:.4} is at Mach {mach:.3}: the model needs subsonic sections (M < 1); lower the rpm or the airspeed"
    )]
    Supersonic { x: f64, mach: f64 },
    #[error("the blade has no blade angles: add `beta` to [propeller.span]")]
    NoBladeAngles,
    /// No pitch within the reach gives the target with positive thrust. `propulsive` is the
    /// range of the quantity over the pitches at which the blade thrusts (sampled every
    /// 0.25 deg, and solved at each pitch of zero thrust), `None` where it thrusts at none.
    #[error("{}", unreachable_message(quantity, *target, *propulsive, *reach))]
    Unreachable {
        quantity: &'static str,
        target: f64,
        propulsive: Option<(f64, f64)>,
        reach: f64,
    },
    #[error(
        "the displaced wake did not settle at J = {advance_ratio:.4}: its advance ratio went from {first:.6} to {last:.6} in {iterations} iterations, the last {residual:.1e} (relative) from the advance its loading sheds; try wake = \"light\" (--wake light)"
    )]
    WakeNotSettled {
        advance_ratio: f64,
        first: f64,
        last: f64,
        residual: f64,
        iterations: usize,
    },
    #[error(
        "the displaced wake at J = {advance_ratio:.4} sheds an advance ratio beyond the tip-loss model's pitches {lo}..{hi}: held at {bound:.4}, its loading sheds {shed:.4}; {hint}",
        hint = settle::beyond_hint(*shed)
    )]
    WakeBeyondRange {
        advance_ratio: f64,
        bound: f64,
        shed: f64,
        lo: f64,
        hi: f64,
    },
    #[error(transparent)]
    Goldstein(#[from] super::goldstein::GoldsteinError),
    #[error(transparent)]
    Altitude(#[from] crate::atmosphere::AltitudeError),
}

/// The refusal of a pitch target: what the target asks, and the propulsive range (the
/// least and the most the blade gives where it still thrusts), so that a target below the
/// least reads as one at which the blade would brake or windmill.
fn unreachable_message(
    quantity: &str,
    target: f64,
    propulsive: Option<(f64, f64)>,
    reach: f64,
) -> String {
    let ask = format!("no collective pitch gives {quantity} = {target:.6} with positive thrust");
    match propulsive {
        None => format!(
            "{ask}: the blade gives no thrust at any pitch between blade-angle shifts of -{reach} and +{reach} deg"
        ),
        Some((min, max)) if target < min => format!(
            "{ask}: where the blade thrusts (blade-angle shifts of -{reach} to +{reach} deg) it takes from {min:.6} to {max:.6}; below {min:.6} it would brake or windmill"
        ),
        Some((min, max)) => format!(
            "{ask}: where the blade thrusts (blade-angle shifts of -{reach} to +{reach} deg) it takes from {min:.6} to {max:.6}"
        ),
    }
}

impl StripError {
    /// What the error means: a condition or a blade that is not valid input, one the
    /// model cannot fly, or a wake that did not settle.
    pub fn kind(&self) -> crate::error_kind::ErrorKind {
        use crate::error_kind::ErrorKind;
        match self {
            Self::AdvanceRatio(_)
            | Self::NearStatic { .. }
            | Self::Rpm(_)
            | Self::Stations(_)
            | Self::NoBladeAngles
            | Self::Altitude(_) => ErrorKind::BadInput,
            Self::Supersonic { .. } | Self::Unreachable { .. } | Self::WakeBeyondRange { .. } => {
                ErrorKind::Infeasible
            }
            Self::WakeNotSettled { .. } => ErrorKind::NotConverged,
            Self::Goldstein(e) => super::goldstein::kind(e),
        }
    }

    /// Whether the error is a displaced wake that settles nowhere the model reaches (not
    /// settled, beyond the tip-loss model's pitches, or outside Goldstein's table): a
    /// condition's own failure, which a map marks as its row's and a multi-point design
    /// meets by pulling back.
    pub fn is_unsettled_wake(&self) -> bool {
        matches!(
            self,
            Self::WakeNotSettled { .. } | Self::WakeBeyondRange { .. } | Self::Goldstein(_)
        )
    }
}

/// Options of the model that the user selects (`docs/model.md`: every *option*).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModelOptions {
    pub tip_loss: TipLoss,
    pub compressibility: Compressibility,
    pub stations: usize,
    pub wake: Wake,
}

impl ModelOptions {
    /// The options as a blade file records them (`[propeller.model]`).
    pub fn record(&self) -> crate::propeller::DesignedWith {
        crate::propeller::DesignedWith {
            wake: Some(self.wake.name().to_string()),
            tip_loss: Some(self.tip_loss.name().to_string()),
            compressibility: Some(self.compressibility.name().to_string()),
            stations: Some(self.stations),
        }
    }

    /// The options a blade file records (`[propeller.model]`), over `self` where it
    /// records some; a word that is not an option's names the field.
    pub fn recorded(
        mut self,
        record: &crate::propeller::DesignedWith,
    ) -> Result<Self, crate::input::InputError> {
        use crate::names::Named;
        fn word(field: &str, text: &str, m: String) -> crate::input::InputError {
            crate::input::InputError::field(
                &format!("propeller.model.{field}"),
                format!("'{text}': {m}"),
            )
        }
        if let Some(w) = &record.wake {
            self.wake = Wake::from_name(w).map_err(|m| word("wake", w, m))?;
        }
        if let Some(t) = &record.tip_loss {
            self.tip_loss =
                crate::aero::tiploss::TipLoss::from_name(t).map_err(|m| word("tip_loss", t, m))?;
        }
        if let Some(c) = &record.compressibility {
            self.compressibility = crate::aero::section::Compressibility::from_name(c)
                .map_err(|m| word("compressibility", c, m))?;
        }
        if let Some(n) = record.stations {
            if !STATION_RANGE.contains(&n) {
                return Err(crate::input::InputError::field(
                    "propeller.model.stations",
                    format!(
                        "{n} must be from {} to {}",
                        STATION_RANGE.start(),
                        STATION_RANGE.end()
                    ),
                ));
            }
            self.stations = n;
        }
        Ok(self)
    }

    /// The options in words: `the displaced wake, Goldstein's tip loss, Kaplan's
    /// compressibility, 40 stations`.
    pub fn statement(&self) -> String {
        use crate::aero::section::Compressibility;
        use crate::aero::tiploss::TipLoss;
        let tip_loss = match self.tip_loss {
            TipLoss::Goldstein => "Goldstein's tip loss",
            TipLoss::Prandtl => "Prandtl's tip loss",
            TipLoss::None => "no tip loss",
        };
        let compressibility = match self.compressibility {
            Compressibility::Kaplan => "Kaplan's compressibility",
            Compressibility::PrandtlGlauert => "Prandtl-Glauert compressibility",
            Compressibility::None => "no compressibility",
        };
        format!(
            "the {} wake, {tip_loss}, {compressibility}, {} stations",
            self.wake.name(),
            self.stations
        )
    }

    /// What an input that does not choose gets (a mission file without `[model]`, the
    /// command line without flags): the library's defaults with the displaced wake, the
    /// physics a design tool is expected to have (`docs/model.md` §4d).
    pub fn for_inputs() -> Self {
        Self {
            wake: Wake::Displaced,
            ..Self::default()
        }
    }
}

/// The paper's model: Goldstein's tip loss, Kaplan's compressibility, 40 stations, the
/// light-loading wake. Inputs that do not choose get [`ModelOptions::for_inputs`] instead.
impl Default for ModelOptions {
    fn default() -> Self {
        Self {
            tip_loss: TipLoss::Goldstein,
            compressibility: Compressibility::Kaplan,
            stations: DEFAULT_STATIONS,
            wake: Wake::Light,
        }
    }
}

/// One propeller at one condition: the stations of the quadrature rule, ready to
/// analyse any blade or to optimise one.
#[derive(Debug, Clone)]
pub struct StripModel {
    /// Shared by the model's wake iterations and copies (`Arc`): a frozen wake's model is
    /// rebuilt every iteration, the propeller never changes.
    pub propeller: std::sync::Arc<Propeller>,
    pub condition: Condition,
    pub options: ModelOptions,
    pub stations: Vec<Station>,
    tip_loss: TipLossFactor,
    inviscid: bool,
    /// The wake's advance ratio `l_w`: `J/pi` for the light model and before the displaced
    /// wake is settled (`settle_wake`).
    pub wake_advance: f64,
    /// The displaced wake's section speeds `W/V0` at which the stations' sections are
    /// taken (`settle`), empty for the light model.
    section_speeds: Vec<f64>,
}

impl StripModel {
    /// Builds the stations: Gauss-Legendre on `[x_hub, 1]`, `options.stations` nodes.
    pub fn new(
        propeller: &Propeller,
        condition: &Condition,
        options: &ModelOptions,
    ) -> Result<Self, StripError> {
        if !STATION_RANGE.contains(&options.stations) {
            return Err(StripError::Stations(options.stations));
        }
        // The tip is the fastest section: refuse a supersonic tip whatever the stations.
        let tip_mach = condition.tip_mach(propeller.diameter);
        if tip_mach >= 1.0 {
            return Err(StripError::Supersonic {
                x: 1.0,
                mach: tip_mach,
            });
        }
        let j = condition.advance_ratio;
        let near_static = j < condition::MIN_ADVANCE_RATIO;
        if near_static && options.wake == Wake::Light {
            return Err(StripError::NearStatic {
                advance_ratio: j,
                min: condition::MIN_ADVANCE_RATIO,
            });
        }
        // Near static, the displaced wake's own model is built at its first wake pitch
        // (`settle::START_NEAR_STATIC`): the undisplaced helix of pitch J/pi, which it
        // replaces, is outside Goldstein's table and, at zero speed, flat.
        let tip_loss = if near_static {
            options
                .tip_loss
                .at_wake_pitch(propeller.blades, settle::START_NEAR_STATIC)
        } else {
            options.tip_loss.at_condition(propeller.blades, j)
        }
        .map_err(StripError::from)?;
        let (xs, ws) = numerics::gauss_legendre(options.stations, propeller.hub_ratio, 1.0);
        // Filled in place: a `Result` collect does not know its length and would move
        // the stations as it grows.
        let mut stations = Vec::with_capacity(xs.len());
        for (&x, &w) in xs.iter().zip(ws.iter()) {
            stations.push(Station::new(
                propeller,
                condition,
                &tip_loss,
                options.compressibility,
                x,
                w,
            )?);
        }
        Ok(Self {
            propeller: std::sync::Arc::new(propeller.clone()),
            condition: *condition,
            options: *options,
            stations,
            tip_loss,
            inviscid: false,
            wake_advance: condition.advance_ratio / std::f64::consts::PI,
            section_speeds: Vec::new(),
        })
    }

    /// This model with each station's drag `Cd = eps_i Cl` (`ratio[i]`) in place of its
    /// section's polar: a chord design's fixed drag-lift ratio (`optimize::chord`).
    pub fn with_drag_lift_ratio(&self, ratio: &[f64]) -> Self {
        let mut model = self.clone();
        for (s, e) in model.stations.iter_mut().zip(ratio) {
            s.drag_lift_ratio = Some(*e);
        }
        model
    }

    /// The same model with the drag coefficient `extra[i]` added at station `i` (a deflected
    /// camber flap's increment; `Station::extra_drag`).
    pub fn with_extra_drag(&self, extra: &[f64]) -> Self {
        let mut model = self.clone();
        for (s, e) in model.stations.iter_mut().zip(extra) {
            s.extra_drag = *e;
        }
        model
    }

    /// The same model without section drag (`Cd = 0`): the inviscid reference in which the
    /// optimum satisfies Betz's condition.
    pub fn inviscid(mut self) -> Self {
        for s in &mut self.stations {
            s.make_inviscid(true);
        }
        self.inviscid = true;
        self
    }

    /// Advance ratio of the condition.
    pub fn advance_ratio(&self) -> f64 {
        self.condition.advance_ratio
    }

    /// A station off the quadrature rule (weight 0), for `x_hub <= x < 1`.
    pub fn station_at(&self, x: f64) -> Result<Station, StripError> {
        let mut s = Station::new(
            &self.propeller,
            &self.condition,
            &self.tip_loss,
            self.options.compressibility,
            x,
            0.0,
        )?;
        s.make_inviscid(self.inviscid);
        if self.options.wake == Wake::Displaced {
            s.displace(self.wake_advance);
        }
        Ok(s)
    }

    /// A station off the quadrature rule whose section is taken at Mach number `mach` and
    /// Reynolds number `reynolds` (for showing a section's polar at a chosen flow).
    pub fn station_with_flow(
        &self,
        x: f64,
        mach: f64,
        reynolds: f64,
    ) -> Result<Station, StripError> {
        Station::with_flow(
            &self.propeller,
            &self.condition,
            &self.tip_loss,
            self.options.compressibility,
            (x, 0.0),
            mach,
            reynolds,
        )
    }

    /// Quadrature nodes `x_i`.
    pub fn nodes(&self) -> Vec<f64> {
        self.stations.iter().map(|s| s.x).collect()
    }

    /// The propeller file's blade, sampled at the stations.
    pub fn table_blade(&self) -> Result<Blade, StripError> {
        let p = &self.propeller;
        // The file's angles, and where it sets a flap, the angle the flap adds.
        let flap = |x: f64| {
            p.flap
                .map_or(0.0, |f| crate::aero::flap::at_station(&f, x).0)
        };
        let beta_at = |x: f64| {
            p.blade_angle(x)
                .map(|b| b + flap(x))
                .ok_or(StripError::NoBladeAngles)
        };
        Ok(Blade {
            x: self.nodes(),
            beta: self
                .stations
                .iter()
                .map(|s| beta_at(s.x))
                .collect::<Result<_, _>>()?,
            beta_hub: beta_at(p.hub_ratio)?,
            beta_75: beta_at(0.75)?,
            beta_tip: beta_at(1.0)?,
        })
    }

    /// `CT` and `CP` of blade angles `beta` (at the stations) turned by `shift` [rad].
    /// Allocation-free.
    pub fn coefficients(&self, beta: &[f64], shift: f64) -> Coefficients {
        let (mut ct, mut cp) = (0.0, 0.0);
        for (s, b) in self.stations.iter().zip(beta) {
            let (tc, pc) = if s.table.is_some() {
                // A table in stall: the drag at the angle found, off the attached branch.
                let (cl, cd, _) = s.lift_and_drag_at_blade_angle(b + shift);
                s.integrands_with_drag(cl, cd)
            } else {
                s.integrands(s.lift_at_blade_angle(b + shift))
            };
            ct += s.quadrature_weight * tc;
            cp += s.quadrature_weight * pc;
        }
        Coefficients { ct, cp }
    }

    /// `CT`, `CP` and their derivatives with respect to the collective shift, at blade
    /// angles `beta` turned by `shift`. Allocation-free.
    pub fn coefficients_and_slopes(
        &self,
        beta: &[f64],
        shift: f64,
    ) -> (Coefficients, Coefficients) {
        self.coefficients_slopes_lifts(beta, shift, None)
    }

    /// [`coefficients_and_slopes`](Self::coefficients_and_slopes), writing each
    /// station's lift coefficient into `lifts` where given.
    pub fn coefficients_slopes_lifts(
        &self,
        beta: &[f64],
        shift: f64,
        mut lifts: Option<&mut [f64]>,
    ) -> (Coefficients, Coefficients) {
        let (mut c, mut d) = (
            Coefficients { ct: 0.0, cp: 0.0 },
            Coefficients { ct: 0.0, cp: 0.0 },
        );
        for (i, (s, b)) in self.stations.iter().zip(beta).enumerate() {
            let cl = s.lift_at_blade_angle(b + shift);
            if let Some(out) = lifts.as_deref_mut() {
                out[i] = cl;
            }
            let l = s.lift_sensitivities(cl);
            let k = s.quadrature_weight * s.lift_per_blade_angle(cl);
            c.ct += s.quadrature_weight * l.tc;
            c.cp += s.quadrature_weight * l.pc;
            d.ct += k * l.dtc;
            d.cp += k * l.dpc;
        }
        (c, d)
    }

    /// Station states of blade angles `beta` turned by `shift`.
    pub fn states(&self, beta: &[f64], shift: f64) -> Vec<StationState> {
        self.stations
            .iter()
            .zip(beta)
            .map(|(s, b)| s.state_at_blade_angle(b + shift))
            .collect()
    }
}

/// The bundled Beech 1900D blade at the paper's take-off condition, for unit tests (of this
/// crate, and of the crates above it through the `fixtures` feature).
#[cfg(any(test, feature = "fixtures"))]
pub fn beech_takeoff_model() -> StripModel {
    let table: toml::Table = include_str!("../../../../../missions/props/beech1900d.toml")
        .parse()
        .expect("bundled propeller is TOML");
    let propeller = Propeller::from_toml(&table["propeller"], "propeller", "beech")
        .expect("bundled propeller is valid");
    let condition = Condition::new(0.7173, 1725.0, 0.0).expect("valid condition");
    StripModel::new(&propeller, &condition, &ModelOptions::default()).expect("subsonic")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_and_slopes_agree_with_finite_differences() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        let (c, d) = model.coefficients_and_slopes(&blade.beta, 0.01);
        assert_eq!(c, model.coefficients(&blade.beta, 0.01));
        // Central difference with h = 1e-6 rad: truncation error O(h^2) ~ 1e-12 relative,
        // round-off ~ 1e-16/1e-6 = 1e-10 relative; 1e-7 leaves a wide margin.
        let h = 1e-6;
        let (up, down) = (
            model.coefficients(&blade.beta, 0.01 + h),
            model.coefficients(&blade.beta, 0.01 - h),
        );
        let fd_ct = (up.ct - down.ct) / (2.0 * h);
        let fd_cp = (up.cp - down.cp) / (2.0 * h);
        assert!(
            (d.ct - fd_ct).abs() < 1e-7 * fd_ct.abs(),
            "{} {fd_ct}",
            d.ct
        );
        assert!(
            (d.cp - fd_cp).abs() < 1e-7 * fd_cp.abs(),
            "{} {fd_cp}",
            d.cp
        );
    }

    #[test]
    fn stations_are_the_gauss_legendre_rule_on_the_blade() {
        let model = beech_takeoff_model();
        let total: f64 = model.stations.iter().map(|s| s.quadrature_weight).sum();
        // The weights integrate 1 over [x_hub, 1] exactly (to round-off).
        assert!((total - (1.0 - model.propeller.hub_ratio)).abs() < 1e-13);
        assert!(
            model
                .stations
                .iter()
                .all(|s| s.x > model.propeller.hub_ratio && s.x < 1.0)
        );
    }

    #[test]
    fn too_few_stations_are_refused() {
        let model = beech_takeoff_model();
        let options = ModelOptions {
            stations: 3,
            ..ModelOptions::default()
        };
        let err = StripModel::new(&model.propeller, &model.condition, &options).unwrap_err();
        assert_eq!(err, StripError::Stations(3));
    }
}
