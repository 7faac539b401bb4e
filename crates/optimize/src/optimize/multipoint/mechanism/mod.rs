//! The design of a candidate on the one multi-point problem (`super::problem`;
//! `docs/model.md` §8, §8e): a variable-geometry mechanism, or the best fixed blade as the
//! mechanism with no settings (`super::no_settings`). One base twist shared by every
//! point, and at each point `k` a change within the mechanism's authority,
//!
//! `beta_k(x_i) = beta_base(x_i) + sum_j Phi_ij u_jk + delta_k`,
//!
//! with the settings `u_k` (modal amplitudes, or one angle per station for a limited twist:
//! `Phi = I`) bounded by `|u_jk| <= limit` and the collective `delta_k` meeting the point's
//! constraint, as for the best fixed twist. The lost energy `L(beta_base, u)` has the
//! gradient `dL/dbeta_base = sum_k g_k` and `dL/du_k = Phi^T g_k`, with `g_k` point `k`'s
//! gradient in its station angles (`super::point_loss`), and the Hessian blocks `sum_k H_k`,
//! `H_k Phi` and `Phi^T H_k Phi` from each point's Hessian `H_k` (`newton`). It is minimised
//! by a solver of `super::solver`, by default a projected Newton method (Bertsekas 1982): settings at a bound whose gradient points
//! out of the box stay there, Newton's step is taken in the others and projected on the box,
//! and halved until the loss falls.
//!
//! `L` is unchanged by a common shift of the base (the collectives absorb it) and by moving
//! the base by `Phi v` and every point's settings by `-v`, so the Newton matrix is singular;
//! the common shift is fixed as for the fixed twist (`newton::gauged`) and the rest by a
//! damping of 1e-10 of the mean curvature (the gradient has no component along those
//! directions, so the step has none either, to round-off). A matrix that is not positive
//! definite is damped a hundredfold more until it is (Levenberg-Marquardt). The start is the
//! best fixed twist (every setting zero), and only decreases are accepted, so a mechanism is
//! never worse than the best fixed twist and, started from a smaller authority's design
//! (which lies inside the larger box), never worse than that either.

mod bounds;
mod flight;
#[cfg(test)]
mod optimality_tests;

pub use super::problem::{AT_LIMIT, Actuation, Mechanism};
use super::problem::{Evaluation, Layout, Problem, State};
use super::solver::{Lbfgs, ProjectedNewton, ROUND_OFF, Solver, Termination};
use super::{ConstrainedPoint, FixedTwist, Method};
use crate::aero::strip::Blade;
pub use bounds::Bounds;
use flight::{Flight, fly};

/// The best design of a mechanism for a set of points.
#[derive(Debug, Clone, PartialEq)]
pub struct MechanismDesign {
    /// The shared base twist.
    pub base: Blade,
    /// Settings per point [rad]: the modal amplitudes, or the change at each station.
    pub settings: Vec<Vec<f64>>,
    /// The blade flown at each point (base and settings; before its collective).
    pub blades: Vec<Blade>,
    /// The collective shift per point [rad].
    pub shifts: Vec<f64>,
    /// `L` [J].
    pub loss: f64,
    /// `L` of the start (the best fixed twist, or the design it was started from) [J].
    pub start_loss: f64,
    pub iterations: u64,
    /// The drag coefficient added at each station of each point (a flap's; empty
    /// otherwise).
    pub extra_drag: Vec<Vec<f64>>,
    /// The shaft power at each point [W].
    pub powers: Vec<f64>,
    /// How its solver ended.
    pub termination: Termination,
    /// How it was found.
    pub method: Method,
}

/// The best design of `mechanism` for `points`, started from `start` (the best fixed
/// twist, every setting zero) or from `warm` (a design of the same mechanism at a smaller
/// authority) when given and inside the box. A zero authority gives the start itself.
/// Where the engine's power bounds a point and the design without the bound breaks it
/// (and the start keeps it), the design is optimised on the bound (`Bounds::Multipliers`).
pub fn best_mechanism(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &Mechanism,
    warm: Option<&MechanismDesign>,
) -> Result<MechanismDesign, crate::optimize::OptimizeError> {
    best_mechanism_with(
        points,
        start,
        mechanism,
        warm,
        Bounds::Multipliers,
        &ProjectedNewton::default(),
    )
}

