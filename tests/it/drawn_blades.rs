//! Property tests on the default (displaced) wake over what `properties.rs` does not draw:
//! tabulated section polars, spans of several stations, and blades pitched so low for their
//! advance ratio that they brake or windmill. Every case is physical or refused with a
//! typed error, and each test counts the cases that reached its checks and asserts a floor,
//! so that a property is not met by refusing everything (issue 38, item 5).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
use proptrade::optimize::{self, Objective};
use proptrade::propeller::Propeller;

/// A fixed-seed runner of `cases` cases (the floors below are counts over this sample).
fn runner(cases: u32) -> TestRunner {
    TestRunner::new_with_rng(
        Config::with_cases(cases),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[11; 32]),
    )
}

/// The model of `p` at a condition on the default options of an input (the displaced
/// wake) with 24 stations, or `None` where the condition is refused.
pub(crate) fn default_model(p: &Propeller, j: f64, rpm: f64, altitude: f64) -> Option<StripModel> {
    let options = ModelOptions {
        stations: 24,
        ..ModelOptions::for_inputs()
    };
    StripModel::new(p, &Condition::new(j, rpm, altitude).ok()?, &options).ok()
}

/// The `[propeller]` table of a blade with `n` span stations from the hub to the tip: chord,
/// thickness and blade angle drawn at each (`columns`), the section `polar` appended.
fn span_text(
    blades: u32,
    diameter: f64,
    hub: f64,
    columns: &[(f64, f64, f64)],
    polar: &str,
) -> String {
    let n = columns.len();
    let x: Vec<String> = (0..n)
        .map(|i| format!("{}", hub + (1.0 - hub) * i as f64 / (n - 1) as f64))
        .collect();
    let list = |f: &dyn Fn(&(f64, f64, f64)) -> String| {
        columns.iter().map(f).collect::<Vec<_>>().join(", ")
    };
    format!(
        "[propeller]\nblades = {blades}\ndiameter = \"{diameter} m\"\nhub_ratio = {hub}\ncl_at_min_drag = 0.2\n\
         [propeller.span]\nx = [{}]\nchord_over_radius = [{}]\nthickness_ratio = [{}]\ncd_min = 0.008\nbeta = [{}]\n{polar}",
        x.join(", "),
        list(&|c| format!("{}", c.0)),
        list(&|c| format!("{}", c.1)),
        list(&|c| format!("\"{} deg\"", c.2)),
    )
}

/// Chord, thickness and blade angle at `n` stations: the blade angle falls from the hub by
/// a drawn amount, with drawn waviness, to a drawn tip angle.
fn columns(tip_deg: std::ops::Range<f64>) -> impl Strategy<Value = Vec<(f64, f64, f64)>> {
    (3usize..7).prop_flat_map(move |n| {
        (
            prop::collection::vec((0.04f64..0.2, 0.05f64..0.3, -3.0f64..3.0), n),
            tip_deg.clone(),
            10.0f64..40.0,
        )
            .prop_map(move |(stations, tip, twist)| {
                let m = stations.len() - 1;
                stations
                    .iter()
                    .enumerate()
                    .map(|(i, &(chord, thickness, wave))| {
                        let s = i as f64 / m as f64;
                        // The hub thicker than the tip, as on every real blade.
                        let t = thickness + 0.15 * (1.0 - s);
                        (chord, t, tip + twist * (1.0 - s) + wave * s * (1.0 - s))
                    })
                    .collect()
            })
    })
}

/// A multi-station blade with the paper's quartic polar.
fn multi_station(tip_deg: std::ops::Range<f64>) -> impl Strategy<Value = Propeller> {
    (2u32..6, 1.5f64..3.5, 0.12f64..0.3, columns(tip_deg)).prop_map(|(b, d, hub, c)| {
        let table: toml::Table = span_text(b, d, hub, &c, "").parse().unwrap();
        Propeller::from_toml(&table["propeller"], "propeller", "drawn").unwrap()
    })
}

