//! The Euler-Lagrange optimiser against a brute-force optimiser over the station angles,
//! finite-difference KKT conditions, and physical limits.

use crate::common::{beech, beech_path, model, num, run_json};
use approx::assert_relative_eq;
use nalgebra::{DMatrix, DVector};
use proptrade::aero::section::Compressibility;
use proptrade::aero::strip::{ModelOptions, StripModel};
use proptrade::aero::tiploss::TipLoss;
use proptrade::optimize::{self, Objective, lock_to_multiplier};
use proptrade::propeller::Propeller;

/// A second blade, unlike the paper's: 3 blades, tapered, cambered sections
/// (Cl_minCd = 0.2, alpha_ZL = -2 deg), supercritical Korn factor.
fn cambered_blade() -> Propeller {
    let text = r#"
[propeller]
blades = 3
diameter = "2.0 m"
hub_ratio = 0.25
lift_slope = 6.0
zero_lift_angle = "-2 deg"
cl_at_min_drag = 0.2
korn_factor = 0.95
[propeller.span]
x = [0.25, 0.6, 1.0]
chord_over_radius = [0.12, 0.10, 0.06]
thickness_ratio = [0.20, 0.10, 0.06]
cd_min = [0.012, 0.008, 0.007]
"#;
    let table: toml::Table = text.parse().unwrap();
    Propeller::from_toml(&table["propeller"], "propeller", "cambered").unwrap()
}

/// Test cases: (label, model). Brute force runs at 16 stations (the KKT equivalence of
/// model.md §6 holds for any quadrature rule).
/// The Beech blade with XROTOR's parametric section (aero set 1 of data/xrotor): nonlinear
/// lift, stall bounds, Reynolds-scaled drag.
fn parametric_blade() -> Propeller {
    let text = std::fs::read_to_string(beech_path()).unwrap()
        + r#"
[propeller.polar]
kind = "parametric"
zero_lift_angle = "-2 deg"
lift_slope = 6.0
lift_slope_stall = 0.1
stall_width = 0.1
cl_max = 1.3
cl_min = -0.5
cd_min = 0.008
cl_at_min_drag = 0.4
drag_curvature = 0.02
mach_crit = 0.75
reynolds_ref = 1e6
reynolds_exponent = -0.4
"#;
    let table: toml::Table = text.parse().unwrap();
    Propeller::from_toml(&table["propeller"], "propeller", "parametric").unwrap()
}

/// The Beech blade with the bundled NACA 4412 XFOIL tables (four Reynolds numbers).
fn table_blade() -> Propeller {
    Propeller::load(&crate::common::root().join("missions/props/beech1900d-naca4412.toml")).unwrap()
}

pub(crate) fn cases(stations: usize) -> Vec<(&'static str, StripModel)> {
    let o = |tip_loss| ModelOptions {
        tip_loss,
        compressibility: Compressibility::Kaplan,
        stations,
        wake: proptrade::aero::strip::Wake::Light,
    };
    vec![
        (
            "beech takeoff",
            model(&beech(), 0.7173, 1725.0, 0.0, o(TipLoss::Goldstein)),
        ),
        (
            "beech cruise",
            model(&beech(), 2.0663, 1480.0, 4572.0, o(TipLoss::Goldstein)),
        ),
        // Tip Mach about 0.89 at 2500 rpm: Korn drag rise is active outboard.
        (
            "cambered, drag rise",
            model(&cambered_blade(), 1.5, 2500.0, 3000.0, o(TipLoss::Prandtl)),
        ),
        (
            "cambered, no tip loss",
            model(&cambered_blade(), 0.9, 1800.0, 0.0, o(TipLoss::None)),
        ),
        (
            "table, take-off",
            model(&table_blade(), 0.7173, 1725.0, 0.0, o(TipLoss::Goldstein)),
        ),
        (
            "parametric, take-off",
            model(
                &parametric_blade(),
                0.7173,
                1725.0,
                0.0,
                o(TipLoss::Goldstein),
            ),
        ),
        // Below the sections' effective critical Mach: XROTOR's compressibility drag has a
        // kink at Cl = CLDMIN (|Cl - CLDMIN|), which a Newton brute force cannot cross.
        (
            "parametric, cruise",
            model(
                &parametric_blade(),
                2.0663,
                1200.0,
                0.0,
                o(TipLoss::Goldstein),
            ),
        ),
    ]
}

