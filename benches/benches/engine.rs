//! Benchmarks of the engine's hot paths (criterion): one analysis at 40 stations, one
//! Goldstein solve for a new (B, l), one constrained optimisation at 40 stations with the
//! tip-loss factor cached; the same analysis and optimisation in the displaced wake (the
//! wake settled per solve, `docs/model.md` §4d); a table-section (NACA 4412 XFOIL tables)
//! optimisation in both wakes; and the static analysis (J = 0, displaced). Run:
//! `cargo bench -p proptrade-bench --bench engine`.

use criterion::{Criterion, criterion_group, criterion_main};
use proptrade::aero::goldstein::{DEFAULT_PANELS, GoldsteinSolution};
use proptrade::aero::goldstein_table;
use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
use proptrade::optimize::{self, Objective};
use proptrade::propeller::Propeller;
use std::hint::black_box;
use std::path::Path;

fn beech_takeoff() -> StripModel {
    beech_at("beech1900d.toml", 0.7173)
}

/// A bundled Beech propeller file at advance ratio `j`, 1725 rpm, sea level, light wake.
fn beech_at(file: &str, j: f64) -> StripModel {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../missions/props")
        .join(file);
    let propeller = Propeller::load(&path).unwrap();
    let condition = Condition::new(j, 1725.0, 0.0).unwrap();
    StripModel::new(&propeller, &condition, &ModelOptions::default()).unwrap()
}

fn engine(c: &mut Criterion) {
    let model = beech_takeoff();
    let blade = model.table_blade().unwrap();
    c.bench_function("analysis_40_stations", |b| {
        b.iter(|| model.coefficients(black_box(&blade.beta), black_box(0.01)))
    });
    c.bench_function("goldstein_solve_b4_l0.23", |b| {
        b.iter(|| {
            GoldsteinSolution::solve(black_box(4), black_box(0.2283), DEFAULT_PANELS).unwrap()
        })
    });
    // A new wake pitch near l = 0.23 (the table's nodes there solved once, as in a loiter
    // or a map): the interpolated factor, not the cached one.
    let mut k = 0u64;
    c.bench_function("goldstein_new_pitch_b4_l0.23_interpolated", |b| {
        b.iter(|| {
            k += 1;
            let l = 0.2283 * (1.0 + 1e-3 * (k % 97) as f64);
            goldstein_table::interpolated(black_box(4), black_box(l)).unwrap()
        })
    });
    c.bench_function("optimize_max_thrust_40_stations", |b| {
        b.iter(|| {
            optimize::optimize(
                &model,
                Objective::MaxThrust {
                    power_coefficient: black_box(0.1729),
                },
            )
            .unwrap()
        })
    });
    c.bench_function("optimize_max_efficiency_40_stations", |b| {
        b.iter(|| optimize::optimize(&model, black_box(Objective::MaxEfficiency)).unwrap())
    });
}

/// The analysis and the constrained optimisation in the displaced wake: every solve settles
/// the wake's advance ratio (4-8 solves, each with its stations rebuilt at the new pitch).
fn displaced(c: &mut Criterion) {
    let mut model = beech_takeoff();
    model.options.wake = proptrade::aero::strip::Wake::Displaced;
    let blade = model.table_blade().unwrap();
    c.bench_function("analysis_40_stations_displaced_wake", |b| {
        b.iter(|| {
            let m = model.settled_for(black_box(&blade.beta), 0.01).unwrap();
            m.coefficients(&blade.beta, 0.01)
        })
    });
    c.bench_function("optimize_max_thrust_40_stations_displaced_wake", |b| {
        b.iter(|| {
            optimize::optimize_settled(
                &model,
                Objective::MaxThrust {
                    power_coefficient: black_box(0.1729),
                },
            )
            .unwrap()
        })
    });
}

/// The take-off's maximum-thrust optimum with table sections (the NACA 4412 XFOIL tables,
/// their stall and Reynolds interpolation), light and displaced, beside the paper section's
/// above; and the blade's static analysis (J = 0, the displaced wake from its first pitch).
fn tables_and_static(c: &mut Criterion) {
    let mut model = beech_at("beech1900d-naca4412.toml", 0.7173);
    let objective = Objective::MaxThrust {
        power_coefficient: 0.1729,
    };
    c.bench_function("optimize_max_thrust_40_stations_tables", |b| {
        b.iter(|| optimize::optimize(&model, black_box(objective)).unwrap())
    });
    model.options.wake = proptrade::aero::strip::Wake::Displaced;
    c.bench_function(
        "optimize_max_thrust_40_stations_tables_displaced_wake",
        |b| b.iter(|| optimize::optimize_settled(&model, black_box(objective)).unwrap()),
    );
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/props/beech1900d.toml");
    let propeller = Propeller::load(&path).unwrap();
    let options = ModelOptions {
        wake: proptrade::aero::strip::Wake::Displaced,
        ..ModelOptions::default()
    };
    let statics = StripModel::new(
        &propeller,
        &Condition::new(0.0, 1725.0, 0.0).unwrap(),
        &options,
    )
    .unwrap();
    let blade = statics.table_blade().unwrap();
    c.bench_function("analysis_40_stations_static_displaced_wake", |b| {
        b.iter(|| {
            let m = statics.settled_for(black_box(&blade.beta), 0.0).unwrap();
            m.coefficients(&blade.beta, 0.0)
        })
    });
}

/// `design` (issue 43): the Beech blade's chord and twist with its parametric section at
/// its climb condition and power, design lift 0.8 at the hub to 0.4 at the tip, in the
/// displaced wake (the chord updates, each an optimum settled at its wake).
fn chord_design(c: &mut Criterion) {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/props/beech1900d-parametric.toml");
    let propeller = Propeller::load(&path).unwrap();
    let condition = Condition::new(1.2603, 1580.0, 2286.0).unwrap();
    let options = ModelOptions {
        wake: proptrade::aero::strip::Wake::Displaced,
        ..ModelOptions::default()
    };
    let objective = Objective::MaxThrust {
        power_coefficient: 0.2435,
    };
    let mut group = c.benchmark_group("design");
    group.sample_size(20);
    group.bench_function("chord_40_stations_displaced_wake", |b| {
        b.iter(|| {
            proptrade::optimize::chord::design_chord(
                black_box(&propeller),
                &condition,
                &options,
                |_| objective,
                |x| 0.8 - 0.5 * (x - 0.2),
            )
            .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, engine, displaced, tables_and_static, chord_design);
criterion_main!(benches);
