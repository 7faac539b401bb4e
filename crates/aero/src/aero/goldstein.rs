//! Goldstein's circulation function `K(x; B, l)` for `B` rigid helical vortex sheets, and
//! the tip-loss factor `G0 = K / K_Betz` with `K_Betz = x^2/(x^2 + l^2)` (`docs/model.md` §3).
//!
//! # Method
//! A lifting line on each of the `B` blades, from the axis to the tip, carries a
//! circulation `Gamma(x)`; its trailing vortices are semi-infinite helices of the
//! constant non-dimensional pitch `l` (pitch over `2 pi R`), which is Goldstein's rigid
//! wake. The line is cut into `N` panels with the "sine" spacing `x = sin(theta)`
//! (the cosine spacing of the full span `[-R, R]`, which clusters panels at the tip where
//! `Gamma ~ sqrt(1 - x)`), control points at the panel mid-angles. The velocity a unit
//! helical vortex from every blade induces at a control point is given in closed form by
//! Wrench's asymptotic formulas for the Lerbs induction factors (Wrench 1957, DTMB
//! Report 1116; as written in Kerwin's lifting-line notes and the OpenProp code).
//!
//! Goldstein's problem is Betz's condition at light loading: the far wake moves as a rigid
//! screw at axial speed `w`, so the velocity normal to the helical sheet is `w cos(phi)`,
//! `tan(phi) = l/x`; at the lifting line (half of the far wake, for semi-infinite
//! helices) the normal induced velocity is `(w/2) cos(phi)`. That is one linear equation
//! per control point for the panel circulations. With `B Gamma = 2 pi R w l K(x)`, `K` is
//! Goldstein's function and `K / K_Betz -> 1` as `B -> infinity`.
//!
//! The factor is read at any `x` by linear interpolation in `theta = asin(x)` (in which
//! `Gamma` is smooth, vanishing linearly at the tip). The engine reads it at any pitch
//! through `super::goldstein_table` (a table in the pitch, and a process-wide cache).

use nalgebra::{DMatrix, DVector};
use std::f64::consts::FRAC_PI_2;

use std::sync::Arc;
use thiserror::Error;

/// Panels on the lifting line. Converged: the factor differs from 256 panels by less than
/// 0.1% for 0.5 <= x <= 0.95 and 0.5% near the axis (see the convergence test).
pub const DEFAULT_PANELS: usize = 64;

/// The smallest and largest wake pitch accepted.
pub const PITCH_RANGE: (f64, f64) = (0.02, 5.0);

/// A `(B, l)` outside what the solver handles.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GoldsteinError {
    #[error(
        "Goldstein factor needs at least 2 blades, got {0} (a single blade has no helical wake of sheets; use Prandtl's tip loss)"
    )]
    TooFewBlades(u32),
    #[error("Goldstein wake pitch l = J/pi = {0:.4} is outside {lo}..{hi} (advance ratio J = {j:.4}); for such a wake use Prandtl's tip loss (tip_loss = \"prandtl\", or --tip-loss prandtl where the command has it)", lo = PITCH_RANGE.0, hi = PITCH_RANGE.1, j = .0 * std::f64::consts::PI)]
    PitchOutOfRange(f64),
    #[error("Goldstein lifting-line system is singular for B = {0}, l = {1}")]
    Singular(u32, f64),
}

/// What a Goldstein error means: too few blades is bad input; a wake pitch beyond the
/// table is a condition the model does not fly; a singular system is the program's.
pub fn kind(e: &GoldsteinError) -> crate::error_kind::ErrorKind {
    use crate::error_kind::ErrorKind;
    match e {
        GoldsteinError::TooFewBlades(_) => ErrorKind::BadInput,
        GoldsteinError::PitchOutOfRange(_) => ErrorKind::Infeasible,
        GoldsteinError::Singular(..) => ErrorKind::Internal,
    }
}

/// Goldstein's circulation for one `(B, l)`, sampled at the control points.
#[derive(Debug, Clone)]
pub struct GoldsteinSolution {
    blades: u32,
    pitch: f64,
    /// The control points' angles (shared by every solution with as many panels).
    grid: Arc<ControlGrid>,
    /// `G = K / K_Betz` at the control points.
    factor: Vec<f64>,
}

/// Point data reused by every induction factor with that point as control point or vortex.
#[derive(Clone, Copy)]
struct HelixPoint {
    radius: f64,
    /// `y = r / l`.
    y: f64,
    /// `sqrt(1 + y^2)`.
    s: f64,
    /// `ln((s - 1)/y) + s`: `ln U = B (p_c - p_v)`.
    p: f64,
}

impl HelixPoint {
    fn new(radius: f64, pitch: f64) -> Self {
        let y = radius / pitch;
        let s = (1.0 + y * y).sqrt();
        // (s - 1)/y = y/(s + 1), without cancellation for small y.
        let p = if radius > 0.0 {
            (y / (s + 1.0)).ln() + s
        } else {
            f64::NEG_INFINITY
        };
        Self { radius, y, s, p }
    }
}