/// A scalar function of the station angles.
pub(crate) type Scalar<'a> = &'a dyn Fn(&[f64]) -> f64;
/// An equality constraint: the function and its target value.
pub(crate) type Constraint<'a> = Option<(Scalar<'a>, f64)>;

/// Central-difference gradient.
fn gradient(f: &dyn Fn(&[f64]) -> f64, x: &[f64], h: f64) -> DVector<f64> {
    let mut y = x.to_vec();
    DVector::from_iterator(
        x.len(),
        (0..x.len()).map(|i| {
            y[i] = x[i] + h;
            let up = f(&y);
            y[i] = x[i] - h;
            let down = f(&y);
            y[i] = x[i];
            (up - down) / (2.0 * h)
        }),
    )
}

/// Full finite-difference Hessian from function values.
fn hessian(f: &dyn Fn(&[f64]) -> f64, x: &[f64], h: f64) -> DMatrix<f64> {
    let n = x.len();
    let mut m = DMatrix::zeros(n, n);
    let mut y = x.to_vec();
    let f0 = f(x);
    for i in 0..n {
        for j in i..n {
            let v = if i == j {
                y[i] = x[i] + h;
                let up = f(&y);
                y[i] = x[i] - h;
                let down = f(&y);
                y[i] = x[i];
                (up - 2.0 * f0 + down) / (h * h)
            } else {
                let mut g = |di: f64, dj: f64| {
                    y[i] = x[i] + di;
                    y[j] = x[j] + dj;
                    let v = f(&y);
                    y[i] = x[i];
                    y[j] = x[j];
                    v
                };
                (g(h, h) - g(h, -h) - g(-h, h) + g(-h, -h)) / (4.0 * h * h)
            };
            m[(i, j)] = v;
            m[(j, i)] = v;
        }
    }
    m
}

/// Brute force: Newton's method on the KKT equations of "maximise `objective(beta)`
/// subject to `constraint(beta) = target`" (or unconstrained), with finite-difference
/// gradients and Hessians of the analysis alone (no Euler-Lagrange structure), and a
/// backtracking line search on the KKT residual. Returns the station angles.
pub(crate) fn brute_force(
    objective: &dyn Fn(&[f64]) -> f64,
    constraint: Constraint<'_>,
    start: &[f64],
) -> Vec<f64> {
    let n = start.len();
    let mut beta = start.to_vec();
    let mut mu = 0.0;
    let residual = |beta: &[f64], mu: f64| -> (DVector<f64>, f64) {
        let mut g = gradient(objective, beta, 1e-6);
        let mut c = 0.0;
        if let Some((con, target)) = constraint {
            g -= mu * gradient(con, beta, 1e-6);
            c = con(beta) - target;
        }
        (g, c)
    };
    if let Some((con, _)) = constraint {
        let (gt, gp) = (gradient(objective, &beta, 1e-6), gradient(con, &beta, 1e-6));
        mu = gt.dot(&gp) / gp.dot(&gp);
    }
    for _it in 0..60 {
        let (g, c) = residual(&beta, mu);
        let norm = (g.norm_squared() + c * c).sqrt();
        if std::env::var("BRUTE_DEBUG").is_ok() {
            eprintln!("iter {_it}: |g| = {:.3e}, c = {c:.3e}", g.norm());
        }
        if norm < 1e-11 {
            break;
        }
        let lagrangian = |b: &[f64]| objective(b) - constraint.map_or(0.0, |(con, _)| mu * con(b));
        let h = hessian(&lagrangian, &beta, 1e-4);
        let (step, dmu) = match constraint {
            None => (h.lu().solve(&(-&g)).expect("regular Hessian"), 0.0),
            Some((con, _)) => {
                let gp = gradient(con, &beta, 1e-6);
                let mut k = DMatrix::zeros(n + 1, n + 1);
                k.view_mut((0, 0), (n, n)).copy_from(&h);
                for i in 0..n {
                    k[(i, n)] = -gp[i];
                    k[(n, i)] = gp[i];
                }
                let mut rhs = DVector::zeros(n + 1);
                rhs.rows_mut(0, n).copy_from(&(-&g));
                rhs[n] = -c;
                let s = k.lu().solve(&rhs).expect("regular KKT matrix");
                (s.rows(0, n).into_owned(), s[n])
            }
        };
        let mut alpha = 1.0;
        loop {
            let trial: Vec<f64> = beta
                .iter()
                .zip(step.iter())
                .map(|(b, s)| b + alpha * s)
                .collect();
            let (g2, c2) = residual(&trial, mu + alpha * dmu);
            if (g2.norm_squared() + c2 * c2).sqrt() < norm || alpha < 1e-3 {
                beta = trial;
                mu += alpha * dmu;
                break;
            }
            alpha *= 0.5;
        }
    }
    beta
}

