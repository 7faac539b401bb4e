//! Variable-geometry mechanisms (`docs/model.md` §8d): one base twist shared by every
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
//! by a projected Newton method (Bertsekas 1982): settings at a bound whose gradient points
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
pub(super) mod iteration;
#[cfg(test)]
mod optimality_tests;
mod station_step;
mod step;
#[cfg(test)]
mod step_tests;

use super::solver::{Lbfgs, ProjectedNewton, Solver, Termination};
use super::{ConstrainedPoint, FixedTwist, Method, point_loss};
use crate::aero::strip::{Blade, StripModel};
pub use bounds::Bounds;
use flight::{Flight, fly};
use iteration::ROUND_OFF;
pub use iteration::State;
use nalgebra::{DMatrix, DVector};

/// How a mechanism changes the blade angles from one point to another.
#[derive(Debug, Clone, PartialEq)]
pub enum Actuation {
    /// Twist modes: the change at station `i` is `sum_j shapes[j][i] u_j`.
    Modes(Vec<Vec<f64>>),
    /// Any change at every station (a limited twist).
    Stations,
    /// A trailing-edge camber flap of deflection `delta` (one setting per point): the
    /// zero-lift angle at station `i` moves by `-shape[i] delta` (so the section sees the
    /// angle of attack of a blade turned by `shape[i] delta`) and its drag coefficient
    /// rises by `drag[i] delta^2` (`docs/model.md` §8e).
    Flap { shape: Vec<f64>, drag: Vec<f64> },
}

/// A mechanism: how it moves the blade and its authority.
#[derive(Debug, Clone, PartialEq)]
pub struct Mechanism {
    pub actuation: Actuation,
    /// The largest setting [rad] (a modal amplitude, or a station's change); may be
    /// infinite.
    pub limit: f64,
}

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

/// The damping of the singular directions, relative to the mean curvature.
pub(super) const DAMPING: f64 = 1e-10;
/// A setting within this of its bound [rad] counts as at the bound.
pub const AT_LIMIT: f64 = 1e-9;

/// The variables `(beta_base, u_1, .., u_K)` and their mode shapes.
pub struct Layout {
    /// Stations.
    pub(super) n: usize,
    /// Settings per point.
    pub(super) m: usize,
    /// `Phi` (n x m; not formed, n x 0, for a limited twist, whose `Phi = I`).
    pub(super) basis: DMatrix<f64>,
    /// Whether `Phi = I` (a limited twist).
    pub(super) stations: bool,
    /// A flap's drag coefficients per station (`Delta Cd = drag[i] delta^2`).
    pub(super) drag: Option<Vec<f64>>,
    pub(super) limit: f64,
    /// The stations' `x`.
    pub(super) x: Vec<f64>,
    pub(super) hub: f64,
    /// A flap's workspace: each point's model (by the address of the point's own) with
    /// the flap's drag of the last evaluation (`Layout::with_point`).
    flapped: std::cell::RefCell<Vec<Option<(usize, StripModel)>>>,
}

impl Layout {
    pub(super) fn new(mechanism: &Mechanism, template: &Blade, hub: f64) -> Self {
        let n = template.beta.len();
        let basis = match &mechanism.actuation {
            Actuation::Modes(shapes) => DMatrix::from_fn(n, shapes.len(), |i, j| shapes[j][i]),
            // `Phi = I`, never formed.
            Actuation::Stations => DMatrix::zeros(n, 0),
            Actuation::Flap { shape, .. } => DMatrix::from_column_slice(n, 1, shape),
        };
        Self {
            n,
            m: if mechanism.actuation == Actuation::Stations {
                n
            } else {
                basis.ncols()
            },
            stations: mechanism.actuation == Actuation::Stations,
            drag: match &mechanism.actuation {
                Actuation::Flap { drag, .. } => Some(drag.clone()),
                _ => None,
            },
            basis,
            limit: mechanism.limit,
            x: template.x.clone(),
            hub,
            flapped: std::cell::RefCell::new(Vec::new()),
        }
    }

