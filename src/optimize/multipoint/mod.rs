//! Multi-point design of one fixed twist for several operating points.
//!
//! A constant-speed propeller keeps one twist shape `beta_i` (the station angles) and
//! re-pitches it in every segment `k` by a collective shift `delta_k(beta)` that meets the
//! segment's constraint `c_k(beta + delta_k) = target_k` exactly (thrust or power). The
//! objective is the mission's lost energy
//!
//! `L(beta) = sum_k f_k (P_k - T_k V_k) = sum_k f_k rho n^3 D^5 (CP_k - J_k CT_k)`,
//!
//! Lock's power loss (Eq. 33) times the segment's time and weight `f_k`. Its gradient is
//! analytic: with the station derivatives `dTc/dbeta`, `dPc/dbeta` (Eqs. 25-26 times
//! `dCl/dbeta`) at the shifted angles, `l_i = dPc_i/dbeta - J dTc_i/dbeta`, and the implicit
//! shift `d delta_k/d beta_i = -w_i c'_i / sum_j w_j c'_j` (`c' = dPc/dbeta` or `dTc/dbeta`),
//!
//! `dL/dbeta_i = sum_k f_k rho n^3 D^5 [w_i l_i + (sum_j w_j l_j) d delta_k/d beta_i]`.
//!
//! The objective is invariant under a common shift of all `beta_i` (the collectives absorb
//! it), and the gradient is orthogonal to that direction. It is minimised by Newton's
//! method on its stationarity condition (`newton`), started from a given blade; where that
//! is not locally convex at the start, by L-BFGS (the `argmin` crate, More-Thuente line
//! search) on preconditioned angles. Both only accept decreases, so the result is never
//! worse than the start.
//!
//! Engine limits (`docs/model.md` §8c): a point may bound the shaft power,
//! `g_c = P_c(beta)/P_max,c - 1 <= 0` (only points flown at a thrust can break it: at a
//! power target every blade takes the same power). When the unconstrained optimum keeps
//! every bound it is the answer (an inactive constraint changes nothing). Otherwise the
//! bounds enter an augmented Lagrangian (Powell-Hestenes-Rockafellar),
//! `L/L0 + sum_c (rho/2) [max(0, g_c + lambda_c/rho)^2 - (lambda_c/rho)^2]`, minimised by
//! the same L-BFGS from the unconstrained optimum, with `lambda_c <- max(0, lambda_c +
//! rho g_c)` after each minimisation and `rho` raised tenfold while the largest violation
//! does not fall fourfold. At a thrust target `T V` is fixed, so `dP_c/dbeta =
//! dL_c/dbeta` and the bounds' gradients cost nothing more. What violation is left at the
//! end (round-off) is removed by moving back towards the start blade, which keeps every
//! bound: the largest step `t` of `beta_start + t (beta - beta_start)` that keeps them,
//! by bisection. The result keeps every bound.

mod mechanism;

mod engine_bounds;
mod method;
mod newton;
mod point_loss;
mod restore;
mod settled;

use point_loss::{point_loss, point_slopes};
use restore::restore;

pub use mechanism::{AT_LIMIT, Actuation, Mechanism, MechanismDesign, best_mechanism};
pub use method::Method;
pub use settled::{best_fixed_twist_settled, best_mechanism_settled};

use super::lbfgs;
use crate::aero::strip::{Blade, PitchTarget, StripModel};
use argmin::core::{CostFunction, Gradient};
use std::sync::Mutex;

/// One term of a multi-point objective: a condition (the model), the constraint the blade
/// meets there, and the term's factor (time times weighting).
#[derive(Debug, Clone, Copy)]
pub struct ConstrainedPoint<'a> {
    pub model: &'a StripModel,
    /// The constraint the re-pitched blade meets.
    pub target: PitchTarget,
    /// Factor of the point's lost power [s]: segment time times its weighting (0: a point
    /// that only bounds the power).
    pub factor: f64,
    /// The most shaft power [W] the blade may take there (the engine's), if bounded.
    pub max_power: Option<f64>,
}

impl ConstrainedPoint<'_> {
    /// Of a station's slopes of thrust and power (`dtc`, `dpc`, in any one variable),
    /// the one of the quantity the point is held to: the power's at a power target, else
    /// the thrust's.
    fn held_slope(&self, dtc: f64, dpc: f64) -> f64 {
        match self.target {
            PitchTarget::PowerCoefficient(_) => dpc,
            _ => dtc,
        }
    }

    /// The power bound that a blade's shape can break: at a thrust target (at a power
    /// target the power is the target, the same for every blade).
    fn power_bound(&self) -> Option<f64> {
        match self.target {
            PitchTarget::PowerCoefficient(_) => None,
            _ => self.max_power,
        }
    }
}

