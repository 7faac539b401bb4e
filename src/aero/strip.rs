//! Blade-element strip theory with Goldstein's vortex theory: one blade at one operating
//! condition (`docs/model.md` §§2, 3, 5, 7).
//!
//! Per station (Eqs. 3, 6, 8): `phi0 = atan(J/(pi x))`, `tau = (sigma pi/8)(J^2 + pi^2 x^2)`,
//! `xi = pi x tau`, `b = sigma/(8 x G0 sin(phi0))`, `M = n D sqrt(J^2 + pi^2 x^2)/a`.
//! Given a blade angle the lift is linear (Eqs. 8, 9, 14, 15):
//! `Cl = a (beta - phi0 - alpha_ZL)/(1 + b a)` with `a = Cl_alpha Kc`, `alpha_i = b Cl`,
//! `phi = phi0 + alpha_i`; the integrands are `Tc = tau (Cl cos phi - Cd sin phi)` and
//! `Pc = xi (Cl sin phi + Cd cos phi)` (Eqs. 2, 5), integrated by Gauss-Legendre quadrature.

use super::section::{Compressibility, DragPolar};
use super::tiploss::{TipLoss, TipLossFactor};
use crate::atmosphere::Atmosphere;
use crate::numerics::{self, Bracket};
use crate::propeller::Propeller;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Default number of quadrature stations.
pub const DEFAULT_STATIONS: usize = 40;
/// Numbers of quadrature stations accepted.
pub const STATION_RANGE: std::ops::RangeInclusive<usize> = 4..=2000;

/// Errors of the strip analysis.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StripError {
    #[error("advance ratio J = {0} must be positive (J = V/(n D))")]
    AdvanceRatio(f64),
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
    #[error(
        "no collective pitch meets {quantity} = {target:.6}: between blade-angle shifts of -{reach} and +{reach} deg it ranges from {min:.6} to {max:.6}"
    )]
    Unreachable {
        quantity: &'static str,
        target: f64,
        min: f64,
        max: f64,
        reach: f64,
    },
    #[error(transparent)]
    Goldstein(#[from] super::goldstein::GoldsteinError),
    #[error(transparent)]
    Altitude(#[from] crate::atmosphere::AltitudeError),
}

/// Options of the model that the user selects (`docs/model.md`: every *option*).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModelOptions {
    pub tip_loss: TipLoss,
    pub compressibility: Compressibility,
    pub stations: usize,
}

impl Default for ModelOptions {
    fn default() -> Self {
        Self {
            tip_loss: TipLoss::Goldstein,
            compressibility: Compressibility::Kaplan,
            stations: DEFAULT_STATIONS,
        }
    }
}

/// An operating condition: advance ratio, rotational speed and the atmosphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// `J = v / (n D)`.
    pub advance_ratio: f64,
    /// Rotational speed [rev/min].
    pub rpm: f64,
    pub atmosphere: Atmosphere,
}

