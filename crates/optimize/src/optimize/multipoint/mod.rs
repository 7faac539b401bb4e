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
//! it), and the gradient is orthogonal to that direction.
//!
//! **One problem for every candidate.** The best fixed blade is the mechanism with no
//! settings ([`no_settings`]): one design problem (`mechanism::Problem`: a shared blade
//! shape plus each point's settings through a linear map `Phi`) serves the best fixed blade,
//! twist modes, the limited twist and the camber flap, with one evaluation, gradient and
//! Hessian (`mechanism`, `newton`), one handler of the engine's limits (`engine_bounds`:
//! every candidate optimised on a binding bound by its multiplier), and the solvers behind
//! one trait (`solver`: projected Newton, which without settings is Newton's method on the
//! stationarity condition; L-BFGS where Newton's matrix is not positive definite at the
//! start), each ending with a typed [`Termination`]. Every solver only accepts decreases,
//! so the result is never worse than the start.
//!
//! Engine limits (`docs/model.md` §8c): a point may bound the shaft power, `P_c(beta) <=
//! P_max,c` (only points flown at a thrust can break it: at a power target every blade
//! takes the same power). When the unconstrained optimum keeps every bound it is the answer
//! (an inactive constraint changes nothing). Otherwise each binding bound's multiplier is
//! the root of its power's excess (`engine_bounds`), and the design is the unconstrained
//! optimum of the points with their factors raised by the multipliers: it meets every
//! binding bound from inside, within 1e-6 of the engine's power. Where a displaced wake
//! does not settle with the design on its bounds, the design is pulled back along the line
//! to its start until every bound holds (`Bounds::PullBack`, `settled`).

mod mechanism;

mod engine_bounds;
mod method;
mod newton;
mod point_loss;
mod problem;
mod settled;
pub mod solver;

use point_loss::{point_loss, point_slopes};

pub use mechanism::{
    AT_LIMIT, Actuation, Bounds, Mechanism, MechanismDesign, best_mechanism, best_mechanism_with,
};
pub use method::Method;
pub use settled::{best_fixed_twist_settled, best_mechanism_settled};
pub use solver::{Lbfgs, ProjectedNewton, Solver, Termination};

use crate::aero::strip::{Blade, PitchTarget, StripModel};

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
    /// How its solver ended.
    pub termination: Termination,
}

/// The best fixed blade as the one problem sees it: the mechanism with no settings
/// (`Phi` of no columns), whose authority therefore never binds.
pub fn no_settings() -> Mechanism {
    Mechanism {
        actuation: Actuation::Modes(Vec::new()),
        limit: f64::INFINITY,
    }
}

/// Lost energy `L` [J] of `blade`'s angles and its gradient, with collective shifts
/// warm-started from `shifts` (and updated). `None` when some point cannot be met.
fn loss_and_gradient(
    points: &[ConstrainedPoint<'_>],
    blade: &Blade,
    shifts: &mut [f64],
) -> Option<(f64, Vec<f64>)> {
    let n = blade.beta.len();
    let (mut own, mut scratch) = (vec![0.0; n], vec![(0.0, 0.0); n]);
    let mut gradient = vec![0.0; n];
    let mut total = 0.0;
    for (p, shift) in points.iter().zip(shifts.iter_mut()) {
        let (lost, _, _) =
            point_loss(p, blade, shift, Some((&mut own, &mut scratch)), None, false)?;
        total += p.factor * lost;
        for (g, o) in gradient.iter_mut().zip(&own) {
            *g += p.factor * o;
        }
    }
    Some((total, gradient))
}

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
    best_fixed_twist_with(
        points,
        start,
        known,
        Bounds::Multipliers,
        &ProjectedNewton::default(),
    )
}

/// [`best_fixed_twist_from`] as the one problem with no settings
/// ([`best_mechanism_with`]), the engine's bounds met as `bounds` says, by `solver`.
pub fn best_fixed_twist_with(
    points: &[ConstrainedPoint<'_>],
    start: &Blade,
    known: &[Option<f64>],
    bounds: Bounds,
    solver: &dyn Solver,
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
    let begin = FixedTwist {
        blade: start.clone(),
        shifts,
        loss: start_loss,
        start_loss,
        iterations: 0,
        method: Method::Start,
        termination: Termination::Start,
    };
    let d = best_mechanism_with(points, &begin, &no_settings(), None, bounds, solver)?;
    Ok(FixedTwist {
        blade: d.base,
        shifts: d.shifts,
        loss: d.loss,
        start_loss,
        iterations: d.iterations,
        method: d.method,
        termination: d.termination,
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