/// Axial and tangential velocity, times `2 pi R / Gamma`, induced at control point `c` by
/// unit semi-infinite helical vortices leaving radius `v` on each of the `blades` lines
/// (Wrench 1957). Signs as OpenProp: axial positive downstream, tangential positive along
/// the apparent inflow `omega r`; trailing circulation positive pointing downstream.
fn induction(blades: f64, pitch: f64, c: &HelixPoint, v: &HelixPoint) -> (f64, f64) {
    let z = blades;
    if v.radius == 0.0 {
        // The helices collapse onto the axis: a semi-infinite line vortex of strength B.
        return (0.0, z / (2.0 * c.radius));
    }
    let ln_u = z * (c.p - v.p);
    let q = (v.s / c.s).sqrt();
    let corr = (1.0 / (24.0 * z))
        * ((9.0 * v.y * v.y + 2.0) / (v.s * v.s * v.s)
            + (3.0 * c.y * c.y - 2.0) / (c.s * c.s * c.s));
    if c.radius < v.radius {
        // U < 1: U/(1-U) = 1/(1/U - 1).
        let e = (-ln_u).exp_m1();
        let bracket = 1.0 / e + corr * (1.0 / e).ln_1p();
        // B^2 y0 F1 = -(B q / 2) bracket.
        let b2_y0_f1 = -(z * q / 2.0) * bracket;
        // B^2 rv F1 / l^2 = B^2 y0 F1 / l, since y0 = rv / l.
        let ua = z / (2.0 * pitch) - b2_y0_f1 / pitch;
        let ut = b2_y0_f1 / c.radius;
        (ua, ut)
    } else {
        let e = ln_u.exp_m1();
        let bracket = 1.0 / e - corr * (1.0 / e).ln_1p();
        let b2_y0_f2 = (z * q / 2.0) * bracket;
        let ua = -b2_y0_f2 / pitch;
        let ut = z / (2.0 * c.radius) + b2_y0_f2 / c.radius;
        (ua, ut)
    }
}

/// The `n` control points' `theta = asin(x)` (the panels' mid-angles, increasing) and
/// `cos(theta)`, computed once per panel count and shared.
#[derive(Debug)]
struct ControlGrid {
    theta: Vec<f64>,
    cos_theta: Vec<f64>,
}

fn control_grid(n: usize) -> Arc<ControlGrid> {
    static GRIDS: crate::memo::Memo<usize, ControlGrid> = crate::memo::Memo::new(None);
    GRIDS.get_or_make(n, || {
        let theta: Vec<f64> = (0..n)
            .map(|k| FRAC_PI_2 * (k as f64 + 0.5) / n as f64)
            .collect();
        ControlGrid {
            cos_theta: theta.iter().map(|t| t.cos()).collect(),
            theta,
        }
    })
}

impl GoldsteinSolution {
    /// Solves Goldstein's problem for `blades` blades and wake pitch `pitch = l` with
    /// `panels` panels on the lifting line.
    pub fn solve(blades: u32, pitch: f64, panels: usize) -> Result<Self, GoldsteinError> {
        if blades < 2 {
            return Err(GoldsteinError::TooFewBlades(blades));
        }
        if !(PITCH_RANGE.0..=PITCH_RANGE.1).contains(&pitch) || !pitch.is_finite() {
            return Err(GoldsteinError::PitchOutOfRange(pitch));
        }
        let n = panels.max(8);
        let z = f64::from(blades);
        let vortices: Vec<HelixPoint> = (0..=n)
            .map(|k| {
                let theta = FRAC_PI_2 * k as f64 / n as f64;
                HelixPoint::new(if k == 0 { 0.0 } else { theta.sin() }, pitch)
            })
            .collect();
        let grid = control_grid(n);
        let controls: Vec<HelixPoint> = grid
            .theta
            .iter()
            .map(|t| HelixPoint::new(t.sin(), pitch))
            .collect();

        let mut matrix = DMatrix::<f64>::zeros(n, n);
        let mut rhs = DVector::<f64>::zeros(n);
        let mut ua = vec![0.0; n + 1];
        let mut ut = vec![0.0; n + 1];
        for (i, c) in controls.iter().enumerate() {
            for (k, v) in vortices.iter().enumerate() {
                (ua[k], ut[k]) = induction(z, pitch, c, v);
            }
            let norm = c.s * pitch; // sqrt(x^2 + l^2)
            let (cos_phi, sin_phi) = (c.radius / norm, pitch / norm);
            for m in 0..n {
                // Horseshoe m: +1 trailing at its outer edge, -1 at its inner edge.
                matrix[(i, m)] = cos_phi * (ua[m + 1] - ua[m]) - sin_phi * (ut[m + 1] - ut[m]);
            }
            rhs[i] = 0.5 * cos_phi;
        }
        let gamma = matrix
            .lu()
            .solve(&rhs)
            .ok_or(GoldsteinError::Singular(blades, pitch))?;
        // gamma = Gamma / (2 pi R w); K = B Gamma / (2 pi R l w).
        let factor = controls
            .iter()
            .zip(gamma.iter())
            .map(|(c, g)| {
                let k = z * g / pitch;
                let betz = c.radius * c.radius / (c.radius * c.radius + pitch * pitch);
                k / betz
            })
            .collect();
        Ok(Self {
            blades,
            pitch,
            grid,
            factor,
        })
    }