/// A start independent of the optimiser: the blade with the same lift coefficient `c0`
/// at every station (from the analysis's own lift-angle relation), `c0` chosen by a
/// one-dimensional solve to meet the constraint, or by a scan for the best efficiency.
pub(crate) fn start(m: &StripModel, fix: Constraint<'_>) -> Vec<f64> {
    let uniform = |c0: f64| -> Vec<f64> {
        m.stations
            .iter()
            .map(|s| s.blade_angle_at_lift(c0))
            .collect()
    };
    let Some((con, target)) = fix else {
        let j = m.advance_ratio();
        let eta = |c0: f64| m.coefficients(&uniform(c0), 0.0).efficiency(j);
        let best = (1..=30)
            .map(|k| 0.05 * f64::from(k))
            .max_by(|a, b| eta(*a).total_cmp(&eta(*b)))
            .unwrap();
        return uniform(best);
    };
    let mut c0 = 0.5;
    for _ in 0..60 {
        let f = con(&uniform(c0)) - target;
        let df = (con(&uniform(c0 + 1e-6)) - con(&uniform(c0 - 1e-6))) / 2e-6;
        c0 -= (f / df).clamp(-0.2, 0.2);
    }
    uniform(c0)
}

#[test]
fn euler_lagrange_matches_brute_force_max_thrust() {
    for (label, m) in cases(16) {
        let ct = |b: &[f64]| m.coefficients(b, 0.0).ct;
        let cp = |b: &[f64]| m.coefficients(b, 0.0).cp;
        let free = optimize::optimize(&m, Objective::MaxEfficiency).unwrap();
        // A power well above the max-efficiency optimum, as the paper's Table 2 conditions.
        let target = 1.6 * free.coefficients.cp;
        let el = optimize::optimize(
            &m,
            Objective::MaxThrust {
                power_coefficient: target,
            },
        )
        .unwrap();
        let brute = brute_force(&ct, Some((&cp, target)), &start(&m, Some((&cp, target))));
        let (bt, bp) = (ct(&brute), cp(&brute));
        assert!(
            (bp / target - 1.0).abs() < 1e-9,
            "{label}: brute force off its constraint"
        );
        assert_relative_eq!(bt, el.coefficients.ct, max_relative = 1e-6);
        assert!(
            bt <= el.coefficients.ct * (1.0 + 1e-10),
            "{label}: brute force beat E-L: {bt} > {}",
            el.coefficients.ct
        );
    }
}

