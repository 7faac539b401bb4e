//! Property-based tests (proptest) over random propellers, conditions, missions and
//! command lines: every result physical or refused. `cargo test` runs a few hundred
//! cases; `cargo test --test it soak -- --ignored` runs a larger sample.

use crate::common::{root, run};
use proptest::prelude::*;
use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
use proptrade::mission::{file, study};
use proptrade::optimize::{self, Objective};
use proptrade::propeller::Propeller;

/// The cases that reached a property's checks, per property, on this thread: a property
/// that passes because the engine refused every case is a defect (`properties_reach_their_cases`).
#[derive(Debug, Default, Clone, Copy)]
struct Reached {
    analysed: usize,
    optimised: usize,
    studied: usize,
}

thread_local! {
    static REACHED: std::cell::Cell<Reached> = const {
        std::cell::Cell::new(Reached { analysed: 0, optimised: 0, studied: 0 })
    };
}

/// Counts one case that reached a property's checks.
fn reached(which: fn(&mut Reached) -> &mut usize) {
    REACHED.with(|r| {
        let mut v = r.get();
        *which(&mut v) += 1;
        r.set(v);
    });
}

/// A propeller file's text from drawn parameters (within the ranges the reader accepts).
#[allow(clippy::too_many_arguments)]
fn propeller_text(
    blades: u32,
    diameter: f64,
    hub: f64,
    chord: (f64, f64),
    thickness: (f64, f64),
    cd_min: f64,
    cl_md: f64,
    beta: (f64, f64),
) -> String {
    format!(
        r#"
[propeller]
blades = {blades}
diameter = "{diameter} m"
hub_ratio = {hub}
cl_at_min_drag = {cl_md}
[propeller.span]
x = [{hub}, 1.0]
chord_over_radius = [{}, {}]
thickness_ratio = [{}, {}]
cd_min = {cd_min}
beta = ["{} deg", "{} deg"]
"#,
        chord.0, chord.1, thickness.0, thickness.1, beta.0, beta.1
    )
}

fn propeller() -> impl Strategy<Value = Propeller> {
    (
        2u32..7,
        1.5f64..4.0,
        0.1f64..0.35,
        (0.05f64..0.2, 0.03f64..0.12),
        (0.12f64..0.4, 0.04f64..0.1),
        0.005f64..0.02,
        0.0f64..0.4,
        (40.0f64..75.0, 5.0f64..40.0),
    )
        .prop_map(|(b, d, hub, c, t, cd, cl, beta)| {
            let text = propeller_text(b, d, hub, c, t, cd, cl, beta);
            let table: toml::Table = text.parse().unwrap();
            Propeller::from_toml(&table["propeller"], "propeller", "random").unwrap()
        })
}

/// A propeller with a drawn parametric (XROTOR) section.
fn parametric_propeller() -> impl Strategy<Value = Propeller> {
    (
        propeller(),
        (-4.0f64..0.0, 5.0f64..7.0, 0.05f64..0.5, 0.05f64..0.3),
        (0.9f64..1.6, -0.8f64..-0.2, 0.005f64..0.015, 0.1f64..0.6),
        (0.0f64..0.05, 0.6f64..0.85, -0.5f64..0.0),
    )
        .prop_map(|(p, (a0, a, a_s, w), (clmax, clmin, cdmin, clmd), (k, mcrit, rexp))| {
            let text = format!(
                "{}[propeller.polar]\nkind = \"parametric\"\nzero_lift_angle = \"{a0} deg\"\nlift_slope = {a}\nlift_slope_stall = {a_s}\nstall_width = {w}\ncl_max = {clmax}\ncl_min = {clmin}\ncd_min = {cdmin}\ncl_at_min_drag = {clmd}\ndrag_curvature = {k}\nmach_crit = {mcrit}\nreynolds_ref = 1e6\nreynolds_exponent = {rexp}\n",
                p.to_toml()
            );
            let table: toml::Table = text.parse().unwrap();
            Propeller::from_toml(&table["propeller"], "propeller", "random parametric").unwrap()
        })
}

