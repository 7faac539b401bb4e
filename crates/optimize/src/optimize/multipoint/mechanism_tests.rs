//! Tests of the mechanisms: their limits (no authority, unlimited twist), monotony in the
//! authority, a brute-force grid, and every setting inside its box.

use super::tests::{models, points, problems};
use super::*;
use crate::optimize::{self, Objective};

/// The two-point Beech problem of the Newton tests: a take-off held to its power, a cruise
/// to its thrust, an hour and two hours.
fn two_points(models: &[StripModel]) -> (Vec<ConstrainedPoint<'_>>, FixedTwist) {
    let (points, designs) = points(models, &[1.0, 1.0], &[3600.0, 7200.0]).unwrap();
    let fixed = best_fixed_twist(&points, &designs[0].blade).unwrap();
    (points, fixed)
}

fn beech_models() -> Vec<StripModel> {
    models(&[(1.0, 1700.0, 0.0), (2.0, 1600.0, 3000.0)]).unwrap()
}

/// `(1 - x)/(1 - x_hub)` at the stations: the linear mode (1 at the hub, 0 at the tip).
fn linear_mode(model: &StripModel) -> Vec<f64> {
    let hub = model.propeller.hub_ratio;
    model
        .stations
        .iter()
        .map(|s| (1.0 - s.x) / (1.0 - hub))
        .collect()
}