/// The brute-force optimiser's minimum power at `target` thrust on `m` against the
/// optimiser's `optimum_cp`: the same to 1e-6 (relative; the brute force's finite-difference
/// KKT solve stops at a residual of 1e-11), and never below it by more than 1e-10.
pub(crate) fn min_power_matches_brute_force(
    label: &str,
    m: &StripModel,
    target: f64,
    optimum_cp: f64,
) {
    let ct = |b: &[f64]| m.coefficients(b, 0.0).ct;
    let neg_cp = |b: &[f64]| -m.coefficients(b, 0.0).cp;
    let brute = brute_force(&neg_cp, Some((&ct, target)), &start(m, Some((&ct, target))));
    assert!(
        (ct(&brute) / target - 1.0).abs() < 1e-9,
        "{label}: off its constraint"
    );
    let bp = -neg_cp(&brute);
    assert_relative_eq!(bp, optimum_cp, max_relative = 1e-6);
    assert!(
        bp >= optimum_cp * (1.0 - 1e-10),
        "{label}: brute force beat E-L"
    );
}

#[test]
fn euler_lagrange_matches_brute_force_min_power() {
    for (label, m) in cases(16) {
        let free = optimize::optimize(&m, Objective::MaxEfficiency).unwrap();
        let target = 0.7 * free.coefficients.ct;
        let el = optimize::optimize(
            &m,
            Objective::MinPower {
                thrust_coefficient: target,
            },
        )
        .unwrap();
        min_power_matches_brute_force(label, &m, target, el.coefficients.cp);
    }
}

#[test]
fn euler_lagrange_matches_brute_force_max_efficiency() {
    for (label, m) in cases(16) {
        let j = m.advance_ratio();
        let eta = |b: &[f64]| m.coefficients(b, 0.0).efficiency(j);
        let el = optimize::optimize(&m, Objective::MaxEfficiency).unwrap();
        let brute = brute_force(&eta, None, &start(&m, None));
        let el_eta = el.coefficients.efficiency(j);
        assert_relative_eq!(eta(&brute), el_eta, max_relative = 1e-6);
        assert!(
            eta(&brute) <= el_eta * (1.0 + 1e-10),
            "{label}: brute force beat E-L"
        );
    }
}

#[test]
fn kkt_conditions_hold_by_finite_differences() {
    for (label, m) in cases(40) {
        for objective in [
            Objective::MaxEfficiency,
            Objective::Multiplier { lambda: 0.3 },
        ] {
            let d = optimize::optimize(&m, objective).unwrap();
            let lambda = d.multiplier;
            let mut beta = d.blade.beta.clone();
            for i in 0..beta.len() {
                // XROTOR's compressibility drag has a kink at Cl = CLDMIN (|Cl - CLDMIN|):
                // a station sitting on it is a nonsmooth optimum, with no equality to test.
                // A station at its stall bound is a bounded optimum: no equality either.
                let kink = m.stations[i]
                    .parametric
                    .as_ref()
                    .is_some_and(|p| (d.lift[i] - p.section.cl_at_min_drag).abs() < 1e-9);
                let at_bound = m.stations[i]
                    .lift_bounds()
                    .is_some_and(|(lo, hi)| d.lift[i] <= lo + 1e-12 || d.lift[i] >= hi - 1e-12);
                if kink || at_bound {
                    continue;
                }
                let h = 1e-6;
                let b0 = beta[i];
                beta[i] = b0 + h;
                let up = m.coefficients(&beta, 0.0);
                beta[i] = b0 - h;
                let down = m.coefficients(&beta, 0.0);
                beta[i] = b0;
                let dct = (up.ct - down.ct) / (2.0 * h);
                let dcp = (up.cp - down.cp) / (2.0 * h);
                // Central differences are good to ~1e-10 here; the bar is 1e-6 of the
                // station's own thrust sensitivity, plus 1e-10 for the nested root of a
                // nonlinear (parametric) lift, solved to 1e-14 in alpha: its noise over the
                // 1e-6 step is ~1e-8 of Cl, times the station's weight and tau.
                assert!(
                    (dct - lambda * dcp).abs() <= 1e-6 * dct.abs().max(1e-8) + 1e-10,
                    "{label} station {i}: dCT {dct} vs lambda dCP {}",
                    lambda * dcp
                );
            }
        }
    }
}