impl Condition {
    /// A condition at advance ratio `advance_ratio`, `rpm` rev/min, geometric altitude [m].
    pub fn new(advance_ratio: f64, rpm: f64, altitude: f64) -> Result<Self, StripError> {
        if !(advance_ratio > 0.0 && advance_ratio.is_finite()) {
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

/// Per-station constants of the strip model at one condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// `x = r/R`.
    pub x: f64,
    /// Quadrature weight (zero for a station evaluated off the rule, such as x = 0.75).
    pub weight: f64,
    /// Advance helix angle `phi0` [rad].
    pub advance_angle: f64,
    /// `tau = (sigma pi/8)(J^2 + pi^2 x^2)` (Eq. 3).
    pub tau: f64,
    /// `xi = pi x tau` (Eq. 6).
    pub xi: f64,
    /// `b = sigma / (8 x G0 sin(phi0))`: induced angle per unit lift coefficient (Eq. 8).
    pub induced_angle_per_lift: f64,
    /// Compressible lift slope `Cl_alpha Kc` [1/rad].
    pub lift_slope: f64,
    /// Zero-lift angle [rad].
    pub zero_lift_angle: f64,
    /// Tip-loss factor `G0`.
    pub tip_loss: f64,
    /// Drag polar at the station's Mach number.
    pub polar: DragPolar,
}

/// Integrands and their lift derivatives at one lift coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftSensitivities {
    pub tc: f64,
    pub pc: f64,
    /// `dTc/dCl`.
    pub dtc: f64,
    /// `dPc/dCl`.
    pub dpc: f64,
    /// Helix angle `phi = phi0 + b Cl`.
    pub phi: f64,
    pub drag: super::section::DragValue,
}

/// The full state of a station at one lift coefficient (angles in radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StationState {
    pub x: f64,
    pub blade_angle: f64,
    pub angle_of_attack: f64,
    pub induced_angle: f64,
    pub helix_angle: f64,
    pub mach: f64,
    pub tip_loss: f64,
    pub cl: f64,
    pub cd: f64,
    /// `dCT/dx = Tc`.
    pub dct_dx: f64,
    /// `dCP/dx = Pc`.
    pub dcp_dx: f64,
}

impl Station {
    /// The station at `x` (`x < 1`) for `propeller` at `condition`.
    pub fn new(
        propeller: &Propeller,
        condition: &Condition,
        tip_loss: &TipLossFactor,
        compressibility: Compressibility,
        x: f64,
        weight: f64,
    ) -> Result<Self, StripError> {
        let j = condition.advance_ratio;
        let section = propeller.section(x);
        let sigma = propeller.solidity(x);
        let helical = j * j + PI * PI * x * x;
        let mach = condition.revs_per_second() * propeller.diameter * helical.sqrt()
            / condition.atmosphere.speed_of_sound;
        if mach >= 1.0 {
            return Err(StripError::Supersonic { x, mach });
        }
        let advance_angle = (j / (PI * x)).atan();
        let tau = sigma * PI / 8.0 * helical;
        let g0 = tip_loss.factor(x);
        let kc = compressibility.lift_factor(mach, section.thickness_ratio);
        Ok(Self {
            x,
            weight,
            advance_angle,
            tau,
            xi: PI * x * tau,
            induced_angle_per_lift: sigma / (8.0 * x * g0 * advance_angle.sin()),
            lift_slope: propeller.lift_slope * kc,
            zero_lift_angle: propeller.zero_lift_angle,
            tip_loss: g0,
            polar: DragPolar {
                cd_min: section.cd_min,
                cl_min_drag: section.cl_min_drag,
                thickness: section.thickness_ratio,
                korn_factor: propeller.korn_factor,
                mach,
                drag_rise: compressibility.has_drag_rise(),
                viscous: true,
            },
        })
    }

    /// Lift coefficient of the section set at blade angle `beta` (linear coupling, §5).
    #[inline]
    pub fn lift_at_blade_angle(&self, beta: f64) -> f64 {
        let a = self.lift_slope;
        a * (beta - self.advance_angle - self.zero_lift_angle)
            / (1.0 + self.induced_angle_per_lift * a)
    }

    /// Blade angle that gives lift coefficient `cl`: `beta = phi0 + b Cl + alpha_ZL + Cl/a`.
    #[inline]
    pub fn blade_angle_at_lift(&self, cl: f64) -> f64 {
        self.advance_angle
            + self.induced_angle_per_lift * cl
            + self.zero_lift_angle
            + cl / self.lift_slope
    }

    /// Thrust and power integrands `(Tc, Pc)` at lift coefficient `cl` (Eqs. 2, 5).
    #[inline]
    pub fn integrands(&self, cl: f64) -> (f64, f64) {
        self.integrands_with_drag(cl, self.polar.eval(cl).cd)
    }

    /// `(Tc, Pc)` at lift coefficient `cl` with its drag coefficient `cd` already known.
    #[inline]
    fn integrands_with_drag(&self, cl: f64, cd: f64) -> (f64, f64) {
        let phi = self.advance_angle + self.induced_angle_per_lift * cl;
        let (s, c) = phi.sin_cos();
        (self.tau * (cl * c - cd * s), self.xi * (cl * s + cd * c))
    }