/// Each point's own optimum (the ideal variable twist): its lost energy [J].
fn ideal_loss(points: &[ConstrainedPoint<'_>]) -> f64 {
    points
        .iter()
        .map(|p| {
            let objective = match p.target {
                PitchTarget::PowerCoefficient(cp) => Objective::MaxThrust {
                    power_coefficient: cp,
                },
                PitchTarget::ThrustCoefficient(ct) => Objective::MinPower {
                    thrust_coefficient: ct,
                },
                PitchTarget::BladeAngle75(_) => unreachable!("the tests hold CT or CP"),
            };
            let d = optimize::optimize(p.model, objective).unwrap();
            let m = p.model;
            p.factor
                * m.condition.power_scale(m.propeller.diameter)
                * d.coefficients.lost_power(m.advance_ratio())
        })
        .sum()
}

/// A brute-force scan of one point: the least lost energy [J] over `count + 1` settings
/// evenly spread in `+-limit`, each flown through the public analysis (the model with the
/// drag `drag(u)` at its stations, the blade `blade(u)` re-pitched by `collective_shift`).
fn scan(
    p: &ConstrainedPoint<'_>,
    limit: f64,
    count: usize,
    blade: &dyn Fn(f64) -> Blade,
    drag: &dyn Fn(f64) -> Vec<f64>,
) -> f64 {
    (0..=count)
        .filter_map(|i| {
            let u = -limit + i as f64 * (2.0 * limit / count as f64);
            let model = p.model.with_extra_drag(&drag(u));
            let blade = blade(u);
            let shift = model.collective_shift(&blade, p.target).ok()?;
            let c = model.coefficients(&blade.beta, shift);
            Some(
                p.factor
                    * model.condition.power_scale(model.propeller.diameter)
                    * c.lost_power(model.advance_ratio()),
            )
        })
        .fold(f64::INFINITY, f64::min)
}

/// The blade `base + u shape`.
fn moved(base: &Blade, shape: &[f64], u: f64, hub: f64) -> Blade {
    let beta = base
        .beta
        .iter()
        .zip(shape)
        .map(|(b, s)| b + u * s)
        .collect();
    Blade::from_stations(base.x.clone(), beta, hub)
}

const DEG: f64 = std::f64::consts::PI / 180.0;

/// No authority is the best fixed twist itself, to the last digit.
#[test]
fn no_authority_is_the_best_fixed_twist() {
    let models = beech_models();
    let (points, fixed) = two_points(&models);
    for actuation in [
        Actuation::Modes(vec![linear_mode(&models[0])]),
        Actuation::Stations,
    ] {
        let m = Mechanism {
            actuation,
            limit: 0.0,
        };
        let d = best_mechanism(&points, &fixed, &m, None).unwrap();
        assert_eq!(d.loss, fixed.loss);
        assert!(d.blades.iter().all(|b| b.beta == fixed.blade.beta));
    }
}

/// A point that only bounds the power (factor 0, no curvature) beside two that count:
/// every mechanism still finds its design (the zero term is left out of the Newton
/// matrix, and no gauge of zero is taken), the same as without that point, since the
/// bound is not reached.
#[test]
fn a_point_of_factor_zero_changes_no_design() {
    let models = beech_models();
    let (points, fixed) = two_points(&models);
    let mut with_zero = points.clone();
    with_zero.push(ConstrainedPoint {
        factor: 0.0,
        ..points[1]
    });
    let mut fixed_zero = fixed.clone();
    fixed_zero.shifts.push(fixed.shifts[1]);
    for actuation in [
        Actuation::Modes(vec![linear_mode(&models[0])]),
        Actuation::Stations,
    ] {
        let m = Mechanism {
            actuation,
            limit: 1.0 * DEG,
        };
        let d = best_mechanism(&points, &fixed, &m, None).unwrap();
        let z = best_mechanism(&with_zero, &fixed_zero, &m, None).unwrap();
        // The same problem, solved with one more (empty) term: the losses agree to the
        // iteration's tolerance (1e-12 of the loss; seen: to round-off).
        assert!(z.loss < fixed.loss && (z.loss - d.loss).abs() <= 1e-12 * d.loss.abs());
    }
}

/// An unlimited twist is the ideal variable twist: each point's own optimum (the
/// single-condition optimiser, an independent route). Its saving over the best fixed twist
/// is reproduced to 0.1% of it (the bound; seen: within 1e-6 of it).
#[test]
fn unlimited_twist_is_the_ideal_variable_twist() {
    let models = beech_models();
    let (points, fixed) = two_points(&models);
    let ideal = ideal_loss(&points);
    let m = Mechanism {
        actuation: Actuation::Stations,
        limit: f64::INFINITY,
    };
    let d = best_mechanism(&points, &fixed, &m, None).unwrap();
    let (ideal_saving, saving) = (fixed.loss - ideal, fixed.loss - d.loss);
    assert!(ideal_saving > 0.0);
    assert!(
        (saving - ideal_saving).abs() <= 1e-3 * ideal_saving,
        "saving {saving} J against the ideal's {ideal_saving} J"
    );
}

/// The saving rises with the authority (each design started from the smaller one's), and
/// every setting stays inside its box.
#[test]
fn saving_rises_with_authority() {
    let models = beech_models();
    let (points, fixed) = two_points(&models);
    for actuation in [
        Actuation::Modes(vec![linear_mode(&models[0])]),
        Actuation::Stations,
    ] {
        let mut last: Option<MechanismDesign> = None;
        for limit in [0.5, 1.0, 2.0, 4.0, 8.0] {
            let m = Mechanism {
                actuation: actuation.clone(),
                limit: limit * DEG,
            };
            let d = best_mechanism(&points, &fixed, &m, last.as_ref()).unwrap();
            assert!(d.settings.iter().flatten().all(|u| u.abs() <= limit * DEG));
            let previous = last.as_ref().map_or(fixed.loss, |l| l.loss);
            assert!(
                d.loss <= previous,
                "{limit} deg: {} J after {previous} J",
                d.loss
            );
            last = Some(d);
        }
    }
}

/// A brute-force check through the public analysis: with the mechanism's base twist, a
/// grid over the two points' linear-mode amplitudes (each blade re-pitched to its point's
/// constraint by `collective_shift`) never beats the optimiser's amplitudes. With the base
/// held the loss is a sum of one function of each amplitude, so the grid is a scan per
/// point; 161 amplitudes in +-2 deg (0.025 deg apart): the grid's best is above the true
/// optimum, so the optimiser's loss must be below it to round-off (1e-12 of the loss).
#[test]
fn brute_force_grid_does_not_beat_a_linear_mode() {
    let models = beech_models();
    let (points, fixed) = two_points(&models);
    let mode = linear_mode(&models[0]);
    let limit = 2.0 * DEG;
    let m = Mechanism {
        actuation: Actuation::Modes(vec![mode.clone()]),
        limit,
    };
    let d = best_mechanism(&points, &fixed, &m, None).unwrap();
    assert!(d.loss < fixed.loss);
    let hub = models[0].propeller.hub_ratio;
    let n = mode.len();
    let grid: f64 = points
        .iter()
        .map(|p| {
            scan(p, limit, 160, &|a| moved(&d.base, &mode, a, hub), &|_| {
                vec![0.0; n]
            })
        })
        .sum();
    assert!(
        d.loss <= grid * (1.0 + 1e-12),
        "optimiser {} J, grid {grid} J",
        d.loss
    );
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(16))]

    /// On random two- and three-point Beech problems and authorities, a linear mode's
    /// design is not beaten by a brute-force scan of each point's amplitude with its base
    /// twist (81 amplitudes in the box, each blade re-pitched through the public analysis:
    /// with the base held the loss is a sum over the points, so the scan per point is the
    /// grid; the grid's best is above the true optimum, so the design must be below it to
    /// round-off), nor by the best fixed twist. (That every setting stays in its box is
    /// the solvers' projection, asserted in `best_mechanism_within` in debug builds.)
    #[test]
    fn a_linear_mode_beats_a_brute_force_scan_of_random_problems(
        (conditions, loads, factors) in problems(),
        limit_deg in 0.1f64..10.0,
    ) {
        let models = models(&conditions);
        proptest::prop_assume!(models.is_some());
        let models = models.unwrap();
        let posed = points(&models, &loads, &factors);
        proptest::prop_assume!(posed.is_some());
        let (points, designs) = posed.unwrap();
        let fixed = best_fixed_twist(&points, &designs[0].blade);
        proptest::prop_assume!(fixed.is_ok());
        let fixed = fixed.unwrap();
        let mode = linear_mode(&models[0]);
        let m = Mechanism { actuation: Actuation::Modes(vec![mode.clone()]), limit: limit_deg * DEG };
        let d = best_mechanism(&points, &fixed, &m, None).unwrap();
        let hub = models[0].propeller.hub_ratio;
        let n = mode.len();
        let grid: f64 = points
            .iter()
            .map(|p| scan(p, m.limit, 80, &|a| moved(&d.base, &mode, a, hub), &|_| vec![0.0; n]))
            .sum();
        proptest::prop_assert!(d.loss <= grid * (1.0 + 1e-12), "design {} J, grid {} J", d.loss, grid);
        proptest::prop_assert!(d.loss <= fixed.loss * (1.0 + 1e-12), "{} J against {} J", d.loss, fixed.loss);
    }
}

