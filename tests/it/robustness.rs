//! Robustness over a wide, deterministic sample of blades and conditions: every analysis,
//! optimisation and re-pitch either succeeds with finite numbers or returns a typed error;
//! none panics and none returns NaN.

use proptrade::aero::section::Compressibility;
use proptrade::aero::strip::{Condition, ModelOptions, PitchTarget, StripModel};
use proptrade::aero::tiploss::TipLoss;
use proptrade::optimize::{self, Objective};
use proptrade::propeller::Propeller;

/// xorshift64*: a small deterministic generator, so that failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn random_propeller(rng: &mut Rng) -> Propeller {
    let hub = rng.range(0.1, 0.35);
    let text = format!(
        r#"
[propeller]
blades = {blades}
diameter = "{d} m"
hub_ratio = {hub}
lift_slope = {slope}
zero_lift_angle = "{zl} deg"
cl_at_min_drag = {clmd}
korn_factor = {korn}
[propeller.span]
x = [{hub}, 1.0]
chord_over_radius = [{c0}, {c1}]
thickness_ratio = [{t0}, {t1}]
cd_min = [{cd0}, {cd1}]
beta = ["{b0} deg", "{b1} deg"]
"#,
        blades = 2 + (rng.next() * 5.0) as u32,
        d = rng.range(1.5, 4.0),
        slope = rng.range(5.5, 6.6),
        zl = rng.range(-3.0, 0.0),
        clmd = rng.range(0.0, 0.3),
        korn = rng.range(0.85, 0.95),
        c0 = rng.range(0.08, 0.2),
        c1 = rng.range(0.04, 0.12),
        t0 = rng.range(0.15, 0.4),
        t1 = rng.range(0.04, 0.1),
        cd0 = rng.range(0.008, 0.02),
        cd1 = rng.range(0.005, 0.009),
        b0 = rng.range(40.0, 75.0),
        b1 = rng.range(10.0, 40.0),
    );
    let table: toml::Table = text.parse().unwrap();
    Propeller::from_toml(&table["propeller"], "propeller", "random").unwrap()
}

#[test]
fn no_panic_and_no_nan_over_random_cases() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut analysed, mut optimised, mut repitched) = (0, 0, 0);
    for case in 0..150 {
        let p = random_propeller(&mut rng);
        let j = rng.range(0.3, 3.5);
        let rpm = rng.range(800.0, 2600.0);
        let altitude = rng.range(0.0, 9000.0);
        let options = ModelOptions {
            tip_loss: [TipLoss::Goldstein, TipLoss::Prandtl, TipLoss::None][case % 3],
            compressibility: [
                Compressibility::Kaplan,
                Compressibility::PrandtlGlauert,
                Compressibility::None,
            ][case % 3],
            stations: 24,
        };
        let Ok(cond) = Condition::new(j, rpm, altitude) else {
            continue;
        };
        // Supersonic tips are a typed error, not a number.
        let Ok(model) = StripModel::new(&p, &cond, &options) else {
            continue;
        };
        let blade = model.table_blade().unwrap();
        let c = model.coefficients(&blade.beta, 0.0);
        assert!(
            c.ct.is_finite() && c.cp.is_finite(),
            "case {case}: analysis {c:?}"
        );
        analysed += 1;
        for objective in [
            Objective::MaxEfficiency,
            Objective::Multiplier {
                lambda: rng.range(0.05, 1.5),
            },
            Objective::MaxThrust {
                power_coefficient: rng.range(0.02, 0.6),
            },
            Objective::MinPower {
                thrust_coefficient: rng.range(0.01, 0.2),
            },
        ] {
            if let Ok(d) = optimize::optimize(&model, objective) {
                let b = &d.blade;
                let all = d.coefficients.ct.is_finite()
                    && d.coefficients.cp.is_finite()
                    && d.multiplier.is_finite()
                    && b.beta.iter().all(|v| v.is_finite())
                    && [b.beta_hub, b.beta_75, b.beta_tip]
                        .iter()
                        .all(|v| v.is_finite());
                assert!(all, "case {case}: {objective:?} gave a non-finite design");
                optimised += 1;
            }
        }
        let target = PitchTarget::PowerCoefficient(rng.range(0.02, 0.5));
        if let Ok(shift) = model.collective_shift(&blade, target) {
            let c = model.coefficients(&blade.beta, shift);
            assert!(shift.is_finite() && c.ct > 0.0 && c.cp.is_finite());
            repitched += 1;
        }
    }
    // The sample must exercise the code, not just its error paths.
    assert!(
        analysed > 80 && optimised > 200 && repitched > 30,
        "{analysed} {optimised} {repitched}"
    );
}