/// The best fixed twist found.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedTwist {
    pub blade: Blade,
    /// Collective shift per point [rad].
    pub shifts: Vec<f64>,
    /// `L` [J].
    pub loss: f64,
    /// `L` of the starting blade [J].
    pub start_loss: f64,
    pub iterations: u64,
    /// How it was found.
    pub method: Method,
}

/// The L-BFGS problem: cost and gradient of `L / L0`.
struct Problem<'a, 'b> {
    points: &'b [ConstrainedPoint<'a>],
    template: Blade,
    shifts: Mutex<Vec<f64>>,
    normaliser: f64,
    /// The power bounds' augmented Lagrangian, when they are part of the cost.
    bounds: Option<Lagrangian>,
}

/// The augmented Lagrangian's state: the penalty `rho` and a multiplier per point (0 where
/// a point has no bound).
#[derive(Debug, Clone)]
struct Lagrangian {
    rho: f64,
    lambda: Vec<f64>,
}

impl Problem<'_, '_> {
    /// Cost and (optionally) gradient; `None` when some point cannot be met.
    fn evaluate(&self, beta: &[f64], want_gradient: bool) -> Option<(f64, Vec<f64>)> {
        let n = beta.len();
        let blade = Blade {
            beta: beta.to_vec(),
            ..self.template.clone()
        };
        let mut gradient = vec![0.0; n];
        let mut own = vec![0.0; n];
        let mut scratch = vec![(0.0, 0.0); n];
        let mut shifts = self.shifts.lock().expect("shift lock");
        let mut trial = shifts.clone();
        let (mut total, mut penalty) = (0.0, 0.0);
        for (c, (p, shift)) in self.points.iter().zip(trial.iter_mut()).enumerate() {
            let g = want_gradient.then_some((&mut own[..], &mut scratch[..]));
            let (lost, power, _) = point_loss(p, &blade, shift, g, None, false)?;
            total += p.factor * lost;
            // (rho/2) max(0, g + lambda/rho)^2 - lambda^2/(2 rho), g = P/P_max - 1; its
            // gradient rho max(0, g + lambda/rho) dP/dbeta / P_max, dP/dbeta = dL/dbeta.
            let weight = match (p.power_bound(), &self.bounds) {
                (Some(max), Some(al)) => {
                    let shifted = (power / max - 1.0 + al.lambda[c] / al.rho).max(0.0);
                    penalty += 0.5 * al.rho * (shifted * shifted)
                        - 0.5 * al.lambda[c] * al.lambda[c] / al.rho;
                    al.rho * shifted / max
                }
                _ => 0.0,
            };
            if want_gradient {
                let f = p.factor / self.normaliser + weight;
                for (g, o) in gradient.iter_mut().zip(&own) {
                    *g += f * o;
                }
            }
        }
        *shifts = trial;
        Some((total / self.normaliser + penalty, gradient))
    }
}

/// An infeasible shape costs 1e3 times the start with a zero gradient, which the line
/// search rejects (the start is feasible).
const INFEASIBLE: f64 = 1e3;

impl CostFunction for Problem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, beta: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(self.evaluate(beta, false).map_or(INFEASIBLE, |r| r.0))
    }
}

impl Gradient for Problem<'_, '_> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, beta: &Vec<f64>) -> Result<Vec<f64>, argmin::core::Error> {
        Ok(self
            .evaluate(beta, true)
            .map_or_else(|| vec![0.0; beta.len()], |r| r.1))
    }
}

