//! Tests of the multi-point design: gradients, Newton's Hessian, Newton against L-BFGS.

use super::*;
use crate::aero::strip::{Condition, ModelOptions, beech_takeoff_model};
use crate::optimize::{self, Objective};

/// The analytic gradient of the lost energy against central differences, at a blade
/// between two designs (so that neither point is at its optimum).
#[test]
fn gradient_matches_finite_differences() {
    let takeoff = beech_takeoff_model();
    let cruise_condition = Condition::new(2.0, 1600.0, 3000.0).unwrap();
    let cruise = StripModel::new(
        &takeoff.propeller,
        &cruise_condition,
        &ModelOptions::default(),
    )
    .unwrap();
    let a = optimize::optimize(&takeoff, Objective::MaxEfficiency).unwrap();
    let b = optimize::optimize(&cruise, Objective::MaxEfficiency).unwrap();
    let points = [
        ConstrainedPoint {
            model: &takeoff,
            target: PitchTarget::PowerCoefficient(a.coefficients.cp),
            factor: 3600.0,
            max_power: None,
        },
        ConstrainedPoint {
            model: &cruise,
            target: PitchTarget::ThrustCoefficient(b.coefficients.ct),
            factor: 7200.0,
            max_power: None,
        },
    ];
    let mut blade = a.blade.clone();
    for (i, beta) in blade.beta.iter_mut().enumerate() {
        *beta = 0.5 * (a.blade.beta[i] + b.blade.beta[i]) + 0.01 * (i as f64 * 0.7).sin();
    }
    let mut shifts: Vec<f64> = points
        .iter()
        .map(|p| p.model.collective_shift(&blade, p.target).unwrap())
        .collect();
    let (_, gradient) = loss_and_gradient(&points, &blade, &mut shifts).unwrap();
    let h = 1e-6;
    let scale = gradient.iter().fold(0.0f64, |m, g| m.max(g.abs()));
    for i in (0..blade.beta.len()).step_by(3) {
        let (mut up, mut down) = (blade.clone(), blade.clone());
        up.beta[i] += h;
        down.beta[i] -= h;
        let (mut s1, mut s2) = (shifts.clone(), shifts.clone());
        let (lu, _) = loss_and_gradient(&points, &up, &mut s1).unwrap();
        let (ld, _) = loss_and_gradient(&points, &down, &mut s2).unwrap();
        let fd = (lu - ld) / (2.0 * h);
        // Central differences: error ~h^2 times the third derivative plus round-off
        // ~1e-16 L/h; 1e-5 of the largest gradient component covers both.
        assert!(
            (fd - gradient[i]).abs() <= 1e-5 * scale,
            "station {i}: FD {fd} vs analytic {}",
            gradient[i]
        );
    }
    // A common shift of every angle changes nothing (the collectives absorb it).
    let sum: f64 = gradient.iter().sum();
    assert!(sum.abs() <= 1e-8 * scale * gradient.len() as f64);
}

/// The Beech blade's models at `(J, rpm, altitude [m])` conditions (`None` where a tip
/// would be supersonic).
pub(super) fn models(conditions: &[(f64, f64, f64)]) -> Option<Vec<StripModel>> {
    let propeller = beech_takeoff_model().propeller;
    conditions
        .iter()
        .map(|&(j, rpm, altitude)| {
            let c = Condition::new(j, rpm, altitude).ok()?;
            StripModel::new(&propeller, &c, &ModelOptions::default()).ok()
        })
        .collect()
}

