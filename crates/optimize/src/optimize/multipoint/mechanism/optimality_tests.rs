//! The mechanisms' designs against the optimality condition of their box-constrained
//! problem (Karush-Kuhn-Tucker): at the design, the loss's gradient vanishes in the base
//! angles and in every setting inside its box, and points out of the box at a setting on its
//! bound. An independent check of where the projected Newton iteration stops (its Hessian
//! reused after small steps, its last step taken unevaluated): an iteration that stopped
//! early would leave a gradient of the order of the remaining distance times the curvature.

use super::super::best_fixed_twist;
use super::super::tests::{models, points};
use super::*;
use crate::optimize::multipoint::problem::evaluate;

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn a_mechanism_design_meets_the_optimality_condition() {
    let models = models(&[(1.0, 1700.0, 0.0), (2.0, 1600.0, 3000.0)]).unwrap();
    let (points, designs) = points(&models, &[1.0, 1.0], &[3600.0, 7200.0]).unwrap();
    let fixed = best_fixed_twist(&points, &designs[0].blade).unwrap();
    let hub = points[0].model.propeller.hub_ratio;
    let linear: Vec<f64> = points[0]
        .model
        .stations
        .iter()
        .map(|s| (1.0 - s.x) / (1.0 - hub))
        .collect();
    for mechanism in [
        Mechanism {
            actuation: Actuation::Modes(vec![linear]),
            limit: 1.0 * DEG,
        },
        Mechanism {
            actuation: Actuation::Stations,
            limit: 0.5 * DEG,
        },
    ] {
        let design = best_mechanism(&points, &fixed, &mechanism, None).unwrap();
        let layout = Layout::new(&mechanism, &fixed.blade, hub);
        let mut x = design.base.beta.clone();
        for u in &design.settings {
            x.extend_from_slice(u);
        }
        let gradient = |x: &[f64], shifts: &[f64]| {
            evaluate(&points, &layout, x, &mut shifts.to_vec(), 1.0, true, false)
                .unwrap()
                .gradient
        };
        // The scale: the gradient at the start (the best fixed blade, every setting zero),
        // which the settings' first step answers.
        let mut start = fixed.blade.beta.clone();
        start.resize(x.len(), 0.0);
        let scale = gradient(&start, &fixed.shifts)
            .iter()
            .fold(0.0f64, |m, g| m.max(g.abs()));
        let g = gradient(&x, &design.shifts);
        let at_bound = |i: usize| i >= layout.n && x[i].abs() >= mechanism.limit - AT_LIMIT;
        let mut worst = 0.0f64;
        let mut bound = 0;
        for (i, &gi) in g.iter().enumerate() {
            if at_bound(i) {
                bound += 1;
                // Moving inwards (against the sign of x) must not lower the loss.
                assert!(
                    gi * x[i].signum() <= 1e-4 * scale,
                    "setting {i} at its bound with a gradient {gi:e} into the box ({scale:e})"
                );
            } else {
                worst = worst.max(gi.abs());
            }
        }
        assert!(bound > 0, "the authority binds somewhere in this test");
        // The iteration stops after a step below 1e-6 rad, where the gradient is about the
        // curvature times that step: found 2e-8 of the start's for the mode and 2e-6 for
        // the limited twist. Stopped after two iterations, the mode's is 0.2.
        assert!(
            worst <= 1e-4 * scale,
            "{}: the largest free gradient {worst:e} against the start's {scale:e}",
            if layout.stations {
                "limited twist"
            } else {
                "linear mode"
            }
        );
    }
}