/// Lost energy `L` [J] of `blade`'s angles and its gradient, with collective shifts
/// warm-started from `shifts` (and updated). `None` when some point cannot be met.
fn loss_and_gradient(
    points: &[ConstrainedPoint<'_>],
    blade: &Blade,
    shifts: &mut [f64],
) -> Option<(f64, Vec<f64>)> {
    let problem = Problem {
        points,
        template: blade.clone(),
        shifts: Mutex::new(shifts.to_vec()),
        normaliser: 1.0,
        bounds: None,
    };
    let result = problem.evaluate(&blade.beta, true)?;
    shifts.copy_from_slice(&problem.shifts.lock().expect("shift lock"));
    Some(result)
}

/// The diagonal preconditioner of [`lbfgs::minimise`] at `blade` (collective shifts `shifts`):
/// `d_i = sqrt(|sum_k f_k s_k w_i dl_ik/dbeta|)` from the station's own curvature (central
/// differences of `l_ik = dPc/dbeta - J dTc/dbeta`, step 1e-5 rad; the coupling through the
/// collectives is of rank one per point and left to L-BFGS), floored at 1e-6 of the largest
/// so that no angle is scaled away.
fn preconditioner(
    points: &[ConstrainedPoint<'_>],
    blade: &Blade,
    shifts: &[f64],
    normaliser: f64,
) -> Vec<f64> {
    let n = blade.beta.len();
    let mut curvature = vec![0.0; n];
    let mut terms = vec![(0.0, 0.0, 0.0, 0.0); n];
    for (p, &shift) in points.iter().zip(shifts) {
        let f = newton::point_scale(p, normaliser);
        if f == 0.0 {
            continue;
        }
        newton::station_curvatures(p, blade, shift, None, &mut terms);
        for ((s, c), &(_, _, dl, _)) in p
            .model
            .stations
            .iter()
            .zip(curvature.iter_mut())
            .zip(&terms)
        {
            *c += f * s.quadrature_weight * dl;
        }
    }
    let largest = curvature.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if !(largest > 0.0 && largest.is_finite()) {
        return vec![1.0; curvature.len()];
    }
    curvature
        .iter()
        .map(|c| c.abs().max(1e-6 * largest).sqrt())
        .collect()
}

/// The lost energy `L` [J] of `blade` and its power bounds' violations
/// `g_c = P_c/P_max,c - 1` (0 where a point has no bound); `None` when some point cannot be met. `shifts`
/// warm-start the pitch solves and are updated.
fn loss_and_violations(
    points: &[ConstrainedPoint<'_>],
    blade: &Blade,
    shifts: &mut [f64],
) -> Option<(f64, Vec<f64>)> {
    let mut loss = 0.0;
    let mut violations = Vec::with_capacity(points.len());
    for (p, shift) in points.iter().zip(shifts.iter_mut()) {
        let (lost, power, _) = point_loss(p, blade, shift, None, None, false)?;
        loss += p.factor * lost;
        violations.push(p.power_bound().map_or(0.0, |max| power / max - 1.0));
    }
    Some((loss, violations))
}

/// The largest violation (0 when every bound is kept).
fn worst(violations: &[f64]) -> f64 {
    violations.iter().fold(0.0, |m, &g| m.max(g))
}

/// Outer iterations of the augmented Lagrangian, its first penalty and the violation
/// (relative power) it aims at.
const AUGMENTED_ITERATIONS: usize = 12;
const FIRST_PENALTY: f64 = 1e3;
const VIOLATION_TOLERANCE: f64 = 1e-10;

/// Minimises the lost energy over one twist shape, starting from `start`, keeping every
/// point's power bound when the start keeps them (see the module's text). The result is
/// never worse than the start and keeps every bound the start keeps.
pub fn best_fixed_twist(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
) -> Result<FixedTwist, super::OptimizeError> {
    best_fixed_twist_from(points, start, &[])
}

/// [`best_fixed_twist`] with the start blade's collective shifts at the first points
/// already known (`known[k]`, as `StripModel::collective_shift` gives them: a
/// cross-evaluation of the start blade), so that they are not solved again.
pub fn best_fixed_twist_from(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
    known: &[Option<f64>],
) -> Result<FixedTwist, super::OptimizeError> {
    let mut shifts = vec![0.0; points.len()];
    for (k, (p, s)) in points.iter().zip(shifts.iter_mut()).enumerate() {
        *s = match known.get(k).copied().flatten() {
            Some(shift) => shift,
            None => p.model.collective_shift(start, p.target)?,
        };
    }
    let (start_loss, _) =
        loss_and_gradient(points, start, &mut shifts).ok_or(super::OptimizeError::NoCommonPitch)?;
    let normaliser = start_loss.abs().max(1e-12);
    let problem = |bounds: Option<Lagrangian>, shifts: &[f64]| Problem {
        points,
        template: start.clone(),
        shifts: Mutex::new(shifts.to_vec()),
        normaliser,
        bounds,
    };
    let hub = points[0].model.propeller.hub_ratio;
    let blade_of = |beta: Vec<f64>| Blade::from_stations(start.x.clone(), beta, hub);
    let scale = || preconditioner(points, start, &shifts, normaliser);
    let (beta, mut iterations, mut method) =
        match newton::minimise(points, start, &mut shifts.clone(), normaliser) {
            Some((beta, k)) => (beta, k, Method::Newton),
            None => {
                let (beta, k) = lbfgs::minimise(problem(None, &shifts), &start.beta, &scale());
                (beta, k, Method::Lbfgs)
            }
        };
    let mut blade = start.clone();
    let mut warm = shifts.clone();
    let start_keeps = loss_and_violations(points, start, &mut shifts.clone())
        .is_some_and(|(_, g)| worst(&g) <= 0.0);
    match loss_and_violations(points, &blade_of(beta.clone()), &mut warm) {
        Some((loss, g)) if worst(&g) <= 0.0 && loss <= start_loss => blade = blade_of(beta),
        // Every bound kept, but worse than the start: the start.
        Some((_, g)) if worst(&g) <= 0.0 => {}
        // A bound is broken (and the start keeps them all): the augmented Lagrangian.
        Some((_, mut g)) if start_keeps => {
            let mut al = Lagrangian {
                rho: FIRST_PENALTY,
                lambda: vec![0.0; points.len()],
            };
            let mut beta = beta;
            let mut last = worst(&g);
            let scale = scale();
            for _ in 0..AUGMENTED_ITERATIONS {
                let (next, k) = lbfgs::minimise(problem(Some(al.clone()), &warm), &beta, &scale);
                iterations += k;
                let Some((_, now)) =
                    loss_and_violations(points, &blade_of(next.clone()), &mut warm)
                else {
                    break;
                };
                beta = next;
                g = now;
                for (l, gc) in al.lambda.iter_mut().zip(&g) {
                    *l = (*l + al.rho * gc).max(0.0);
                }
                let violation = worst(&g);
                if violation <= VIOLATION_TOLERANCE {
                    break;
                }
                if violation > 0.25 * last {
                    al.rho *= 10.0;
                }
                last = violation;
            }
            let candidate = restore(points, start, &blade_of(beta), &shifts, &blade_of);
            if let Some((loss, g)) = loss_and_violations(points, &candidate, &mut shifts.clone())
                && worst(&g) <= 0.0
                && loss <= start_loss
            {
                blade = candidate;
                method = Method::PowerBounds;
            }
        }
        _ => {}
    }
    // The optimised blade's collectives continue the start's (the iterations tracked them
    // from there): Newton's method from the last ones found.
    let mut final_shifts = if blade.beta == start.beta {
        method = Method::Start;
        shifts
    } else {
        warm
    };
    for (p, s) in points.iter().zip(final_shifts.iter_mut()) {
        *s = p.model.collective_shift_near(&blade, p.target, *s)?;
    }
    let (loss, _) = flown_loss(points, &vec![blade.clone(); points.len()], &final_shifts);
    Ok(FixedTwist {
        blade,
        shifts: final_shifts,
        loss,
        start_loss,
        iterations,
        method,
    })
}

/// `L` [J] of `blades[k]` flown at point `k` with collective `shifts[k]`, and the points'
/// shaft powers [W].
fn flown_loss(
    points: &[ConstrainedPoint<'_>],
    blades: &[Blade],
    shifts: &[f64],
) -> (f64, Vec<f64>) {
    let mut loss = 0.0;
    let powers = points
        .iter()
        .zip(blades)
        .zip(shifts)
        .map(|((p, blade), &shift)| {
            let m = p.model;
            let c = m.coefficients(&blade.beta, shift);
            let scale = m.condition.power_scale(m.propeller.diameter);
            loss += p.factor * scale * c.lost_power(m.advance_ratio());
            scale * c.cp
        })
        .collect();
    (loss, powers)
}

/// `L` [J] of `blades[k]` flown at point `k` with collective `shifts[k]` and the drag
/// increment `extra_drag[k]` at its stations where given (a flap's).
fn flown_loss_with_drag(
    points: &[ConstrainedPoint<'_>],
    blades: &[Blade],
    shifts: &[f64],
    extra_drag: &[Vec<f64>],
) -> f64 {
    points
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let model = match extra_drag.get(k) {
                Some(extra) => std::borrow::Cow::Owned(p.model.with_extra_drag(extra)),
                None => std::borrow::Cow::Borrowed(p.model),
            };
            let c = model.coefficients(&blades[k].beta, shifts[k]);
            p.factor
                * model.condition.power_scale(model.propeller.diameter)
                * c.lost_power(model.advance_ratio())
        })
        .sum()
}

/// Whether `blades[k]`, re-pitched to point `k`'s constraint from the shift `shifts[k]`,
/// keeps every point's power bound (the shifts may be another model's: a frozen wake's).
fn keeps_bounds(points: &[ConstrainedPoint<'_>], blades: &[Blade], shifts: &[f64]) -> bool {
    let repitched: Option<Vec<f64>> = points
        .iter()
        .zip(blades)
        .zip(shifts)
        .map(|((p, b), &s)| p.model.collective_shift_near(b, p.target, s).ok())
        .collect();
    let Some(repitched) = repitched else {
        return false;
    };
    let (_, powers) = flown_loss(points, blades, &repitched);
    points
        .iter()
        .zip(&powers)
        .all(|(p, &power)| p.power_bound().is_none_or(|max| power <= max))
}

#[cfg(test)]
mod mechanism_tests;
#[cfg(test)]
mod tests;
