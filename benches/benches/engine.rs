//! Benchmarks of the engine's hot paths (criterion): one analysis at 40 stations, one
//! Goldstein solve for a new (B, l), one constrained optimisation at 40 stations with the
//! tip-loss factor cached; the same analysis and optimisation in the displaced wake (the
//! wake settled per solve, `docs/model.md` §4d). Run: `cargo bench -p proptrade-bench --bench engine`.

use criterion::{Criterion, criterion_group, criterion_main};
use proptrade::aero::goldstein::{DEFAULT_PANELS, GoldsteinSolution};
use proptrade::aero::goldstein_table;
use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
use proptrade::optimize::{self, Objective};
use proptrade::propeller::Propeller;
use std::hint::black_box;
use std::path::Path;

fn beech_takeoff() -> StripModel {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/props/beech1900d.toml");
    let propeller = Propeller::load(&path).unwrap();
    let condition = Condition::new(0.7173, 1725.0, 0.0).unwrap();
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

criterion_group!(benches, engine, displaced);
criterion_main!(benches);