    /// `dTc/dCl = tau [A cos phi - Q sin phi]` and `dPc/dCl = xi [A sin phi + Q cos phi]`
    /// with `A = 1 - b Cd`, `Q = b Cl + dCd/dCl` (Eqs. 25, 26 without the factor
    /// `dCl/dbeta`), and the drag's slope and curvature.
    #[inline]
    pub fn lift_sensitivities(&self, cl: f64) -> LiftSensitivities {
        let b = self.induced_angle_per_lift;
        let drag = self.polar.eval(cl);
        let phi = self.advance_angle + b * cl;
        let (s, c) = phi.sin_cos();
        let a = 1.0 - b * drag.cd;
        let q = b * cl + drag.slope;
        LiftSensitivities {
            tc: self.tau * (cl * c - drag.cd * s),
            pc: self.xi * (cl * s + drag.cd * c),
            dtc: self.tau * (a * c - q * s),
            dpc: self.xi * (a * s + q * c),
            phi,
            drag,
        }
    }

    /// `dCl/dbeta = a/(1 + b a)` of the linear coupling (§5).
    #[inline]
    pub fn lift_per_blade_angle(&self) -> f64 {
        self.lift_slope / (1.0 + self.induced_angle_per_lift * self.lift_slope)
    }

    /// Everything about the station at lift coefficient `cl`.
    pub fn state(&self, cl: f64) -> StationState {
        let cd = self.polar.eval(cl).cd;
        let induced = self.induced_angle_per_lift * cl;
        let (dct_dx, dcp_dx) = self.integrands_with_drag(cl, cd);
        StationState {
            x: self.x,
            blade_angle: self.blade_angle_at_lift(cl),
            angle_of_attack: self.zero_lift_angle + cl / self.lift_slope,
            induced_angle: induced,
            helix_angle: self.advance_angle + induced,
            mach: self.polar.mach,
            tip_loss: self.tip_loss,
            cl,
            cd,
            dct_dx,
            dcp_dx,
        }
    }
}

/// Thrust and power coefficients of a blade at a condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coefficients {
    pub ct: f64,
    pub cp: f64,
}

impl Coefficients {
    /// Efficiency `eta = J CT / CP` (Eq. 7).
    pub fn efficiency(&self, advance_ratio: f64) -> f64 {
        advance_ratio * self.ct / self.cp
    }

    /// Torque coefficient `CQ = CP / (2 pi)`.
    pub fn cq(&self) -> f64 {
        self.cp / (2.0 * PI)
    }
}

/// What a collective pitch change must meet (`docs/model.md` §7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PitchTarget {
    PowerCoefficient(f64),
    ThrustCoefficient(f64),
    /// Blade angle at x = 0.75 [rad].
    BladeAngle75(f64),
}

/// A blade's angles at the model's stations, plus the reference angles at the hub,
/// at x = 0.75 (the pitch) and at the tip (the twist datum). Radians.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Blade {
    pub x: Vec<f64>,
    pub beta: Vec<f64>,
    pub beta_hub: f64,
    pub beta_75: f64,
    pub beta_tip: f64,
}

impl Blade {
    /// The same twist turned by `shift` [rad] (a constant-speed propeller re-pitching).
    pub fn shifted(&self, shift: f64) -> Self {
        Self {
            x: self.x.clone(),
            beta: self.beta.iter().map(|b| b + shift).collect(),
            beta_hub: self.beta_hub + shift,
            beta_75: self.beta_75 + shift,
            beta_tip: self.beta_tip + shift,
        }
    }