/// Points at `models`: the first held to its most efficient design's power, the others to
/// their designs' thrust scaled by `loads`, with factors `factors`; and those designs.
pub(super) fn points<'a>(
    models: &'a [StripModel],
    loads: &[f64],
    factors: &[f64],
) -> Option<(Vec<ConstrainedPoint<'a>>, Vec<optimize::Design>)> {
    let designs: Vec<_> = models
        .iter()
        .map(|m| optimize::optimize(m, Objective::MaxEfficiency).ok())
        .collect::<Option<_>>()?;
    let points = models
        .iter()
        .zip(&designs)
        .enumerate()
        .map(|(k, (model, d))| ConstrainedPoint {
            model,
            target: if k == 0 {
                PitchTarget::PowerCoefficient(d.coefficients.cp)
            } else {
                PitchTarget::ThrustCoefficient(d.coefficients.ct * loads[k])
            },
            factor: factors[k],
            max_power: None,
        })
        .collect();
    Some((points, designs))
}

/// The three Beech points of the engine-limit tests (take-off, a climb at altitude, a
/// cruise at 1.15 times its design's thrust).
pub(super) fn engine_limit_models() -> Vec<StripModel> {
    models(&[
        (1.0, 1700.0, 0.0),
        (2.0, 1600.0, 3000.0),
        (1.5, 1600.0, 0.0),
    ])
    .unwrap()
}

/// [`engine_limit_models`]' points (factors 3600, 7200 and 900 s) and their designs.
pub(super) fn engine_limit_points(
    models: &[StripModel],
) -> (Vec<ConstrainedPoint<'_>>, Vec<optimize::Design>) {
    points(models, &[1.0, 1.0, 1.15], &[3600.0, 7200.0, 900.0]).unwrap()
}

/// A random problem: conditions, loads and factors (see [`problems`]).
pub(super) type RandomProblem = (Vec<(f64, f64, f64)>, Vec<f64>, Vec<f64>);

/// Random two- and three-point problems of the Beech blade: `(J, rpm, altitude [m])` per
/// point (one rpm), and the points' thrust loads and factors (segment times [s]).
pub(super) fn problems() -> impl proptest::strategy::Strategy<Value = RandomProblem> {
    use proptest::prelude::*;
    (
        prop::collection::vec((0.8f64..2.6, 0.0f64..6000.0), 2..=3),
        1400.0f64..1700.0,
        prop::collection::vec(0.7f64..1.3, 3),
        prop::collection::vec(600.0f64..20000.0, 3),
    )
        .prop_map(|(points, rpm, loads, factors)| {
            let conditions = points.iter().map(|&(j, h)| (j, rpm, h)).collect();
            (conditions, loads, factors)
        })
}