/// A model at a drawn condition, or `None` where the condition is refused (a supersonic
/// tip is a typed error, not a number).
fn model_at(p: &Propeller, j: f64, rpm: f64, altitude: f64) -> Option<StripModel> {
    let options = ModelOptions {
        stations: 24,
        ..ModelOptions::default()
    };
    StripModel::new(p, &Condition::new(j, rpm, altitude).ok()?, &options).ok()
}

fn check_analysis(p: &Propeller, j: f64, rpm: f64, altitude: f64) -> Result<(), TestCaseError> {
    let Some(m) = model_at(p, j, rpm, altitude) else {
        return Ok(());
    };
    let blade = m.table_blade().unwrap();
    let c = m.coefficients(&blade.beta, 0.0);
    reached(|r| &mut r.analysed);
    prop_assert!(c.ct.is_finite() && c.cp.is_finite());
    if let Some(eta) = c.propulsive_efficiency(j) {
        prop_assert!(eta > 0.0 && eta < 1.0, "propulsive efficiency {}", eta);
    }
    Ok(())
}

/// The maximum-efficiency optimum is at least as efficient as any re-pitch of itself (the
/// optimum is the best over all twists and pitches at the condition), and physical.
fn check_optimum(p: &Propeller, j: f64, rpm: f64, altitude: f64) -> Result<(), TestCaseError> {
    let Some(m) = model_at(p, j, rpm, altitude) else {
        return Ok(());
    };
    let Ok(d) = optimize::optimize(&m, Objective::MaxEfficiency) else {
        return Ok(());
    };
    reached(|r| &mut r.optimised);
    let eta = d.coefficients.efficiency(j);
    prop_assert!(eta > 0.0 && eta < 1.0, "optimum efficiency {}", eta);
    for (st, (&cl, &beta)) in m.stations.iter().zip(d.lift.iter().zip(&d.blade.beta)) {
        let phi = st.advance_angle + st.induced_angle_per_lift * cl;
        prop_assert!(
            phi.abs() < std::f64::consts::FRAC_PI_2,
            "x = {}: phi {}",
            st.x,
            phi
        );
        prop_assert!(beta.is_finite());
    }
    for shift_deg in [-5.0f64, -2.0, -0.5, 0.5, 2.0, 5.0] {
        let c = m.coefficients(&d.blade.beta, shift_deg.to_radians());
        if let Some(e) = c.propulsive_efficiency(j) {
            // 1e-9: the multiplier solve converges to 1e-14 in lambda.
            prop_assert!(
                e <= eta + 1e-9,
                "re-pitch {} deg: {} > {}",
                shift_deg,
                e,
                eta
            );
        }
    }
    Ok(())
}

/// Every objective either succeeds with finite numbers or returns a typed error, and a
/// re-pitch to a power is propulsive.
fn check_objectives(
    p: &Propeller,
    (j, rpm, altitude): (f64, f64, f64),
    (lambda, cp, ct, repitch_cp): (f64, f64, f64, f64),
) -> Result<(), TestCaseError> {
    let Some(m) = model_at(p, j, rpm, altitude) else {
        return Ok(());
    };
    for objective in [
        Objective::MaxEfficiency,
        Objective::Multiplier { lambda },
        Objective::MaxThrust {
            power_coefficient: cp,
        },
        Objective::MinPower {
            thrust_coefficient: ct,
        },
    ] {
        if let Ok(d) = optimize::optimize(&m, objective) {
            let b = &d.blade;
            let c = d.coefficients;
            prop_assert!(
                c.ct > 0.0 && c.cp > 0.0 && d.multiplier.is_finite(),
                "{:?}",
                objective
            );
            prop_assert!(
                b.beta
                    .iter()
                    .chain([&b.beta_hub, &b.beta_75, &b.beta_tip])
                    .all(|v| v.is_finite()),
                "{:?}: non-finite blade",
                objective
            );
        }
    }
    let blade = m.table_blade().unwrap();
    let target = proptrade::aero::strip::PitchTarget::PowerCoefficient(repitch_cp);
    if let Ok(shift) = m.collective_shift(&blade, target) {
        let c = m.coefficients(&blade.beta, shift);
        prop_assert!(shift.is_finite() && c.ct > 0.0 && c.cp.is_finite());
    }
    Ok(())
}