/// A flap on the outer blade: `(shape, drag)` at the stations for a flap of effectiveness
/// `tau` over `x >= 0.5`, drag coefficient `k`.
fn flap(models: &[StripModel], tau: f64, k: f64) -> (Vec<f64>, Vec<f64>) {
    let on = |x: f64| if x >= 0.5 { 1.0 } else { 0.0 };
    let stations = &models[0].stations;
    (
        stations.iter().map(|s| tau * on(s.x)).collect(),
        stations.iter().map(|s| k * on(s.x)).collect(),
    )
}

/// A flap without drag is a twist mode of its shape: the same loss, and the difference of
/// the two points' deflections the modes' amplitudes' over the effectiveness (only the
/// difference is fixed: the base absorbs a common part), to the optimisers' round-off.
#[test]
fn a_flap_without_drag_is_a_twist_mode() {
    let models = beech_models();
    let (points, fixed) = two_points(&models);
    let tau = 0.5;
    let (shape, drag) = flap(&models, tau, 0.0);
    let limit = 4.0 * DEG;
    let f = best_mechanism(
        &points,
        &fixed,
        &Mechanism {
            actuation: Actuation::Flap {
                shape: shape.clone(),
                drag,
            },
            limit,
        },
        None,
    )
    .unwrap();
    let unit: Vec<f64> = shape.iter().map(|s| s / tau).collect();
    let m = best_mechanism(
        &points,
        &fixed,
        &Mechanism {
            actuation: Actuation::Modes(vec![unit]),
            limit: tau * limit,
        },
        None,
    )
    .unwrap();
    assert!(f.loss < fixed.loss);
    assert!(
        (f.loss - m.loss).abs() <= 1e-10 * m.loss,
        "{} against {}",
        f.loss,
        m.loss
    );
    let (df, dm) = (
        f.settings[0][0] - f.settings[1][0],
        m.settings[0][0] - m.settings[1][0],
    );
    assert!((df * tau - dm).abs() < 1e-7, "{df} against {dm}");
}

/// A brute-force check of a flap with drag through the public analysis: with the
/// optimiser's base, a scan of each point's deflection (the flap's drag set on the
/// model's stations, the blade re-pitched by `collective_shift`) never beats it (the
/// scan's best is above the true optimum; 1e-12 of the loss for round-off).
#[test]
fn brute_force_scan_does_not_beat_a_flap() {
    let models = beech_models();
    let (points, fixed) = two_points(&models);
    let (tau, k) = (0.5, 2.0);
    let (shape, drag) = flap(&models, tau, k);
    let limit = 6.0 * DEG;
    let d = best_mechanism(
        &points,
        &fixed,
        &Mechanism {
            actuation: Actuation::Flap {
                shape: shape.clone(),
                drag: drag.clone(),
            },
            limit,
        },
        None,
    )
    .unwrap();
    assert!(d.loss < fixed.loss);
    let hub = models[0].propeller.hub_ratio;
    let grid: f64 = points
        .iter()
        .map(|p| {
            scan(p, limit, 240, &|u| moved(&d.base, &shape, u, hub), &|u| {
                drag.iter().map(|c| c * u * u).collect()
            })
        })
        .sum();
    assert!(
        d.loss <= grid * (1.0 + 1e-12),
        "optimiser {} J, scan {grid} J",
        d.loss
    );
}