    /// A blade defined by its angles at stations `x` alone (for example the result of a
    /// multi-point optimisation): `beta_75` interpolated, `beta_hub` and `beta_tip`
    /// extrapolated linearly from the two nearest stations.
    pub fn from_stations(x: Vec<f64>, beta: Vec<f64>, hub_ratio: f64) -> Self {
        let n = x.len();
        let line = |i: usize, j: usize, at: f64| {
            beta[i] + (beta[j] - beta[i]) * (at - x[i]) / (x[j] - x[i])
        };
        let (beta_hub, beta_tip) = if n >= 2 {
            (line(0, 1, hub_ratio), line(n - 2, n - 1, 1.0))
        } else {
            (beta[0], beta[0])
        };
        Self {
            beta_75: crate::propeller::interpolate(&x, &beta, 0.75),
            beta_hub,
            beta_tip,
            x,
            beta,
        }
    }

    /// Twist `beta(x) - beta(1)` at the stations [rad].
    pub fn twist(&self) -> impl Iterator<Item = f64> + '_ {
        self.beta.iter().map(|b| b - self.beta_tip)
    }
}

/// Largest collective shift tried when solving for a pitch [deg].
const PITCH_REACH_DEG: f64 = 45.0;

/// One propeller at one condition: the stations of the quadrature rule, ready to
/// analyse any blade or to optimise one.
#[derive(Debug, Clone)]
pub struct StripModel {
    pub propeller: Propeller,
    pub condition: Condition,
    pub options: ModelOptions,
    pub stations: Vec<Station>,
    tip_loss: TipLossFactor,
    inviscid: bool,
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
        let tip_loss = options
            .tip_loss
            .at_condition(propeller.blades, condition.advance_ratio)
            .map_err(StripError::from)?;
        let (xs, ws) = numerics::gauss_legendre(options.stations, propeller.hub_ratio, 1.0);
        let stations = xs
            .iter()
            .zip(&ws)
            .map(|(&x, &w)| {
                Station::new(
                    propeller,
                    condition,
                    &tip_loss,
                    options.compressibility,
                    x,
                    w,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            propeller: propeller.clone(),
            condition: *condition,
            options: *options,
            stations,
            tip_loss,
            inviscid: false,
        })
    }