/// Results converge with the stations: the efficiency optimum at 40 and at 160 stations
/// agree to 2e-3 (the quadrature error of the sqrt(1 - x) tip falls as N^-1.5; its constant
/// grows with the tip's share of the loading: a random two-bladed blade at J = 2.62, 6.8 km,
/// efficiency 0.60, differs by 1.2e-3; it is kept in the regressions).
fn check_convergence(p: &Propeller, j: f64, rpm: f64, altitude: f64) -> Result<(), TestCaseError> {
    let at = |n: usize| -> Option<f64> {
        let options = ModelOptions {
            stations: n,
            ..ModelOptions::default()
        };
        let m = StripModel::new(p, &Condition::new(j, rpm, altitude).ok()?, &options).ok()?;
        let d = optimize::optimize(&m, Objective::MaxEfficiency).ok()?;
        Some(d.coefficients.efficiency(j))
    };
    if let (Some(coarse), Some(fine)) = (at(40), at(160)) {
        prop_assert!(
            (coarse - fine).abs() <= 2e-3 * fine,
            "efficiency {} at 40 stations, {} at 160",
            coarse,
            fine
        );
    }
    Ok(())
}

/// A mission study either runs with finite numbers or is refused; it never panics. Its
/// mechanisms (the bundled file's three, every one at the authority `limit_deg`) keep
/// every setting inside that limit in every output, are never worse than the best fixed
/// blade and keep a fraction of the ideal saving between 0 and 1 (to round-off, 1e-9).
fn check_mission(
    weight_lb: f64,
    dash_kt: f64,
    dash_hp: f64,
    loiter_h: f64,
    altitude_ft: f64,
    limit_deg: f64,
) -> Result<(), TestCaseError> {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml"))
        .unwrap()
        .replace("\"7394 lb\"", &format!("\"{weight_lb} lb\""))
        .replace("\"300 kt\"", &format!("\"{dash_kt} kt\""))
        .replace("\"850 hp\"", &format!("\"{dash_hp} hp\""))
        .replace("\"3 h\"", &format!("\"{loiter_h} h\""))
        .replace(
            "altitude = \"0 ft\"",
            &format!("altitude = \"{altitude_ft} ft\""),
        )
        .replace("limit = \"2 deg\"", &format!("limit = \"{limit_deg} deg\""))
        .replace("limit = \"1 deg\"", &format!("limit = \"{limit_deg} deg\""))
        .replace(
            "limit = \"10 deg\"",
            &format!("limit = \"{limit_deg} deg\""),
        );
    let table: toml::Table = text.parse().unwrap();
    let Ok(mission) = file::from_table(&table, &root().join("missions"), "m") else {
        return Ok(());
    };
    prop_assert_eq!(mission.mechanisms.len(), 3);
    let Ok(s) = study::run(&mission) else {
        return Ok(());
    };
    reached(|r| &mut r.studied);
    for r in s.mechanisms.iter().flatten().flatten() {
        let limit = r.limit.unwrap_or(f64::INFINITY);
        for seg in &r.segments {
            prop_assert!(
                seg.settings.iter().all(|u| u.abs() <= limit),
                "{}: {:?}",
                r.name,
                seg.settings
            );
            prop_assert!(seg.power.is_finite() && seg.thrust.is_finite());
        }
        prop_assert!(
            r.lost_energy.is_finite() && r.saving_percent >= -1e-9,
            "{}: {}",
            r.name,
            r.saving_percent
        );
        if let Some(f) = r.fraction_of_ideal {
            prop_assert!((-1e-9..=1.0 + 1e-9).contains(&f), "{}: {f}", r.name);
        }
    }
    for d in &s.designs {
        let eta = d.design.coefficients.efficiency(d.model.advance_ratio());
        prop_assert!(eta > 0.0 && eta < 1.0, "{}: {}", d.segment.name, eta);
    }
    for p in &s.cross {
        if let Ok(v) = &p.result {
            prop_assert!(v.efficiency > 0.0 && v.efficiency < 1.0);
            prop_assert!(v.power.is_finite() && v.thrust > 0.0);
        }
    }
    if let Ok(v) = &s.verdict {
        prop_assert!(v.saving_percent.is_finite());
        prop_assert!(s.payoff.as_ref().is_none_or(|p| p.saving.is_finite()));
        prop_assert!(v.best_fixed_loss.is_finite() && v.variable_twist_loss.is_finite());
    }
    if let Some((cd0, _)) = &s.cd0 {
        prop_assert!(*cd0 > 0.0);
    }
    Ok(())
}

