//! L-BFGS (the `argmin` crate, More-Thuente line search) on diagonally scaled variables:
//! one of the multi-point problem's solvers (`multipoint::solver`, `docs/model.md` §8).

use argmin::core::{CostFunction, Executor, Gradient, State, TerminationReason};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::quasinewton::LBFGS;

/// L-BFGS on `problem` from `start`, in the variables `y_i = scale_i x_i`, at most
/// `iterations` steps: the best variables found, the iterations, and whether the budget ran
/// out (the start, 0 and `false` when the line search fails at once).
pub fn minimise<P>(
    problem: P,
    start: &[f64],
    scale: &[f64],
    iterations: u64,
) -> (Vec<f64>, u64, bool)
where
    P: CostFunction<Param = Vec<f64>, Output = f64>
        + Gradient<Param = Vec<f64>, Gradient = Vec<f64>>,
{
    let solver = LBFGS::new(MoreThuenteLineSearch::new(), 10)
        .with_tolerance_grad(1e-10)
        .and_then(|s| s.with_tolerance_cost(1e-15))
        .expect("valid L-BFGS tolerances");
    let scaled = Scaled {
        problem,
        scale: scale.to_vec(),
    };
    let y0: Vec<f64> = start.iter().zip(scale).map(|(b, d)| b * d).collect();
    match Executor::new(scaled, solver)
        .configure(|state| state.param(y0).max_iters(iterations))
        .run()
    {
        Ok(res) => {
            let state = res.state();
            let beta = state.get_best_param().map_or_else(
                || start.to_vec(),
                |y| y.iter().zip(scale).map(|(y, d)| y / d).collect(),
            );
            let exhausted =
                state.get_termination_reason() == Some(&TerminationReason::MaxItersReached);
            (beta, state.get_iter(), exhausted)
        }
        // A failed line search leaves the start, which is feasible.
        Err(_) => (start.to_vec(), 0, false),
    }
}

/// The problem in the scaled angles `y_i = d_i beta_i` (a diagonal preconditioner:
/// `d_i^2` estimates `d^2 L/d beta_i^2`, so that L-BFGS sees a Hessian near the identity).
struct Scaled<P> {
    problem: P,
    scale: Vec<f64>,
}

impl<P> Scaled<P> {
    fn angles(&self, y: &[f64]) -> Vec<f64> {
        y.iter().zip(&self.scale).map(|(y, d)| y / d).collect()
    }
}

impl<P: CostFunction<Param = Vec<f64>, Output = f64>> CostFunction for Scaled<P> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, y: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        self.problem.cost(&self.angles(y))
    }
}

impl<P: Gradient<Param = Vec<f64>, Gradient = Vec<f64>>> Gradient for Scaled<P> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, y: &Vec<f64>) -> Result<Vec<f64>, argmin::core::Error> {
        let g = self.problem.gradient(&self.angles(y))?;
        Ok(g.iter().zip(&self.scale).map(|(g, d)| g / d).collect())
    }
}