/// [`best_mechanism`], the engine's bounds met as `bounds` says, minimised by `solver`
/// (L-BFGS taking over, where there is no box, if Newton's matrix is not positive definite
/// at the start).
pub fn best_mechanism_with(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &Mechanism,
    warm: Option<&MechanismDesign>,
    bounds: Bounds,
    solver: &dyn Solver,
) -> Result<MechanismDesign, crate::optimize::OptimizeError> {
    best_mechanism_within(points, start, mechanism, (warm, true), bounds, solver)
}

/// [`best_mechanism_with`] from `warm.0` (if any), which is itself the answer where the
/// design found flies worse only when `warm.1` (a design at the same points: not a wake
/// iteration's, whose loss is at another wake).
pub(super) fn best_mechanism_within(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &Mechanism,
    (warm, warm_may_win): (Option<&MechanismDesign>, bool),
    bounds: Bounds,
    solver: &dyn Solver,
) -> Result<MechanismDesign, crate::optimize::OptimizeError> {
    let design = within_bounds(
        points,
        start,
        mechanism,
        (warm, warm_may_win),
        bounds,
        solver,
    )?;
    // The settings are projected into the mechanism's box by every solver: a guarantee of
    // the code, checked here in debug builds (the tests check the design independently,
    // by brute force over the settings).
    debug_assert!(
        design
            .settings
            .iter()
            .flatten()
            .all(|u| u.abs() <= mechanism.limit * (1.0 + 1e-12)),
        "a setting outside its box of {} rad: {:?}",
        mechanism.limit,
        design.settings
    );
    Ok(design)
}

/// [`best_mechanism_within`] before its settings are checked.
fn within_bounds(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &Mechanism,
    (warm, warm_may_win): (Option<&MechanismDesign>, bool),
    bounds: Bounds,
    solver: &dyn Solver,
) -> Result<MechanismDesign, crate::optimize::OptimizeError> {
    let free = unbounded(points, start, mechanism, warm, warm_may_win, solver)?;
    let start_keeps = start.shifts.len() == points.len()
        && super::keeps_bounds(
            points,
            &vec![start.blade.clone(); points.len()],
            &start.shifts,
        );
    let free_keeps = points.iter().zip(&free.powers).all(|(p, &power)| {
        p.power_bound()
            .is_none_or(|max| power / max - 1.0 <= super::engine_bounds::BOUND_TOL)
    });
    if free_keeps || !start_keeps {
        return Ok(free);
    }
    match bounds {
        Bounds::Multipliers => {
            let on = super::engine_bounds::on_bounds(
                points,
                free,
                &|_: &ConstrainedPoint<'_>, k: usize, d: &MechanismDesign| d.powers[k],
                &|weighted: &[ConstrainedPoint<'_>], from: &MechanismDesign| {
                    let mut d = unbounded(weighted, start, mechanism, Some(from), false, solver)?;
                    // The loss of the original factors.
                    d.loss =
                        super::flown_loss_with_drag(points, &d.blades, &d.shifts, &d.extra_drag);
                    Ok(d)
                },
                start_keeps,
            )?;
            Ok(MechanismDesign {
                method: Method::PowerBounds,
                ..on
            })
        }
        Bounds::PullBack => {
            let back = bounds::pull_back(points, start, mechanism, free, start_keeps)?;
            Ok(MechanismDesign {
                method: Method::PulledBack,
                ..back
            })
        }
    }
}