/// Issue 35: a mechanism optimised with an engine limit that binds at a thrust-held point.
/// The unbounded design of a linear mode is found first; where it needs more power than
/// the best fixed blade at a thrust-held point, the engine's power there is set between the
/// two, so that the bound binds. The bounded design keeps the bound; and with its base held,
/// a grid of 321 amplitudes per point (0.0125 deg apart; each blade re-pitched through the
/// public analysis, only amplitudes within the engine's power counted) never beats it by
/// more than the grid's resolution (the largest change of a point's loss between two
/// neighbouring amplitudes next to the grid's best, summed over the points). Measured: the
/// grid's best lies 1e-12 above the optimiser's loss, where the design pulled back along the
/// line to the best fixed blade (before issue 35) was 0.34% above it, 170 resolutions.
#[test]
fn brute_force_grid_near_a_binding_engine_limit() {
    let models = super::tests::engine_limit_models();
    let (mut points, designs) = super::tests::engine_limit_points(&models);
    let fixed = best_fixed_twist(&points, &designs[0].blade).unwrap();
    let mode = linear_mode(&models[0]);
    let limit = 2.0 * DEG;
    let m = Mechanism {
        actuation: Actuation::Modes(vec![mode.clone()]),
        limit,
    };
    let free = best_mechanism(&points, &fixed, &m, None).unwrap();
    let power = |p: &ConstrainedPoint<'_>, b: &Blade, shift: f64| {
        let c = p.model.coefficients(&b.beta, shift);
        c.cp * p.model.condition.power_scale(p.model.propeller.diameter)
    };
    let (k, bound) = (1..points.len())
        .filter_map(|k| {
            let mech = power(&points[k], &free.blades[k], free.shifts[k]);
            let fix = power(&points[k], &fixed.blade, fixed.shifts[k]);
            (mech > fix).then_some((k, 0.5 * (mech + fix)))
        })
        .next()
        .expect("the unbounded mechanism needs more power than the fixed blade at a thrust point");
    points[k].max_power = Some(bound);
    let d = best_mechanism(&points, &fixed, &m, None).unwrap();
    let flown = power(&points[k], &d.blades[k], d.shifts[k]);
    // On the bound: kept, and met (a design pulled back inside it would sit below).
    assert!(
        flown <= bound * (1.0 + 1e-9),
        "{flown} W over the engine's {bound} W"
    );
    assert!(
        flown >= bound * (1.0 - 1e-5),
        "{flown} W well inside {bound} W"
    );
    assert!(d.loss > free.loss, "the bound costs loss");
    let hub = models[0].propeller.hub_ratio;
    let count = 320;
    let mut grid = 0.0;
    let mut resolution = 0.0;
    for p in &points {
        let losses: Vec<Option<f64>> = (0..=count)
            .map(|i| {
                let u = -limit + i as f64 * (2.0 * limit / count as f64);
                let blade = moved(&d.base, &mode, u, hub);
                let shift = p.model.collective_shift(&blade, p.target).ok()?;
                if p.power_bound()
                    .is_some_and(|max| power(p, &blade, shift) > max)
                {
                    return None;
                }
                let c = p.model.coefficients(&blade.beta, shift);
                Some(
                    p.factor
                        * p.model.condition.power_scale(p.model.propeller.diameter)
                        * c.lost_power(p.model.advance_ratio()),
                )
            })
            .collect();
        let (best, at) = losses
            .iter()
            .enumerate()
            .filter_map(|(i, l)| l.map(|l| (l, i)))
            .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a });
        let step = [at.wrapping_sub(1), at + 1]
            .iter()
            .filter_map(|&j| losses.get(j).copied().flatten())
            .map(|l| (l - best).abs())
            .fold(0.0, f64::max);
        grid += best;
        resolution += step;
    }
    assert!(
        d.loss <= grid + resolution,
        "optimiser {} J, grid {grid} J (resolution {resolution} J)",
        d.loss
    );
}
