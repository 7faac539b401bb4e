//! The solvers of the one multi-point design problem (`super::mechanism::Problem`: a shared
//! blade shape and per-point settings through `Phi`), behind one trait in the manner of the
//! `argmin` crate: a solver takes the problem and a start state and returns the state it
//! ended at with a typed [`Termination`].
//!
//! - [`ProjectedNewton`]: Newton's method on the free variables with the settings projected
//!   on their box (Bertsekas 1982; `super::mechanism`'s text). With no settings (the best
//!   fixed blade) it is Newton's method on the stationarity condition (`super::newton`).
//! - [`Lbfgs`]: L-BFGS with More-Thuente's line search (`argmin`), on diagonally scaled
//!   variables; for problems without a box (the best fixed blade, unlimited modes), the
//!   fallback where Newton's matrix cannot be made positive definite at the start.

mod projected;
mod station_step;
mod step;
#[cfg(test)]
mod step_tests;

use super::problem::{Evaluation, Problem, State};
pub(super) use projected::ROUND_OFF;
use std::cell::RefCell;

/// How a solver ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Termination {
    /// The decrease a further step promises is below the loss's round-off.
    Converged,
    /// The last step moved no variable by more than the step tolerance (1e-6 rad): the next
    /// would be of the order of its square.
    StepTolerance,
    /// No step along the search direction lowers the loss (at its round-off).
    NoDescent,
    /// The iteration budget ran out before the step tolerance was met.
    IterationsExhausted,
    /// No damping makes Newton's matrix positive definite (the problem is not locally
    /// convex there).
    NotConvex,
    /// The solver did not run (a zero authority: the start is the answer).
    Start,
    /// Another solver's result is the answer, and why.
    FellBack(String),
}

impl Termination {
    /// Whether the state it ended at is a minimum to the solver's tolerance (a budget that
    /// ran out, or a matrix that is not convex at the start, is not).
    pub fn converged(&self) -> bool {
        matches!(
            self,
            Self::Converged | Self::StepTolerance | Self::NoDescent | Self::Start
        )
    }
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Converged => f.write_str("converged (no decrease left above round-off)"),
            Self::StepTolerance => f.write_str("converged (last step below 1e-6 rad)"),
            Self::NoDescent => f.write_str("converged (no step lowers the loss)"),
            Self::IterationsExhausted => f.write_str("stopped: its iteration budget ran out"),
            Self::NotConvex => f.write_str("stopped: Newton's matrix is not positive definite"),
            Self::Start => f.write_str("not run (no authority)"),
            Self::FellBack(why) => write!(f, "fell back: {why}"),
        }
    }
}

/// Where a solver ended.
pub struct Outcome {
    /// The last state evaluated.
    pub state: State,
    /// A last step's variables and predicted collectives left unevaluated (a step below the
    /// tolerance: the design's closing flight evaluates it).
    pub last: Option<(Vec<f64>, Vec<f64>)>,
    pub iterations: u64,
    pub termination: Termination,
}

/// A minimiser of the multi-point problem.
pub trait Solver: Sync {
    /// Minimises `problem` from `state`, accepting only decreases.
    fn minimise(&self, problem: &Problem<'_, '_>, state: State) -> Outcome;
}

/// The projected Newton iteration, at most `iterations` steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ProjectedNewton {
    pub iterations: u64,
}

impl Default for ProjectedNewton {
    fn default() -> Self {
        Self {
            iterations: projected::ITERATIONS,
        }
    }
}

impl Solver for ProjectedNewton {
    fn minimise(&self, problem: &Problem<'_, '_>, state: State) -> Outcome {
        projected::minimise(problem, state, self.iterations)
    }
}

/// L-BFGS (`argmin`), at most `iterations` steps; a problem with a box is returned at its
/// start (`Termination::FellBack`: L-BFGS does not keep a box).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Lbfgs {
    pub iterations: u64,
}

impl Default for Lbfgs {
    fn default() -> Self {
        Self { iterations: 300 }
    }
}

impl Solver for Lbfgs {
    fn minimise(&self, problem: &Problem<'_, '_>, state: State) -> Outcome {
        if problem.has_box() {
            return Outcome {
                state,
                last: None,
                iterations: 0,
                termination: Termination::FellBack("L-BFGS does not keep a box".into()),
            };
        }
        let scale = problem.preconditioner(&state);
        let cost = Cost {
            problem,
            shifts: RefCell::new(state.shifts.clone()),
        };
        let (x, iterations, exhausted) =
            super::super::lbfgs::minimise(cost, &state.x, &scale, self.iterations);
        let mut shifts = state.shifts.clone();
        match problem.evaluate(&x, &mut shifts, true, false) {
            Some(at) if at.loss <= state.at.loss => Outcome {
                state: State { x, shifts, at },
                last: None,
                iterations,
                termination: if exhausted {
                    Termination::IterationsExhausted
                } else {
                    Termination::Converged
                },
            },
            _ => Outcome {
                state,
                last: None,
                iterations,
                termination: Termination::NoDescent,
            },
        }
    }
}

/// The problem as `argmin` sees it: the loss and its gradient, the collectives warm-started
/// from the last ones found. An infeasible point costs 1e3 times the start with a zero
/// gradient, which the line search rejects (the start is feasible).
struct Cost<'c, 'p, 'a> {
    problem: &'c Problem<'p, 'a>,
    shifts: RefCell<Vec<f64>>,
}

/// The cost of a point no pitch meets (the start's is 1).
const INFEASIBLE: f64 = 1e3;

impl Cost<'_, '_, '_> {
    fn at(&self, x: &[f64], gradient: bool) -> Option<Evaluation> {
        let mut shifts = self.shifts.borrow().clone();
        let e = self.problem.evaluate(x, &mut shifts, gradient, false)?;
        *self.shifts.borrow_mut() = shifts;
        Some(e)
    }
}

impl argmin::core::CostFunction for Cost<'_, '_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(self.at(x, false).map_or(INFEASIBLE, |e| e.loss))
    }
}

impl argmin::core::Gradient for Cost<'_, '_, '_> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, x: &Vec<f64>) -> Result<Vec<f64>, argmin::core::Error> {
        Ok(self
            .at(x, true)
            .map_or_else(|| vec![0.0; x.len()], |e| e.gradient))
    }
}