#[test]
fn inviscid_optimum_satisfies_betz() {
    // No drag, no compressibility: the pointwise equation reduces to
    // x (tan(phi) + alpha_i)/(1 - tan(phi) alpha_i) = 1/(lambda pi) exactly, i.e. the
    // far-wake helix x tan(phi0 + 2 alpha_i) is constant along the span (small angles).
    for tip_loss in [TipLoss::Goldstein, TipLoss::Prandtl, TipLoss::None] {
        let options = ModelOptions {
            tip_loss,
            compressibility: Compressibility::None,
            stations: 40,
            wake: proptrade::aero::strip::Wake::Light,
        };
        let m = model(&beech(), 1.2603, 1580.0, 2286.0, options).inviscid();
        let d = optimize::optimize(&m, Objective::Multiplier { lambda: 0.6 }).unwrap();
        let states = m.states(&d.blade.beta, 0.0);
        let target = 1.0 / (0.6 * std::f64::consts::PI);
        for s in &states {
            let t = s.helix_angle.tan();
            let exact = s.x * (t + s.induced_angle) / (1.0 - t * s.induced_angle);
            assert_relative_eq!(exact, target, max_relative = 1e-10);
            // tan(a) - a ~ a^3/3 with alpha_i < 0.15 rad: the small-angle helix to 0.5%.
            let helix = s.x * (s.helix_angle + s.induced_angle).tan();
            assert!(s.induced_angle.abs() < 0.15);
            assert_relative_eq!(helix, target, max_relative = 5e-3);
        }
    }
}

#[test]
fn thrust_and_power_fall_as_the_multiplier_rises() {
    let m = &cases(40)[0].1;
    let mut last = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for k in 0..12 {
        let lambda = 0.1 + 0.1 * f64::from(k);
        let d = optimize::optimize(m, Objective::Multiplier { lambda }).unwrap();
        let c = d.coefficients;
        assert!(
            c.ct < last.0 && c.cp < last.1,
            "lambda {lambda}: CT {} CP {}",
            c.ct,
            c.cp
        );
        // Fig. 5: the multiplier sets the pitch.
        assert!(d.blade.beta_75 < last.2);
        last = (c.ct, c.cp, d.blade.beta_75);
    }
}

#[test]
fn max_efficiency_is_the_best_member_and_below_the_actuator_disc() {
    for (label, m) in cases(40) {
        let j = m.advance_ratio();
        let free = optimize::optimize(&m, Objective::MaxEfficiency).unwrap();
        let c = free.coefficients;
        assert_relative_eq!(free.multiplier, c.ct / c.cp, max_relative = 1e-10);
        let eta = c.efficiency(j);
        for factor in [0.5, 0.8, 1.25, 2.0] {
            let con = optimize::optimize(
                &m,
                Objective::MaxThrust {
                    power_coefficient: factor * c.cp,
                },
            )
            .unwrap();
            assert!(
                con.coefficients.efficiency(j) < eta,
                "{label}: constrained beat unconstrained"
            );
            let con = optimize::optimize(
                &m,
                Objective::MinPower {
                    thrust_coefficient: factor.min(1.2) * c.ct,
                },
            )
            .unwrap();
            assert!(
                con.coefficients.efficiency(j) <= eta * (1.0 + 1e-12),
                "{label}: min-power beat unconstrained"
            );
        }
        // Ideal actuator disc: eta = 2/(1 + sqrt(1 + 8 CT/(pi J^2))).
        let ideal = 2.0 / (1.0 + (1.0 + 8.0 * c.ct / (std::f64::consts::PI * j * j)).sqrt());
        assert!(
            eta < ideal,
            "{label}: {eta} above the actuator disc {ideal}"
        );
    }
}