/// The lost energy [J] of the blade that L-BFGS finds from `start`, through the one
/// problem with no settings (what the best fixed blade was before Newton's method), no
/// worse than the start.
fn lbfgs_loss(points: &[ConstrainedPoint<'_>], start: &Blade) -> Option<f64> {
    let f =
        best_fixed_twist_with(points, start, &[], Bounds::Multipliers, &Lbfgs::default()).ok()?;
    Some(f.loss.min(f.start_loss))
}

/// Newton's Hessian against central differences of the analytic gradient (the collectives
/// re-solved at every blade), column by column, at a blade between two designs.
#[test]
fn newton_hessian_matches_finite_differences_of_the_gradient() {
    let models = models(&[(1.0, 1700.0, 0.0), (2.0, 1600.0, 3000.0)]).unwrap();
    let (points, designs) = points(&models, &[1.0, 1.0], &[3600.0, 7200.0]).unwrap();
    let mut blade = designs[0].blade.clone();
    for (i, beta) in blade.beta.iter_mut().enumerate() {
        *beta = 0.5 * (designs[0].blade.beta[i] + designs[1].blade.beta[i]);
    }
    let mut shifts: Vec<f64> = points
        .iter()
        .map(|p| p.model.collective_shift(&blade, p.target).unwrap())
        .collect();
    let (loss, _) = loss_and_gradient(&points, &blade, &mut shifts).unwrap();
    let hessian = newton::low_rank(
        &newton::hessians(&points, &blade, &shifts, loss),
        None,
        0.0,
        None,
    )
    .dense()
    .unwrap();
    let largest = hessian.iter().fold(0.0f64, |m, h| m.max(h.abs()));
    let h = 1e-6;
    for i in (0..blade.beta.len()).step_by(4) {
        let (mut up, mut down) = (blade.clone(), blade.clone());
        up.beta[i] += h;
        down.beta[i] -= h;
        let (_, gu) = loss_and_gradient(&points, &up, &mut shifts.clone()).unwrap();
        let (_, gd) = loss_and_gradient(&points, &down, &mut shifts.clone()).unwrap();
        for r in 0..blade.beta.len() {
            let fd = (gu[r] - gd[r]) / (2.0 * h) / loss;
            // Central differences of the gradient: error ~h^2 times the fourth derivative
            // plus round-off of the pitch solves (1e-13 of L over h); the Hessian's own
            // curvatures are differences with error ~1e-10. 1e-5 of the largest entry
            // covers all of them and is far below a wrong term (a missing rank-two part
            // is of the order of the diagonal).
            assert!(
                (fd - hessian[(r, i)]).abs() <= 1e-5 * largest,
                "H[{r}, {i}]: FD {fd} vs {}",
                hessian[(r, i)]
            );
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]

    /// On random two- and three-point problems of the Beech blade (advance ratios, speeds,
    /// altitudes, thrust loads and segment times), the best fixed blade found by Newton's
    /// method is never worse than the L-BFGS blade that it replaced (beyond 1e-12 of the
    /// loss: the pitch solves' round-off; found 4e-15 at most), and a further Newton step
    /// from it would gain nothing beyond round-off.
    #[test]
    fn newton_is_never_worse_than_lbfgs(
        (conditions, loads, factors) in problems(),
    ) {
        // Problems that cannot be posed (a supersonic tip, a load no blade meets) are
        // replaced by others (proptest fails when too many are).
        let models = models(&conditions);
        proptest::prop_assume!(models.is_some());
        let models = models.unwrap();
        let posed = points(&models, &loads, &factors);
        proptest::prop_assume!(posed.is_some());
        let (points, designs) = posed.unwrap();
        let newton = best_fixed_twist(&points, &designs[0].blade);
        let lbfgs = lbfgs_loss(&points, &designs[0].blade);
        proptest::prop_assume!(newton.is_ok() && lbfgs.is_some());
        let (newton, lbfgs) = (newton.unwrap(), lbfgs.unwrap());
        proptest::prop_assert!(
            newton.loss <= lbfgs + 1e-12 * lbfgs.abs(),
            "Newton {} J against L-BFGS {} J", newton.loss, lbfgs
        );
        // Stationary: the decrease a further Newton step from the result promises,
        // `g H^-1 g / 2` (normalised by the loss), is below 1e-13: round-off of the loss.
        let mut shifts = newton.shifts.clone();
        let (loss, gradient) = loss_and_gradient(&points, &newton.blade, &mut shifts).unwrap();
        let h = newton::gauged(&newton::hessians(&points, &newton.blade, &shifts, loss))
            .dense()
            .unwrap();
        let g = nalgebra::DVector::from_iterator(gradient.len(), gradient.iter().map(|g| g / loss));
        let promised = h.cholesky().map_or(0.0, |c| 0.5 * g.dot(&c.solve(&g)));
        proptest::prop_assert!(promised <= 1e-13, "a further step promises {promised:.3e} of the loss");
    }
}

/// Issue 35: the best fixed blade on an engine limit that binds at a thrust-held point,
/// met by the one handler that every mechanism's bounds use (`engine_bounds`). The power
/// there is set between the start blade's and the unbounded optimum's, so that the bound
/// binds (the start is point `k`'s own optimum, the blade of least power there, so the
/// unbounded optimum needs more). The bounded blade keeps the bound and meets it; it satisfies the
/// Karush-Kuhn-Tucker condition (the loss's gradient is the bound's times `-nu`, `nu > 0`:
/// their cosine within 1e-4 of -1: measured -1.000000, where the blade pulled back inside
/// the bound along the line to the start has -0.99595); and neither that pulled-back blade
/// nor any blade of the line from the start to the unbounded optimum (a grid of 200, only
/// blades within the bound counted) beats it (measured 5.2e-6 and 1.3e-5 of the loss above
/// it).
#[test]
fn the_best_fixed_blade_on_a_binding_engine_limit() {
    let models = engine_limit_models();
    let (mut points, designs) = engine_limit_points(&models);
    let k = 2;
    let start = &designs[k].blade;
    let free = best_fixed_twist(&points, start).unwrap();
    let power = |p: &ConstrainedPoint<'_>, b: &Blade| {
        let shift = p.model.collective_shift(b, p.target).ok()?;
        let c = p.model.coefficients(&b.beta, shift);
        Some(c.cp * p.model.condition.power_scale(p.model.propeller.diameter))
    };
    let (opt, begin) = (
        power(&points[k], &free.blade).unwrap(),
        power(&points[k], start).unwrap(),
    );
    assert!(
        opt > begin * 1.0005,
        "{opt} W against the start's {begin} W"
    );
    let bound = 0.5 * (opt + begin);
    points[k].max_power = Some(bound);
    let fixed = best_fixed_twist(&points, start).unwrap();
    assert_eq!(fixed.method, Method::PowerBounds);
    assert!(fixed.termination.converged(), "{}", fixed.termination);
    let flown = power(&points[k], &fixed.blade).unwrap();
    assert!(flown <= bound * (1.0 + 1e-9), "{flown} W over {bound} W");
    assert!(
        flown >= bound * (1.0 - 1e-5),
        "{flown} W well inside {bound} W"
    );
    assert!(fixed.loss > free.loss, "the bound costs loss");
    // KKT: grad L = -nu grad P_k (at a thrust target, dP_k/dbeta = dL_k/dbeta).
    let cosine = |blade: &Blade| {
        let mut shifts: Vec<f64> = points
            .iter()
            .map(|p| p.model.collective_shift(blade, p.target).unwrap())
            .collect();
        let (_, g) = loss_and_gradient(&points, blade, &mut shifts).unwrap();
        let one = [ConstrainedPoint {
            factor: 1.0,
            ..points[k]
        }];
        let (_, gk) = loss_and_gradient(&one, blade, &mut shifts[k..=k].to_vec()).unwrap();
        let dot: f64 = g.iter().zip(&gk).map(|(a, b)| a * b).sum();
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        dot / (norm(&g) * norm(&gk))
    };
    let c = cosine(&fixed.blade);
    assert!(c <= -0.9999, "cos(grad L, grad P) = {c} on the bound");
    // The line from the start to the unbounded optimum, within the bound.
    let hub = models[0].propeller.hub_ratio;
    let line = (0..=200).filter_map(|i| {
        let t = i as f64 / 200.0;
        let beta = start
            .beta
            .iter()
            .zip(&free.blade.beta)
            .map(|(a, b)| a + t * (b - a))
            .collect();
        let blade = Blade::from_stations(start.x.clone(), beta, hub);
        (power(&points[k], &blade)? <= bound).then_some(blade)
    });
    let mut best_on_line = f64::INFINITY;
    for blade in line {
        let mut shifts: Vec<f64> = points
            .iter()
            .map(|p| p.model.collective_shift(&blade, p.target).unwrap())
            .collect();
        best_on_line = best_on_line.min(loss_and_gradient(&points, &blade, &mut shifts).unwrap().0);
    }
    assert!(
        fixed.loss <= best_on_line,
        "on the bound {} J, the line's best {best_on_line} J",
        fixed.loss
    );
    let pulled = best_fixed_twist_with(
        &points,
        start,
        &[],
        Bounds::PullBack,
        &ProjectedNewton::default(),
    )
    .unwrap();
    assert!(fixed.loss <= pulled.loss);
}