    /// Point `k`'s settings in `x`.
    pub(super) fn settings<'x>(&self, x: &'x [f64], k: usize) -> &'x [f64] {
        &x[self.n + k * self.m..self.n + (k + 1) * self.m]
    }

    /// The blade flown at point `k`: `beta_base + Phi u_k`.
    pub(super) fn blade(&self, x: &[f64], k: usize) -> Blade {
        let u = self.settings(x, k);
        let beta = if self.stations {
            x[..self.n].iter().zip(u).map(|(b, c)| b + c).collect()
        } else {
            let change = &self.basis * DVector::from_column_slice(u);
            x[..self.n]
                .iter()
                .zip(change.iter())
                .map(|(b, c)| b + c)
                .collect()
        };
        Blade::from_stations(self.x.clone(), beta, self.hub)
    }

    /// Whether variable `i` is a setting at a bound that `gradient` pushes out of the box.
    pub(super) fn held(&self, x: &[f64], gradient: &[f64], i: usize) -> bool {
        i >= self.n
            && ((x[i] <= -self.limit + AT_LIMIT && gradient[i] > 0.0)
                || (x[i] >= self.limit - AT_LIMIT && gradient[i] < 0.0))
    }

    /// Point `k`'s added drag at each station (a flap's), if any.
    pub(super) fn extra_drag(&self, x: &[f64], k: usize) -> Option<Vec<f64>> {
        let drag = self.drag.as_ref()?;
        let delta = self.settings(x, k)[0];
        Some(drag.iter().map(|c| c * delta * delta).collect())
    }

    /// Point `k`'s model with its flap's drag, if the mechanism is a flap (a copy: for a
    /// design's closing flight).
    pub(super) fn model(
        &self,
        p: &ConstrainedPoint<'_>,
        x: &[f64],
        k: usize,
    ) -> Option<StripModel> {
        Some(p.model.with_extra_drag(&self.extra_drag(x, k)?))
    }

    /// `f` of point `k` as the mechanism flies it at `x`: for a flap, with its drag
    /// `drag_i delta^2` at every station, in point `k`'s own copy of its model in the
    /// layout's workspace (copied once per design, the drag then set in place: no model is
    /// copied per evaluation); else the point itself.
    pub(super) fn with_point<R>(
        &self,
        p: &ConstrainedPoint<'_>,
        x: &[f64],
        k: usize,
        f: impl FnOnce(&ConstrainedPoint<'_>) -> R,
    ) -> R {
        let Some(drag) = &self.drag else {
            return f(p);
        };
        let delta = self.settings(x, k)[0];
        let mut flapped = self.flapped.borrow_mut();
        if flapped.len() <= k {
            flapped.resize_with(k + 1, || None);
        }
        let address = std::ptr::from_ref(p.model) as usize;
        let slot = &mut flapped[k];
        let model = match slot {
            Some((a, model)) if *a == address => model,
            _ => &mut slot.insert((address, p.model.clone())).1,
        };
        for (s, d) in model.stations.iter_mut().zip(drag) {
            s.extra_drag = d * delta * delta;
        }
        f(&ConstrainedPoint { model, ..*p })
    }

    /// `x` with every setting clamped into the box.
    pub(super) fn project(&self, x: &mut [f64]) {
        for u in &mut x[self.n..] {
            *u = u.clamp(-self.limit, self.limit);
        }
    }

    /// Twist modes and the limited twist: every setting `j` centred in the box, the points'
    /// `u_j` moved by `-v_j` (the mid-range of their values) and the base by `Phi v`. The
    /// blades do not change (this is a null direction of `L`), so a setting is at its limit
    /// only where the authority binds: where the points' settings span the whole box. A
    /// flap's deflection is not moved (its drag depends on it).
    pub(super) fn centre(&self, x: &mut [f64]) {
        if self.drag.is_some() || self.m == 0 {
            return;
        }
        let (n, m) = (self.n, self.m);
        let count = (x.len() - n) / m;
        for j in 0..m {
            let (low, high) = (0..count)
                .map(|k| x[n + k * m + j])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), u| {
                    (l.min(u), h.max(u))
                });
            let mid = 0.5 * (low + high);
            if !(mid != 0.0 && mid.is_finite()) {
                continue;
            }
            for k in 0..count {
                let u = &mut x[n + k * m + j];
                *u = (*u - mid).clamp(-self.limit, self.limit);
            }
            if self.stations {
                x[j] += mid;
            } else {
                for (b, phi) in x[..n].iter_mut().zip(self.basis.column(j).iter()) {
                    *b += phi * mid;
                }
            }
        }
    }
}

/// What [`Problem::evaluate`] finds at a point of the iteration.
pub struct Evaluation {
    /// `L / normaliser`.
    pub(crate) loss: f64,
    /// Its gradient in `x` (zero unless asked for).
    pub(crate) gradient: Vec<f64>,
    /// A flap's `sum_i (dL_k/dCd_i) drag_i` [W] per point, without the point's factor
    /// (`super::point_loss`; zero for other mechanisms or without the gradient).
    pub(crate) drag_slopes: Vec<f64>,
    /// Each point's stations' `(l, c')` (`super::point_loss`; empty without the gradient),
    /// which the Hessian there reuses.
    pub(crate) slopes: Vec<Vec<(f64, f64)>>,
}

/// The one multi-point design problem (`docs/model.md` §8): the points, the variables'
/// layout (a shared blade shape and each point's settings through `Phi`; none for the best
/// fixed blade) and the normaliser of the loss (the start's `L`).
pub struct Problem<'p, 'a> {
    pub(crate) points: &'p [ConstrainedPoint<'a>],
    pub(crate) layout: &'p Layout,
    pub(crate) normaliser: f64,
}

impl Problem<'_, '_> {
    /// Whether the settings are bounded (a finite authority).
    pub(crate) fn has_box(&self) -> bool {
        self.layout.m > 0 && self.layout.limit.is_finite()
    }