    /// The solution for `blades` blades at `pitch` with the control-point factors
    /// `factor` (one per panel, as [`Self::solve`] gives them with that many panels): a
    /// solution read back from the table of `super::goldstein_table`.
    pub(super) fn from_control_factors(blades: u32, pitch: f64, factor: Vec<f64>) -> Self {
        Self {
            blades,
            pitch,
            grid: control_grid(factor.len()),
            factor,
        }
    }

    /// The solution at `pitch` whose control-point factors are `sum_k weights[k]
    /// nodes[k].factor` (an interpolant between solutions of the same blade count and
    /// panels, `super::goldstein_table`).
    pub(super) fn blend(pitch: f64, nodes: &[Arc<GoldsteinSolution>], weights: &[f64]) -> Self {
        let first = &nodes[0];
        let factor = (0..first.factor.len())
            .map(|i| {
                nodes
                    .iter()
                    .zip(weights)
                    .map(|(s, w)| w * s.factor[i])
                    .sum()
            })
            .collect();
        Self {
            blades: first.blades,
            pitch,
            grid: first.grid.clone(),
            factor,
        }
    }

    /// `G = K / K_Betz` at the control points (hub to tip).
    pub fn control_factors(&self) -> &[f64] {
        &self.factor
    }

    /// Number of blades `B`.
    pub fn blades(&self) -> u32 {
        self.blades
    }

    /// Wake pitch `l`.
    pub fn pitch(&self) -> f64 {
        self.pitch
    }

    /// The tip-loss factor `G0(x) = K(x)/K_Betz(x)` for `0 <= x <= 1`; zero at the tip.
    ///
    /// Interpolates `G0 / cos(theta)` linearly in `theta = asin(x)`: with
    /// `cos(theta) = sqrt(1 - x^2)` this quotient stays smooth and finite at the tip, where
    /// `G0 ~ sqrt(1 - x)`; beyond the outermost control point it is extrapolated linearly.
    pub fn factor(&self, x: f64) -> f64 {
        let x = x.clamp(0.0, 1.0);
        let t = x.asin();
        let theta = &self.grid.theta;
        let n = theta.len();
        let shape = |k: usize| self.factor[k] / self.grid.cos_theta[k];
        let k = if t <= theta[0] {
            return self.factor[0];
        } else if t >= theta[n - 1] {
            n - 2
        } else {
            theta.partition_point(|&v| v <= t) - 1
        };
        let w = (t - theta[k]) / (theta[k + 1] - theta[k]);
        let h = shape(k) * (1.0 - w) + shape(k + 1) * w;
        (h * (1.0 - x * x).sqrt()).max(0.0)
    }

    /// Goldstein's circulation function `K(x) = G0(x) x^2/(x^2 + l^2)`.
    pub fn circulation(&self, x: f64) -> f64 {
        self.factor(x) * x * x / (x * x + self.pitch * self.pitch)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converged_in_the_number_of_panels() {
        // The default 64 panels against 256: within 0.1% for 0.5 <= x <= 0.95, 0.3% at 0.975,
        // and 0.5% at x = 0.2, where G0 = K/K_Betz climbs steeply towards the axis for l = 1.
        for (b, l) in [(2, 1.0), (4, 0.125), (3, 0.4)] {
            let coarse = GoldsteinSolution::solve(b, l, DEFAULT_PANELS).unwrap();
            let fine = GoldsteinSolution::solve(b, l, 256).unwrap();
            for x in [0.2, 0.5, 0.8, 0.95, 0.975] {
                let tol = match x {
                    x if x < 0.3 => 5e-3,
                    x if x > 0.96 => 3e-3,
                    _ => 1e-3,
                };
                let (c, f) = (coarse.factor(x), fine.factor(x));
                assert!((c / f - 1.0).abs() < tol, "B={b} l={l} x={x}: {c} vs {f}");
            }
        }
    }

    #[test]
    fn solves_over_the_required_range_of_blades_and_pitch() {
        // B >= 2 and l in [0.05, 2] (the range): finite, positive inboard, zero at
        // the tip, and below 1 close to the tip where the sheets lose circulation.
        for b in [2, 3, 4, 6, 8, 12] {
            for l in [0.05, 0.1, 0.5, 1.0, 2.0] {
                let s = GoldsteinSolution::solve(b, l, DEFAULT_PANELS).unwrap();
                for x in [0.1, 0.3, 0.5, 0.7, 0.9, 0.99] {
                    let g = s.factor(x);
                    assert!(
                        g.is_finite() && g > 0.0 && g < 10.0,
                        "B={b} l={l} x={x}: {g}"
                    );
                }
                assert!(s.factor(0.99) < 1.0);
                assert_eq!(s.factor(1.0), 0.0);
            }
        }
    }
}
