//! The best fixed-twist blade (multi-point design) and the verdict.

use crate::common::root;
use approx::assert_relative_eq;
use proptrade::mission::{file, study};
use proptrade::optimize::multipoint::{self, ConstrainedPoint};

fn study_of(name: &str) -> study::Study {
    let m = file::load(&root().join("missions").join(name)).unwrap();
    study::run(&m).unwrap()
}

fn points(s: &study::Study) -> Vec<ConstrainedPoint<'_>> {
    let factors = proptrade::mission::verdict::factors(&s.designs);
    s.designs
        .iter()
        .zip(factors)
        .map(|(d, factor)| ConstrainedPoint {
            model: &d.model,
            target: d.target,
            factor,
            max_power: None,
        })
        .collect()
}

#[test]
fn one_segment_gives_back_its_euler_lagrange_blade() {
    // The loiter alone, started from the dash blade: the multi-point optimiser must land
    // on the loiter's E-L blade (same CT, CP to 1e-5), and likewise for the dash.
    let s = study_of("tbm850-loiter-dash.toml");
    let all = points(&s);
    for (k, other) in [(1usize, 0usize), (0, 1)] {
        let fixed =
            multipoint::best_fixed_twist(&all[k..=k], &s.designs[other].design.blade).unwrap();
        let d = &s.designs[k];
        let c = d.model.coefficients(&fixed.blade.beta, fixed.shifts[0]);
        let own = d.design.coefficients;
        assert_relative_eq!(c.ct, own.ct, max_relative = 1e-5);
        assert_relative_eq!(c.cp, own.cp, max_relative = 1e-5);
        assert!(fixed.loss < fixed.start_loss);
    }
}

#[test]
fn best_fixed_lies_between_variable_twist_and_every_single_blade() {
    for name in [
        "tbm850-loiter-dash.toml",
        "beech1900d-takeoff-climb-cruise.toml",
    ] {
        let s = study_of(name);
        let v = s.verdict.as_ref().unwrap();
        for (b, l) in v.blade_losses.iter().enumerate() {
            let l = l.expect("every bundled blade flies every segment");
            assert!(
                v.best_fixed_loss <= l * (1.0 + 1e-12),
                "{name}: blade {b} beats the best fixed blade"
            );
        }
        assert!(
            v.best_fixed_loss >= v.variable_twist_loss * (1.0 - 1e-12),
            "{name}: fixed beats variable"
        );
        assert!(v.saving_percent >= 0.0);
        // The optimiser's own figure and the cross-evaluation's agree.
        assert_relative_eq!(v.fixed.loss, v.best_fixed_loss, max_relative = 1e-9);
    }
}

#[test]
fn verdict_is_in_the_json() {
    let mission = root().join("missions/tbm850-loiter-dash.toml");
    let v = crate::common::run_json(&["mission", mission.to_str().unwrap(), "--format", "json"]);
    let verdict = &v["verdict"];
    for key in [
        "variable_twist_loss_j",
        "best_fixed_loss_j",
        "lost_energy_saving_percent",
        "shaft_energy_saving_j",
        "shaft_energy_saving_percent",
        "break_even_mass_kg",
        "shaft_energy_per_kg_of_mass_j",
    ] {
        assert!(verdict[key].is_number(), "{key}");
    }
    let blades = verdict["blades"].as_array().unwrap();
    assert_eq!(blades.len(), 2);
    assert!(
        blades
            .iter()
            .all(|b| b["blade"].is_string() && b["loss_j"].is_number())
    );
}

/// The best fixed blade by Newton's method is no worse than the L-BFGS blade it replaced on
/// the bundled missions whose objective is the lost energy: the L-BFGS losses [kWh] are
/// the committed reports' of commit 7b6ca70 (verdict.csv, mission row), an independent
/// method's result; 1e-12 is the pitch solves' round-off (the two agree to 2e-15 here).
#[test]
fn newton_is_no_worse_than_the_lbfgs_blade_on_the_bundled_missions() {
    for (name, lbfgs_kwh) in [
        ("tbm850-loiter-dash.toml", 177.449_981_003_387_1),
        (
            "beech1900d-takeoff-climb-cruise.toml",
            251.599_780_185_832_34,
        ),
    ] {
        let s = study_of(name);
        let v = s.verdict.as_ref().unwrap();
        let kwh = v.best_fixed_loss / 3.6e6;
        assert!(
            kwh <= lbfgs_kwh * (1.0 + 1e-12),
            "{name}: {kwh} kWh against L-BFGS's {lbfgs_kwh}"
        );
        assert_eq!(v.fixed.method, multipoint::Method::Newton, "{name}");
    }
}