/// A mission in fuel either runs or is refused; when it runs, every flight burns a positive
/// amount of fuel per timed segment, the mass falls by exactly that, and nothing is NaN;
/// the dash speed drawn crosses the engine's limit (near 320 kt at the file's weight).
fn check_fuel_mission(
    weight_lb: f64,
    sfc: f64,
    loiter_h: f64,
    distance_nmi: f64,
    dash_kt: f64,
) -> Result<(), TestCaseError> {
    let text = std::fs::read_to_string(root().join("missions/tbm850-isr-patrol.toml"))
        .unwrap()
        .replace("\"290 kt\"", &format!("\"{dash_kt} kt\""))
        .replace("\"7394 lb\"", &format!("\"{weight_lb} lb\""))
        .replace("\"0.62 lb/hp/h\"", &format!("\"{sfc} lb/hp/h\""))
        .replace(
            "duration = \"3 h\"",
            &format!("duration = \"{loiter_h} h\""),
        )
        .replace("\"200 nmi\"", &format!("\"{distance_nmi} nmi\""));
    let table: toml::Table = text.parse().unwrap();
    let Ok(mission) = file::from_table(&table, &root().join("missions"), "m") else {
        return Ok(());
    };
    let Ok(s) = study::run(&mission) else {
        return Ok(());
    };
    let fuel = s.fuel.as_ref().expect("the ISR mission burns fuel");
    for flight in std::iter::once(&fuel.variable)
        .chain(&fuel.designed)
        .chain(&fuel.best_fixed)
    {
        for seg in flight.segments.iter().flatten() {
            prop_assert!(seg.fuel.is_finite() && seg.fuel >= 0.0, "{seg:?}");
            prop_assert!(seg.fuel > 0.0 || seg.steps == 0);
            let (a, b) = (seg.start_mass.unwrap(), seg.end_mass.unwrap());
            prop_assert!((a - b - seg.fuel).abs() <= 1e-9 * a, "{seg:?}");
            prop_assert!(seg.shaft_energy.is_finite() && seg.lost_energy.is_finite());
        }
    }
    // Issue 18: `feasible` agrees between the energy table and the cross-evaluation, an
    // infeasible blade has no energy or fuel (never 0), and the verdict's best fixed blade
    // flies every step within the engine's power and burns no less than variable twist.
    let rows = proptrade::report::mission::rows::Rows::of(&s);
    for e in &rows.energy {
        let cross_ok = rows
            .cross
            .iter()
            .filter(|c| c.blade == e.blade)
            .all(|c| c.feasible);
        // The file's own blade is flown beside the cross-evaluation, not in it.
        if e.blade != "variable twist" && e.blade != "given" {
            prop_assert_eq!(e.feasible, cross_ok, "{}", e.blade);
        }
        if !e.feasible {
            prop_assert!(e.shaft_energy_j.is_none() && e.lost_energy_j.is_none());
            prop_assert!(e.fuel_kg.flatten().is_none());
        }
    }
    if let Some(best) = &fuel.best_fixed {
        prop_assert!(
            s.verdict.is_ok() && best.feasible(),
            "{:?}",
            best.first_failure()
        );
        for seg in best.segments.iter().flatten() {
            for step in &seg.step_table {
                if let Some(available) = step.available_power {
                    prop_assert!(step.power <= available * (1.0 + 1e-9), "{step:?}");
                }
            }
        }
        let (fixed, variable) = (best.fuel().unwrap(), fuel.variable.fuel().unwrap());
        prop_assert!(fixed >= variable * (1.0 - 1e-6), "{fixed} < {variable}");
    }
    if let Some(p) = &s.payoff {
        prop_assert!(p.saving.is_finite() && p.saving_percent.is_finite());
        if let Ok(b) = &p.break_even {
            prop_assert!(b.mass > 0.0 && b.cost_per_kg > 0.0 && b.mass.is_finite());
        }
    }
    Ok(())
}