/// An XFOIL-format polar of a drawn section at Reynolds number `re`: lift linear from the
/// zero-lift angle `a0` [deg] with slope `slope` [/rad], rounded into `cl_max` and falling
/// after the stall; drag `cd0 (re/1e6)^-0.2 + k (cl - 0.2)^2`, rising after the stall.
fn polar_text(a0: f64, slope: f64, cl_max: f64, cd0: f64, k: f64, re: f64) -> String {
    let alpha_stall = a0 + (1.3 * cl_max / slope).to_degrees();
    let lift = |a: f64| {
        let linear = slope * (a - a0).to_radians();
        if linear >= 0.0 {
            cl_max * (linear / cl_max).tanh()
        } else {
            -0.9 * (linear / -0.9).tanh()
        }
    };
    let mut text = format!(
        " Calculated polar for: drawn section\n Mach =   0.000     Re = {:9.3} e 6     Ncrit =   9.000\n   alpha    CL        CD       CDp       CM\n  ------ -------- --------- --------- --------\n",
        re / 1e6
    );
    for i in 0..=60 {
        let a = -10.0 + 0.5 * i as f64;
        let past = (a - alpha_stall).max(0.0);
        let cl = lift(a.min(alpha_stall)) - 0.04 * past;
        let cd = cd0 * (re / 1e6).powf(-0.2) + k * (cl - 0.2).powi(2) + 0.015 * past;
        text.push_str(&format!(
            "{a:8.3} {cl:8.4} {cd:9.5} {:9.5} {:8.4}\n",
            0.0, 0.0
        ));
    }
    text
}

/// A multi-station blade whose section is a drawn table at two Reynolds numbers (polar
/// files written beside its propeller file, read by the reader users have).
fn tabulated() -> impl Strategy<Value = Propeller> {
    (
        2u32..6,
        1.5f64..3.5,
        0.12f64..0.3,
        columns(10.0..35.0),
        (
            -5.0f64..-1.0,
            5.0f64..6.5,
            1.0f64..1.6,
            0.005f64..0.012,
            0.005f64..0.03,
        ),
    )
        .prop_map(|(b, d, hub, c, (a0, slope, cl_max, cd0, k))| {
            let dir = tempfile::tempdir().unwrap();
            for (name, re) in [("low.pol", 2e5), ("high.pol", 2e6)] {
                let text = polar_text(a0, slope, cl_max, cd0, k, re);
                std::fs::write(dir.path().join(name), text).unwrap();
            }
            let polar =
                "[propeller.polar]\nkind = \"table\"\nfiles = [\"low.pol\", \"high.pol\"]\n";
            let path = dir.path().join("drawn.toml");
            std::fs::write(&path, span_text(b, d, hub, &c, polar)).unwrap();
            Propeller::load(&path).unwrap()
        })
}

/// What one drawn case reached: analysed at its settled wake, optimised.
#[derive(Debug, Default)]
pub(crate) struct Reached {
    pub(crate) analysed: usize,
    optimised: usize,
    braking: usize,
    windmilling: usize,
}

/// The blade of `p` at its settled wake is finite with a positive wake pitch, propulsive
/// efficiency in (0, 1) where it thrusts; where it brakes and gives power back (a windmill),
/// it gives back at most the work its drag does on the air (`-CP <= -CT J`: energy is
/// conserved, the difference is the wake's loss). Counts what it reached.
pub(crate) fn check_settled(
    m: &StripModel,
    j: f64,
    reached: &mut Reached,
) -> Result<(), TestCaseError> {
    let blade = m.table_blade().unwrap();
    let Ok(s) = m.settled_for(&blade.beta, 0.0) else {
        return Ok(());
    };
    reached.analysed += 1;
    let c = s.coefficients(&blade.beta, 0.0);
    prop_assert!(c.ct.is_finite() && c.cp.is_finite(), "{c:?}");
    prop_assert!(s.wake_advance > 0.0 && s.wake_advance.is_finite());
    if let Some(eta) = c.propulsive_efficiency(j) {
        prop_assert!(eta > 0.0 && eta < 1.0, "propulsive efficiency {eta}");
    }
    if c.ct < 0.0 {
        reached.braking += 1;
        if c.cp < 0.0 {
            reached.windmilling += 1;
            prop_assert!(
                -c.cp <= -c.ct * j * (1.0 + 1e-9),
                "windmill gives back more than its drag's work: {c:?} at J = {j}"
            );
        }
    }
    Ok(())
}