#[test]
fn lock_multiplier_converts_by_eq_36() {
    let m = model(&beech(), 1.95, 1600.0, 6400.0, ModelOptions::default());
    let d = optimize::optimize(&m, Objective::LockMultiplier { lambda_lock: 0.039 }).unwrap();
    // Eq. 36 by hand: 1/(1.95 + 2 pi 0.039) = 1/2.195 04 = 0.455 572.
    assert_relative_eq!(d.multiplier, 0.455_572, max_relative = 1e-5);
    assert_relative_eq!(
        lock_to_multiplier(1.95, 0.039),
        d.multiplier,
        max_relative = 1e-15
    );
}

#[test]
fn written_blade_reproduces_the_design_through_analyze() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("blade.toml");
    let beech = beech_path();
    let common = [
        "-J",
        "1.2603",
        "--rpm",
        "1580",
        "--altitude",
        "7500 ft",
        "--format",
        "json",
    ];
    let mut args = vec![
        "optimize",
        beech.to_str().unwrap(),
        "--power-coefficient",
        "0.2435",
        "--write-blade",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(&common);
    let design = run_json(&args);
    assert_eq!(design["mode"], "max-thrust");
    assert!(design["multiplier"].is_number());
    let mut args = vec!["analyze", out.to_str().unwrap()];
    args.extend_from_slice(&common);
    let analysis = run_json(&args);
    for key in ["ct", "cp"] {
        assert!(
            (num(&design, key) - num(&analysis, key)).abs() < 1e-9,
            "{key}: {design} vs {analysis}"
        );
    }
    assert!((num(&design, "cp") - 0.2435).abs() < 1e-9);
    assert!((num(&design, "beta75_deg") - num(&analysis, "beta75_deg")).abs() < 1e-9);
}

#[test]
fn tip_angle_is_the_limit_of_the_stations() {
    // model.md §6: the tip angle is the limit of the solution. The last Gauss station
    // (x = 0.9993 at 40 stations) is within 0.5 deg of it, while the strict x = 1 limit
    // with drag, tan(phi) = 1/(lambda pi), would be several degrees away.
    // The limit assumes Cl -> 0 at the tip with a smooth polar; XROTOR's parametric
    // section (kinked compressibility drag at Cl = CLDMIN) converges to it more slowly.
    for (label, m) in cases(40)
        .into_iter()
        .filter(|(l, _)| !l.starts_with("parametric"))
    {
        let d = optimize::optimize(&m, Objective::MaxEfficiency).unwrap();
        let last = *d.blade.beta.last().unwrap();
        assert!(
            (d.blade.beta_tip - last).abs() < 0.5f64.to_radians(),
            "{label}: tip {} vs last station {}",
            d.blade.beta_tip,
            last
        );
        let strict = (1.0 / (d.multiplier * std::f64::consts::PI)).atan();
        assert!(
            (strict - d.blade.beta_tip).abs() > 1f64.to_radians() || label.contains("no tip loss")
        );
    }
}

#[test]
fn inviscid_optimum_has_betz_light_loading_efficiency() {
    // Betz's optimum rotor sheds a rigid helical wake displaced at w; the E-L condition
    // x tan(phi0 + 2 alpha_i) = 1/(lambda pi) is that wake with w/V = 1/(lambda J) - 1.
    // At light loading its ideal efficiency is eta = 1 - w/(2V) + O((w/V)^2), for any
    // number of blades (Theodorsen's eta_i expanded to first order). Without drag or
    // compressibility, proptrade's optimum must follow it; the bar |1 - eta - w/2V| <
    // 0.5 (w/V)^2 is the size of the second-order term.
    for tip_loss in [TipLoss::None, TipLoss::Goldstein] {
        for j in [1.0, 2.0, 3.0] {
            let options = ModelOptions {
                tip_loss,
                compressibility: Compressibility::None,
                stations: 80,
                wake: proptrade::aero::strip::Wake::Light,
            };
            let m = model(&beech(), j, 1200.0, 0.0, options).inviscid();
            for lj in [0.95, 0.98, 0.99] {
                let d = optimize::optimize(&m, Objective::Multiplier { lambda: lj / j }).unwrap();
                let eta = d.coefficients.efficiency(j);
                let w = 1.0 / lj - 1.0;
                let err = (1.0 - eta - 0.5 * w).abs();
                assert!(
                    err < 0.5 * w * w,
                    "{tip_loss:?} J={j} lambda J={lj}: eta {eta}, Betz {}",
                    1.0 - 0.5 * w
                );
            }
        }
    }
}