/// [`best_mechanism`] without the engine's power bounds; with `warm_may_win`, the warm
/// start itself where the design found flies worse (an authority curve never falls; not for
/// a warm start of other factors, whose loss is not comparable).
fn unbounded(
    points: &[ConstrainedPoint<'_>],
    start: &FixedTwist,
    mechanism: &Mechanism,
    warm: Option<&MechanismDesign>,
    warm_may_win: bool,
    solver: &dyn Solver,
) -> Result<MechanismDesign, crate::optimize::OptimizeError> {
    let hub = points[0].model.propeller.hub_ratio;
    let layout = Layout::new(mechanism, &start.blade, hub);
    let (n, count) = (layout.n, points.len());
    let mut x0 = vec![0.0; n + count * layout.m];
    x0[..n].copy_from_slice(&start.blade.beta);
    let mut shifts: Vec<f64> = start.shifts.iter().copied().take(count).collect();
    shifts.resize(count, 0.0);
    let warm = warm.filter(|w| {
        w.settings.len() == count
            && w.settings.iter().all(|u| u.len() == layout.m)
            && w.settings
                .iter()
                .flatten()
                .all(|u| u.abs() <= mechanism.limit)
    });
    if let Some(w) = warm {
        x0[..n].copy_from_slice(&w.base.beta);
        for (k, u) in w.settings.iter().enumerate() {
            x0[n + k * layout.m..n + (k + 1) * layout.m].copy_from_slice(u);
        }
        shifts.copy_from_slice(&w.shifts);
    }
    if mechanism.limit == 0.0 {
        // No authority: the best fixed twist itself, with its own collectives.
        let blades = vec![start.blade.clone(); count];
        let (_, powers) = super::flown_loss(points, &blades, &shifts);
        return Ok(MechanismDesign {
            base: start.blade.clone(),
            settings: vec![vec![0.0; layout.m]; count],
            blades,
            shifts,
            loss: start.loss,
            start_loss: start.loss,
            iterations: 0,
            extra_drag: Vec::new(),
            powers,
            termination: Termination::Start,
            method: Method::Start,
        });
    }
    let first = Problem {
        points,
        layout: &layout,
        normaliser: 1.0,
    }
    .evaluate(&x0, &mut shifts, true, false)
    .ok_or(crate::optimize::OptimizeError::NoCommonPitch)?;
    let start_loss = first.loss;
    let normaliser = start_loss.abs().max(1e-12);
    let problem = Problem {
        points,
        layout: &layout,
        normaliser,
    };
    let begin = || State {
        x: x0.clone(),
        shifts: shifts.clone(),
        at: Evaluation {
            loss: first.loss / normaliser,
            gradient: first.gradient.iter().map(|g| g / normaliser).collect(),
            drag_slopes: first.drag_slopes.clone(),
            slopes: first.slopes.clone(),
        },
    };
    let mut outcome = solver.minimise(&problem, begin());
    let mut method = Method::Newton;
    if outcome.termination == Termination::NotConvex
        && outcome.iterations == 0
        && !problem.has_box()
    {
        // Not locally convex at the start: L-BFGS takes over.
        outcome = Lbfgs::default().minimise(&problem, begin());
        method = Method::Lbfgs;
    }
    let (state, iterations, termination) = (outcome.state, outcome.iterations, outcome.termination);
    // The last step, left unevaluated by the iteration, is taken unless it flies worse
    // than the last state (beyond the loss's round-off).
    let last = outcome.last.and_then(|(x, shifts)| {
        fly(points, &layout, &x, &shifts, true)
            .ok()
            .filter(|f| f.loss <= normaliser * (state.at.loss + ROUND_OFF * state.at.loss.abs()))
    });
    let flight = match last {
        Some(f) => f,
        None => fly(points, &layout, &state.x, &state.shifts, false)?,
    };
    let Flight {
        x,
        blades,
        shifts: final_shifts,
        loss,
        powers,
    } = flight;
    if let Some(w) = warm.filter(|w| warm_may_win && w.loss < loss) {
        // Round-off of the flights (their pitch solved again) may leave a design that the
        // iteration could not improve a few ulp above the warm start it began from: the
        // warm start is then the answer (an authority curve never falls).
        return Ok(MechanismDesign {
            start_loss,
            iterations,
            termination,
            ..w.clone()
        });
    }
    if x[..n] == start.blade.beta[..] && x[n..].iter().all(|u| *u == 0.0) {
        method = Method::Start;
    }
    let extra_drag = (0..count)
        .filter_map(|k| layout.extra_drag(&x, k))
        .collect();
    let base = Blade::from_stations(start.blade.x.clone(), x[..n].to_vec(), hub);
    let settings = (0..count)
        .map(|k| layout.settings(&x, k).to_vec())
        .collect();
    Ok(MechanismDesign {
        base,
        settings,
        blades,
        shifts: final_shifts,
        loss,
        start_loss,
        iterations,
        extra_drag,
        powers,
        termination,
        method,
    })
}