/// The maximum-efficiency optimum at the settled wake, where there is one: efficiency in
/// (0, 1), finite blade angles, and at least as efficient as its own re-pitches by 2 deg
/// (each at its own settled wake; 1e-6: the settled criterion). Whether there was one.
pub(crate) fn settled_optimum_is_physical(m: &StripModel, j: f64) -> Result<bool, TestCaseError> {
    let Ok((_, d)) = optimize::optimize_settled(m, Objective::MaxEfficiency) else {
        return Ok(false);
    };
    let eta = d.coefficients.efficiency(j);
    prop_assert!(eta > 0.0 && eta < 1.0, "optimum efficiency {eta}");
    prop_assert!(d.blade.beta.iter().all(|b| b.is_finite()));
    for shift_deg in [-2.0f64, 2.0] {
        let shift = shift_deg.to_radians();
        let Ok(s) = m.settled_for(&d.blade.beta, shift) else {
            continue;
        };
        if let Some(e) = s
            .coefficients(&d.blade.beta, shift)
            .propulsive_efficiency(j)
        {
            prop_assert!(e <= eta + 1e-6, "re-pitch {shift_deg} deg: {e} > {eta}");
        }
    }
    Ok(true)
}

/// [`settled_optimum_is_physical`], counted.
fn check_settled_optimum(
    m: &StripModel,
    j: f64,
    reached: &mut Reached,
) -> Result<(), TestCaseError> {
    if settled_optimum_is_physical(m, j)? {
        reached.optimised += 1;
    }
    Ok(())
}

/// Runs `cases` drawn blades and conditions (`blades`, J, rpm, altitude) at the default
/// model through the settled analysis and, with `optimise`, the settled optimum; returns
/// what the cases reached.
fn reach(
    label: &str,
    cases: u32,
    blades: impl Strategy<Value = Propeller>,
    j: std::ops::Range<f64>,
    rpm: std::ops::Range<f64>,
    altitude: std::ops::Range<f64>,
    optimise: bool,
) -> Reached {
    let reached = std::cell::RefCell::new(Reached::default());
    runner(cases)
        .run(&(blades, j, rpm, altitude), |(p, j, rpm, alt)| {
            let Some(m) = default_model(&p, j, rpm, alt) else {
                return Ok(());
            };
            check_settled(&m, j, &mut reached.borrow_mut())?;
            if optimise {
                check_settled_optimum(&m, j, &mut reached.borrow_mut())?;
            }
            Ok(())
        })
        .unwrap();
    let reached = reached.into_inner();
    eprintln!("{label}: {reached:?} of {cases}");
    reached
}

/// Tabulated sections on multi-station blades, propulsive conditions: at least half of 40
/// cases analysed at their settled wake and a fifth optimised.
#[test]
fn tabulated_multi_station_blades_are_physical_or_refused() {
    let cases = 40;
    let r = reach(
        "tabulated",
        cases,
        tabulated(),
        0.3..2.5,
        800.0..2400.0,
        0.0..6000.0,
        true,
    );
    assert!(2 * r.analysed >= cases as usize, "{r:?} of {cases}");
    assert!(5 * r.optimised >= cases as usize, "{r:?} of {cases}");
}

/// Multi-station blades with the quartic polar: the same floors over 60 cases.
#[test]
fn multi_station_blades_are_physical_or_refused() {
    let cases = 60;
    let blades = multi_station(10.0..40.0);
    let r = reach(
        "multi-station",
        cases,
        blades,
        0.2..3.0,
        800.0..2600.0,
        0.0..9000.0,
        true,
    );
    assert!(2 * r.analysed >= cases as usize, "{r:?} of {cases}");
    assert!(5 * r.optimised >= cases as usize, "{r:?} of {cases}");
}

/// Blades pitched low for their advance ratio (tip angle 0 to 20 deg at J from 1 to 3.5):
/// braking and windmilling. A fifth of 60 cases must settle as a brake and a tenth as a
/// windmill, each physical (the windmill's energy balance above), so the regimes are
/// reached, not refused.
#[test]
fn braking_and_windmilling_blades_are_physical_or_refused() {
    let cases = 60;
    let blades = multi_station(0.0..20.0);
    let r = reach(
        "braking and windmilling",
        cases,
        blades,
        1.0..3.5,
        800.0..2400.0,
        0.0..6000.0,
        false,
    );
    assert!(5 * r.braking >= cases as usize, "{r:?} of {cases}");
    assert!(10 * r.windmilling >= cases as usize, "{r:?} of {cases}");
}