    /// The same model without section drag (`Cd = 0`): the inviscid reference in which the
    /// optimum satisfies Betz's condition.
    pub fn inviscid(mut self) -> Self {
        for s in &mut self.stations {
            s.polar.viscous = false;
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
        s.polar.viscous = !self.inviscid;
        Ok(s)
    }

    /// Quadrature nodes `x_i`.
    pub fn nodes(&self) -> Vec<f64> {
        self.stations.iter().map(|s| s.x).collect()
    }

    /// The propeller file's blade, sampled at the stations.
    pub fn table_blade(&self) -> Result<Blade, StripError> {
        let p = &self.propeller;
        let beta_at = |x: f64| p.blade_angle(x).ok_or(StripError::NoBladeAngles);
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
            let (tc, pc) = s.integrands(s.lift_at_blade_angle(b + shift));
            ct += s.weight * tc;
            cp += s.weight * pc;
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
        let (mut c, mut d) = (
            Coefficients { ct: 0.0, cp: 0.0 },
            Coefficients { ct: 0.0, cp: 0.0 },
        );
        for (s, b) in self.stations.iter().zip(beta) {
            let l = s.lift_sensitivities(s.lift_at_blade_angle(b + shift));
            let k = s.weight * s.lift_per_blade_angle();
            c.ct += s.weight * l.tc;
            c.cp += s.weight * l.pc;
            d.ct += k * l.dtc;
            d.cp += k * l.dpc;
        }
        (c, d)
    }

    /// The collective shift meeting `target`, by Newton's method from `guess` (a nearby
    /// solution, e.g. the last one of an outer iteration); falls back to
    /// [`collective_shift`](Self::collective_shift) when Newton does not settle on a
    /// propulsive solution where the constrained quantity rises with pitch.
    pub fn collective_shift_near(
        &self,
        blade: &Blade,
        target: PitchTarget,
        guess: f64,
    ) -> Result<f64, StripError> {
        let pick = |c: &Coefficients| match target {
            PitchTarget::PowerCoefficient(_) => c.cp,
            _ => c.ct,
        };
        let goal = match target {
            PitchTarget::BladeAngle75(b) => return Ok(b - blade.beta_75),
            PitchTarget::PowerCoefficient(v) | PitchTarget::ThrustCoefficient(v) => v,
        };
        let mut shift = guess;
        for _ in 0..20 {
            let (c, d) = self.coefficients_and_slopes(&blade.beta, shift);
            let (f, df) = (pick(&c) - goal, pick(&d));
            if df.is_nan() || df <= 0.0 {
                break;
            }
            let step = (f / df).clamp(-0.05, 0.05);
            shift -= step;
            if step.abs() < 1e-14 {
                let c = self.coefficients(&blade.beta, shift);
                if c.ct > 0.0 && (pick(&c) - goal).abs() <= 1e-12 * goal.abs().max(1e-3) {
                    return Ok(shift);
                }
                break;
            }
        }
        self.collective_shift(blade, target)
    }

    /// Station states of blade angles `beta` turned by `shift`.
    pub fn states(&self, beta: &[f64], shift: f64) -> Vec<StationState> {
        self.stations
            .iter()
            .zip(beta)
            .map(|(s, b)| s.state(s.lift_at_blade_angle(b + shift)))
            .collect()
    }

    /// The collective shift [rad] that makes `blade` meet `target`: the propulsive solution
    /// nearest the blade's own pitch. The shift is stepped outwards from zero in both
    /// directions (0.5 deg steps, up to 45 deg); a sign change counts only where the
    /// constrained quantity *rises* with pitch and the blade gives positive thrust there,
    /// and it is solved by Brent's method. Far from its pitch the quartic polar has
    /// spurious branches (a windmilling blade at a large negative shift absorbs power again
    /// through drag), which this rules out.
    pub fn collective_shift(&self, blade: &Blade, target: PitchTarget) -> Result<f64, StripError> {
        let (quantity, goal) = match target {
            PitchTarget::BladeAngle75(b) => return Ok(b - blade.beta_75),
            PitchTarget::PowerCoefficient(cp) => ("power coefficient CP", cp),
            PitchTarget::ThrustCoefficient(ct) => ("thrust coefficient CT", ct),
        };
        let value = |shift: f64| {
            let c = self.coefficients(&blade.beta, shift);
            match target {
                PitchTarget::PowerCoefficient(_) => c.cp,
                _ => c.ct,
            }
        };
        let reach = PITCH_REACH_DEG.to_radians();
        let residual = |shift: f64| value(shift) - goal;
        // A rising crossing in [lo, hi] (lo < hi), solved and checked for thrust.
        let solve = |lo: f64, flo: f64, hi: f64, fhi: f64| -> Option<f64> {
            if !(flo < 0.0 && fhi >= 0.0) {
                return None;
            }
            let root = numerics::brent(
                residual,
                Bracket {
                    a: lo,
                    fa: flo,
                    b: hi,
                    fb: fhi,
                },
                1e-13,
            )?;
            (self.coefficients(&blade.beta, root).ct > 0.0).then_some(root)
        };
        let f0 = residual(0.0);
        if f0 == 0.0 && self.coefficients(&blade.beta, 0.0).ct > 0.0 {
            return Ok(0.0);
        }
        let step = 0.5f64.to_radians();
        let steps = (reach / step).round() as usize;
        let (mut up, mut down) = ((0.0, f0), (0.0, f0));
        for k in 1..=steps {
            let (a, b) = (step * k as f64, -step * k as f64);
            let (fa, fb) = (residual(a), residual(b));
            if let Some(root) = solve(up.0, up.1, a, fa).or_else(|| solve(b, fb, down.0, down.1)) {
                return Ok(root);
            }
            (up, down) = ((a, fa), (b, fb));
        }
        let samples = (0..=180).map(|k| value(-reach + 2.0 * reach * k as f64 / 180.0));
        let (min, max) = samples.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        Err(StripError::Unreachable {
            quantity,
            target: goal,
            min,
            max,
            reach: PITCH_REACH_DEG,
        })
    }
}