/// `--max-efficiency` returns the most efficient member of the whole propulsive family,
/// also where the family has several efficiency maxima (strong drag rise near the tip,
/// very low J; issue 11 case 2). Reference: a scan of 400 members, each an independent
/// Euler-Lagrange solve at a fixed multiplier; the optimum must be at least as efficient
/// as every one of them (1e-9: the multiplier solve converges to 1e-14).
#[test]
fn max_efficiency_is_the_global_maximum_over_the_family() {
    let p = beech();
    // Tip Mach 0.95, 0.93, 0.92 (drag rise), low J, and the paper's take-off.
    for (j, rpm) in [
        (0.12, 2200.0),
        (0.2, 2100.0),
        (0.5, 2050.0),
        (0.1, 1500.0),
        (0.7173, 1725.0),
    ] {
        let m = model(&p, j, rpm, 0.0, ModelOptions::default());
        let best = match optimize::optimize(&m, Objective::MaxEfficiency) {
            Ok(best) => best,
            // Where the efficiency keeps rising towards members that no station can be
            // optimised for, there is no optimum to trust, and the optimiser says so.
            Err(optimize::OptimizeError::EfficiencyBeyondFamily { .. }) => continue,
            Err(e) => panic!("J = {j}, {rpm} rpm: {e}"),
        };
        let eta = best.coefficients.efficiency(j);
        let mut scanned = 0;
        for k in 1..=400 {
            let lambda = 1.5 / j * f64::from(k) / 400.0;
            let Ok(d) = optimize::optimize(&m, Objective::Multiplier { lambda }) else {
                continue;
            };
            let c = d.coefficients;
            if c.ct > 0.0 && c.cp > 0.0 {
                scanned += 1;
                let e = c.efficiency(j);
                assert!(
                    e <= eta + 1e-9,
                    "J = {j}, {rpm} rpm: lambda = {lambda} gives efficiency {e} above the optimum's {eta}"
                );
            }
        }
        assert!(scanned > 50, "J = {j}: only {scanned} propulsive members");
        assert!(eta > 0.0 && eta < 1.0);
    }
}

/// Cambered sections at low J (issue 11 case 3): the minimum-power blade keeps some thrust
/// however large the multiplier, so the family never reaches CT = 0; every mode must
/// still find its optimum instead of claiming that the family gives no thrust.
#[test]
fn cambered_blade_at_low_advance_ratio_optimises_in_every_mode() {
    let text = std::fs::read_to_string(beech_path())
        .unwrap()
        .replace("cl_at_min_drag = 0.0", "cl_at_min_drag = 0.55");
    let table: toml::Table = text.parse().unwrap();
    let p = Propeller::from_toml(&table["propeller"], "propeller", "camber").unwrap();
    let m = model(&p, 0.12, 1725.0, 0.0, ModelOptions::default());
    for objective in [
        Objective::MaxEfficiency,
        Objective::MaxThrust {
            power_coefficient: 0.05,
        },
        Objective::MinPower {
            thrust_coefficient: 0.05,
        },
    ] {
        let d = optimize::optimize(&m, objective).unwrap();
        let eta = d.coefficients.efficiency(0.12);
        assert!(
            d.coefficients.ct > 0.0 && eta > 0.0 && eta < 1.0,
            "{objective:?}: {eta}"
        );
    }
    // A thrust below what the family keeps at any multiplier is out of reach, and the
    // error says so with the range.
    let err = optimize::optimize(
        &m,
        Objective::MinPower {
            thrust_coefficient: 1e-6,
        },
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("not reachable") && err.contains("spans"),
        "{err}"
    );
}
