//! The one multi-point design problem (`docs/model.md` §8): every candidate blade that is
//! not a single segment's own optimum (the best fixed blade, twist modes, the limited twist,
//! the camber flap) is a shared blade shape `beta_base` and, at each point `k`, settings
//! `u_k` through a linear map `Phi` (none for the best fixed blade), its collective meeting
//! the point's constraint. Here are its variables' layout, its evaluation with gradient and
//! the state a solver (`super::solver`) moves; the Newton matrix is `super::newton`'s per
//! point and `super::solver::step`'s by blocks.

use super::{ConstrainedPoint, point_loss};
use crate::aero::strip::{Blade, StripModel};
use nalgebra::DMatrix;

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
    /// The evaluation's workspace, reused by every evaluation of the design.
    scratch: std::cell::RefCell<Scratch>,
}

/// The per-point workspace of an evaluation: the blade flown there, its gradient in the
/// station angles and each station's `(l, c')` (`super::point_loss`).
struct Scratch {
    blade: Blade,
    own: Vec<f64>,
    stations: Vec<(f64, f64)>,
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
            scratch: std::cell::RefCell::new(Scratch {
                blade: template.clone(),
                own: vec![0.0; n],
                stations: vec![(0.0, 0.0); n],
            }),
        }
    }

    /// Point `k`'s settings in `x`.
    pub(super) fn settings<'x>(&self, x: &'x [f64], k: usize) -> &'x [f64] {
        &x[self.n + k * self.m..self.n + (k + 1) * self.m]
    }

    /// The blade flown at point `k`: `beta_base + Phi u_k`.
    pub(super) fn blade(&self, x: &[f64], k: usize) -> Blade {
        let mut blade = Blade::from_stations(self.x.clone(), x[..self.n].to_vec(), self.hub);
        self.blade_into(x, k, &mut blade);
        blade
    }

    /// [`Layout::blade`] written into `blade` (of this layout's stations), allocating
    /// nothing.
    pub(super) fn blade_into(&self, x: &[f64], k: usize, blade: &mut Blade) {
        let u = self.settings(x, k);
        blade.beta.copy_from_slice(&x[..self.n]);
        if self.stations {
            for (b, c) in blade.beta.iter_mut().zip(u) {
                *b += c;
            }
        } else {
            for (j, &uj) in u.iter().enumerate() {
                for (b, phi) in blade.beta.iter_mut().zip(self.basis.column(j).iter()) {
                    *b += phi * uj;
                }
            }
        }
        blade.update_summary(self.hub);
    }

    /// `f` of the blade flown at point `k` ([`Layout::blade`]), written into the layout's
    /// workspace (no allocation); not within an evaluation, which holds the workspace.
    pub(super) fn with_blade<R>(&self, x: &[f64], k: usize, f: impl FnOnce(&Blade) -> R) -> R {
        let mut work = self.scratch.borrow_mut();
        self.blade_into(x, k, &mut work.blade);
        f(&work.blade)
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
pub(super) fn evaluate(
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
    let mut drag_slopes = Vec::with_capacity(points.len());
    let mut slopes = Vec::with_capacity(if want_gradient { points.len() } else { 0 });
    let mut total = 0.0;
    let mut work = layout.scratch.borrow_mut();
    let Scratch {
        blade,
        own,
        stations,
    } = &mut *work;
    for (k, (p, shift)) in points.iter().zip(shifts.iter_mut()).enumerate() {
        layout.blade_into(x, k, blade);
        let g = want_gradient.then_some((&mut own[..], &mut stations[..]));
        let (lost, _, drag_slope) = layout.with_point(p, x, k, |p| {
            point_loss(p, blade, shift, g, layout.drag.as_deref(), predicted)
        })?;
        total += p.factor * lost;
        drag_slopes.push(drag_slope);
        if want_gradient {
            slopes.push(stations.clone());
            let f = p.factor / normaliser;
            for (g, o) in gradient[..n].iter_mut().zip(own.iter()) {
                *g += f * o;
            }
            // dL/du_k = Phi^T g_k (Phi = I for the limited twist).
            let offset = n + k * layout.m;
            let settings = &mut gradient[offset..offset + layout.m];
            if layout.stations {
                for (g, o) in settings.iter_mut().zip(own.iter()) {
                    *g += f * o;
                }
            } else {
                for (j, g) in settings.iter_mut().enumerate() {
                    let dot: f64 = layout
                        .basis
                        .column(j)
                        .iter()
                        .zip(own.iter())
                        .map(|(a, b)| a * b)
                        .sum();
                    *g += f * dot;
                }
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

/// A solver's state: the variables, the collectives and what was found there.
pub struct State {
    pub(crate) x: Vec<f64>,
    pub(crate) shifts: Vec<f64>,
    pub(crate) at: Evaluation,
}