/// The binary on drawn command lines exits 0 or 2, never panics, never prints NaN.
fn check_command_line(j: f64, rpm: f64, pitch: f64, altitude: f64) -> Result<(), TestCaseError> {
    let prop = root().join("missions/props/beech1900d.toml");
    let (j, rpm, pitch, alt) = (
        format!("{j}"),
        format!("{rpm}"),
        format!("{pitch} deg"),
        format!("{altitude} m"),
    );
    let args = [
        "analyze",
        prop.to_str().unwrap(),
        "-J",
        &j,
        "--rpm",
        &rpm,
        "--pitch",
        &pitch,
        "--altitude",
        &alt,
        "--format",
        "json",
    ];
    let o = run(&args);
    let code = o.status.code();
    prop_assert!(code == Some(0) || code == Some(2), "{:?}: {:?}", args, code);
    let stderr = String::from_utf8_lossy(&o.stderr);
    prop_assert!(!stderr.contains("panicked"), "{}", stderr);
    let stdout = String::from_utf8_lossy(&o.stdout);
    prop_assert!(
        !stdout.contains("NaN") && !stdout.contains("inf"),
        "{}",
        stdout
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn analysis_is_finite_and_efficiency_physical(
        p in propeller(), j in 0.05f64..4.0, rpm in 500.0f64..3000.0, alt in -1000.0f64..15000.0
    ) {
        check_analysis(&p, j, rpm, alt)?;
    }

    #[test]
    fn parametric_sections_are_physical_or_refused(
        p in parametric_propeller(), j in 0.2f64..3.0, rpm in 800.0f64..2400.0,
        alt in 0.0f64..9000.0
    ) {
        check_analysis(&p, j, rpm, alt)?;
        check_objectives(&p, (j, rpm, alt), (0.5, 0.1, 0.05, 0.1))?;
    }

    #[test]
    fn every_objective_is_finite_or_refused(
        p in propeller(), j in 0.3f64..3.5, rpm in 800.0f64..2600.0, alt in 0.0f64..9000.0,
        lambda in 0.05f64..1.5, cp in 0.02f64..0.6, ct in 0.01f64..0.2, rcp in 0.02f64..0.5
    ) {
        check_objectives(&p, (j, rpm, alt), (lambda, cp, ct, rcp))?;
    }

    #[test]
    fn results_converge_with_stations(
        p in propeller(), j in 0.2f64..3.0, rpm in 800.0f64..2200.0, alt in 0.0f64..9000.0
    ) {
        check_convergence(&p, j, rpm, alt)?;
    }

    #[test]
    fn optimum_beats_its_own_re_pitches(
        p in propeller(), j in 0.1f64..3.5, rpm in 800.0f64..2600.0, alt in 0.0f64..9000.0
    ) {
        check_optimum(&p, j, rpm, alt)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn tabulated_sections_are_physical_or_refused(
        j in 0.2f64..3.0, rpm in 800.0f64..2400.0, alt in 0.0f64..9000.0,
        lambda in 0.05f64..1.5, cp in 0.02f64..0.6, ct in 0.01f64..0.2
    ) {
        static NACA4412: std::sync::LazyLock<Propeller> = std::sync::LazyLock::new(|| {
            Propeller::load(&root().join("missions/props/beech1900d-naca4412.toml")).unwrap()
        });
        check_analysis(&NACA4412, j, rpm, alt)?;
        check_objectives(&NACA4412, (j, rpm, alt), (lambda, cp, ct, cp))?;
    }


    #[test]
    fn missions_are_physical_or_refused(
        w in 3000.0f64..12000.0, v in 100.0f64..400.0, hp in 100.0f64..1500.0,
        h in 0.0f64..8.0, alt in 0.0f64..25000.0, limit in 0.0f64..12.0
    ) {
        check_mission(w, v, hp, h, alt, limit)?;
    }

    #[test]
    fn fuel_missions_are_physical_or_refused(
        w in 4000.0f64..9000.0, sfc in 0.3f64..1.2, h in 0.1f64..8.0, d in 20.0f64..900.0,
        dash in 250.0f64..330.0
    ) {
        check_fuel_mission(w, sfc, h, d, dash)?;
    }

    #[test]
    fn command_lines_exit_0_or_2(
        j in -1.0f64..5.0, rpm in -100.0f64..4000.0, pitch in -120.0f64..120.0,
        alt in -5000.0f64..30000.0
    ) {
        check_command_line(j, rpm, pitch, alt)?;
    }
}

/// Random blades and conditions drawn by `blades` (each analysed at its settled wake in the
/// default, displaced, model, and its settled optimum checked), then random missions drawn
/// by `missions` (each studied).
fn blades_and_missions(
    blades: &mut proptest::test_runner::TestRunner,
    missions: &mut proptest::test_runner::TestRunner,
) {
    blades
        .run(
            &(
                propeller(),
                0.05f64..4.0,
                500.0f64..3000.0,
                -1000.0f64..15000.0,
            ),
            |(p, j, rpm, alt)| {
                // On the default (displaced) wake, as users run: the blade at its settled
                // wake, and the settled optimum.
                let Some(m) = crate::drawn_blades::default_model(&p, j, rpm, alt) else {
                    return Ok(());
                };
                let mut settled = crate::drawn_blades::Reached::default();
                crate::drawn_blades::check_settled(&m, j, &mut settled)?;
                if settled.analysed > 0 {
                    reached(|r| &mut r.analysed);
                }
                if crate::drawn_blades::settled_optimum_is_physical(&m, j)? {
                    reached(|r| &mut r.optimised);
                }
                Ok(())
            },
        )
        .unwrap();
    missions
        .run(
            &(
                3000.0f64..12000.0,
                100.0f64..400.0,
                100.0f64..1500.0,
                0.0f64..8.0,
                0.0f64..25000.0,
                0.0f64..12.0,
            ),
            |(w, v, hp, h, alt, limit)| check_mission(w, v, hp, h, alt, limit),
        )
        .unwrap();
}

/// The properties above reach most of their cases: over fixed-seed samples of the same
/// draws, at least half of the random blades and conditions are analysed, a fifth
/// optimised (the maximum-efficiency optimum exists and the optimiser finds it), and a third
/// of the random missions studied to the end. A property passes vacuously where the
/// engine refuses everything; these floors make that fail (issue 38, item 5).
#[test]
fn properties_reach_their_cases() {
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let runner = |cases: u32| {
        TestRunner::new_with_rng(
            Config::with_cases(cases),
            TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
        )
    };
    REACHED.with(|r| r.set(Reached::default()));
    let (blades, missions) = (120, 24);
    blades_and_missions(&mut runner(blades), &mut runner(missions));
    let r = REACHED.with(|r| r.get());
    let blades = blades as usize;
    assert!(2 * r.analysed >= blades, "{r:?} of {blades} blades");
    assert!(5 * r.optimised >= blades, "{r:?} of {blades} blades");
    assert!(
        3 * r.studied >= missions as usize,
        "{r:?} of {missions} missions"
    );
    eprintln!("reached: {r:?} of {blades} blades and {missions} missions");
}

/// The larger sample (40,000 blades and conditions, 2,000 missions; about 20 seconds):
/// run before a release.
#[test]
#[ignore]
fn soak() {
    let runner = |cases| proptest::test_runner::TestRunner::new(ProptestConfig::with_cases(cases));
    blades_and_missions(&mut runner(40_000), &mut runner(2_000));
    runner(100)
        .run(
            &(
                4000.0f64..9000.0,
                0.3f64..1.2,
                0.1f64..8.0,
                20.0f64..900.0,
                250.0f64..330.0,
            ),
            |(w, sfc, h, d, dash)| check_fuel_mission(w, sfc, h, d, dash),
        )
        .unwrap();
}

/// The displaced wake on a drawn blade and condition: the analysis at its settled wake is
/// finite, physical (efficiency in (0, 1) where propulsive), its wake advance ratio positive
/// and, where every station thrusts, no closer than `J/pi` (the inviscid efficiency is at
/// most 1; a braking station may draw the wake in); the maximum-efficiency optimum, where there is one, is physical and at least as
/// efficient as its own re-pitches (each at its own settled wake). Or a typed error.
fn check_displaced(p: &Propeller, j: f64, rpm: f64, altitude: f64) -> Result<(), TestCaseError> {
    use proptrade::aero::strip::Wake;
    let Some(mut m) = model_at(p, j, rpm, altitude) else {
        return Ok(());
    };
    m.options.wake = Wake::Displaced;
    let blade = m.table_blade().unwrap();
    if let Ok(s) = m.settled_for(&blade.beta, 0.0) {
        let c = s.coefficients(&blade.beta, 0.0);
        prop_assert!(c.ct.is_finite() && c.cp.is_finite());
        prop_assert!(s.wake_advance > 0.0);
        let lifts = s.lifts(&blade.beta, 0.0);
        let thrusting = s
            .stations
            .iter()
            .zip(&lifts)
            .all(|(st, &cl)| st.inviscid_loading(cl).0 >= 0.0);
        if thrusting {
            prop_assert!(s.wake_advance >= j / std::f64::consts::PI * (1.0 - 1e-12));
        }
        if let Some(eta) = c.propulsive_efficiency(j) {
            prop_assert!(eta > 0.0 && eta < 1.0, "propulsive efficiency {}", eta);
        }
    }
    crate::drawn_blades::settled_optimum_is_physical(&m, j)?;
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]

    #[test]
    fn displaced_wake_is_physical_or_refused(
        p in propeller(), j in 0.1f64..3.5, rpm in 800.0f64..2600.0, alt in 0.0f64..9000.0
    ) {
        check_displaced(&p, j, rpm, alt)?;
    }

    #[test]
    fn displaced_wake_with_parametric_sections_is_physical_or_refused(
        p in parametric_propeller(), j in 0.2f64..3.0, rpm in 800.0f64..2400.0,
        alt in 0.0f64..9000.0
    ) {
        check_displaced(&p, j, rpm, alt)?;
    }
}

/// Near static and static on drawn blades (issue 36): the displaced wake at J from 0 to 0.1
/// settles or is refused with a typed error; a settled analysis is finite and, where it
/// thrusts and takes power, its figure of merit lies in (0, 1) (momentum theory: no
/// propeller beats the ideal actuator disk); and most drawn cases settle (at least half of
/// 80; 59 to 66 in three runs), so the property is not met by refusing everything.
#[test]
fn near_static_analysis_is_physical_or_refused() {
    use proptrade::aero::strip::Wake;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let settled = AtomicUsize::new(0);
    let cases = 80;
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig::with_cases(cases));
    runner
        .run(
            &(propeller(), 0.0f64..0.1, 800.0f64..2600.0, 0.0f64..9000.0),
            |(p, j, rpm, alt)| {
                let options = ModelOptions {
                    stations: 24,
                    wake: Wake::Displaced,
                    ..ModelOptions::default()
                };
                let Ok(cond) = Condition::new(j, rpm, alt) else {
                    return Ok(());
                };
                let Ok(m) = StripModel::new(&p, &cond, &options) else {
                    return Ok(());
                };
                let blade = m.table_blade().unwrap();
                let Ok(s) = m.settled_for(&blade.beta, 0.0) else {
                    return Ok(());
                };
                settled.fetch_add(1, Ordering::Relaxed);
                let c = s.coefficients(&blade.beta, 0.0);
                prop_assert!(c.ct.is_finite() && c.cp.is_finite(), "{c:?}");
                prop_assert!(s.wake_advance > 0.0 && s.wake_advance.is_finite());
                if let Some(fm) = c.figure_of_merit() {
                    prop_assert!(fm > 0.0 && fm < 1.0, "figure of merit {fm} at J = {j}");
                }
                Ok(())
            },
        )
        .unwrap();
    let n = settled.load(Ordering::Relaxed);
    assert!(2 * n >= cases as usize, "only {n} of {cases} settled");
}