    /// `L / normaliser` at `x` and its gradient (if asked for); the collectives
    /// warm-started from `shifts` (`predicted` to first order, or found before:
    /// `super::point_loss`) and updated. `None` when some point cannot be met.
    pub(crate) fn evaluate(
        &self,
        x: &[f64],
        shifts: &mut [f64],
        want_gradient: bool,
        predicted: bool,
    ) -> Option<Evaluation> {
        evaluate(
            self.points,
            self.layout,
            x,
            shifts,
            self.normaliser,
            want_gradient,
            predicted,
        )
    }

    /// The diagonal scaling of L-BFGS at `state` (`super::super::lbfgs`): `d_i =
    /// sqrt(|sum_k f_k s_k w_i dl_ik/dbeta|)` from each station's own curvature (the
    /// coupling through the collectives is of rank one per point and left to L-BFGS),
    /// floored at 1e-6 of the largest so that no variable is scaled away; a setting takes
    /// its station's (a limited twist) or the stations' root mean square (a mode).
    pub(crate) fn preconditioner(&self, state: &State) -> Vec<f64> {
        let (n, m) = (self.layout.n, self.layout.m);
        let mut curvature = vec![0.0; n];
        let mut terms = vec![(0.0, 0.0, 0.0, 0.0); n];
        for (k, (p, &shift)) in self.points.iter().zip(&state.shifts).enumerate() {
            let f = super::newton::point_scale(p, self.normaliser);
            if f == 0.0 {
                continue;
            }
            let blade = self.layout.blade(&state.x, k);
            super::newton::station_curvatures(p, &blade, shift, None, &mut terms);
            for ((s, c), &(_, _, dl, _)) in p.model.stations.iter().zip(&mut curvature).zip(&terms)
            {
                *c += f * s.quadrature_weight * dl;
            }
        }
        let largest = curvature.iter().fold(0.0f64, |m, c| m.max(c.abs()));
        let base: Vec<f64> = if largest > 0.0 && largest.is_finite() {
            curvature
                .iter()
                .map(|c| c.abs().max(1e-6 * largest).sqrt())
                .collect()
        } else {
            vec![1.0; n]
        };
        let mode = (base.iter().map(|d| d * d).sum::<f64>() / n.max(1) as f64).sqrt();
        let mut scale = base.clone();
        for _ in 0..self.points.len() {
            if self.layout.stations {
                scale.extend_from_slice(&base);
            } else {
                scale.extend(std::iter::repeat_n(mode, m));
            }
        }
        scale
    }
}

/// `L / normaliser` and its gradient (if asked for); the
/// collectives warm-started from `shifts` (`predicted` to first order, or found before:
/// `super::point_loss`) and updated. `None` when some point cannot be met.
fn evaluate(
    points: &[ConstrainedPoint<'_>],
    layout: &Layout,
    x: &[f64],
    shifts: &mut [f64],
    normaliser: f64,
    want_gradient: bool,
    predicted: bool,
) -> Option<Evaluation> {
    let n = layout.n;
    let mut gradient = vec![0.0; x.len()];
    let mut own = vec![0.0; n];
    let mut scratch = vec![(0.0, 0.0); n];
    let mut drag_slopes = Vec::with_capacity(points.len());
    let mut slopes = Vec::with_capacity(if want_gradient { points.len() } else { 0 });
    let mut total = 0.0;
    for (k, (p, shift)) in points.iter().zip(shifts.iter_mut()).enumerate() {
        let blade = layout.blade(x, k);
        let g = want_gradient.then_some((&mut own[..], &mut scratch[..]));
        let (lost, _, drag_slope) = layout.with_point(p, x, k, |p| {
            point_loss(p, &blade, shift, g, layout.drag.as_deref(), predicted)
        })?;
        total += p.factor * lost;
        drag_slopes.push(drag_slope);
        if want_gradient {
            slopes.push(scratch.clone());
            let f = p.factor / normaliser;
            for (g, o) in gradient[..n].iter_mut().zip(&own) {
                *g += f * o;
            }
            let settings = if layout.stations {
                DVector::from_column_slice(&own)
            } else {
                layout.basis.tr_mul(&DVector::from_column_slice(&own))
            };
            let offset = n + k * layout.m;
            for (g, s) in gradient[offset..offset + layout.m]
                .iter_mut()
                .zip(settings.iter())
            {
                *g += f * s;
            }
            if layout.drag.is_some() {
                // The flap's drag: dL/d delta += 2 delta sum_i (dL/dCd_i) drag_i.
                let delta = layout.settings(x, k)[0];
                gradient[offset] += f * 2.0 * delta * drag_slope;
            }
        }
    }
    Some(Evaluation {
        loss: total / normaliser,
        gradient,
        drag_slopes,
        slopes,
    })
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
    let first = evaluate(points, &layout, &x0, &mut shifts, 1.0, true, false)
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
