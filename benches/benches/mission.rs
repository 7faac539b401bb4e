//! Benchmarks of the mission layer (criterion): one complete TBM 850 study (designs,
//! cross-evaluation, best fixed blade, with and without its three mechanisms), the TBM
//! study's best fixed blade and each of its mechanisms designed on their own (one thread,
//! the multi-point optimisations alone, as the study calls them), the ISR
//! patrol in fuel on one thread (every blade flown through its steps; light-loading wake,
//! and without mechanisms also displaced; without its take-off run, and in the displaced
//! wake with it), and sweep throughput with 1 and 2 threads.
//! Run: `cargo bench -p proptrade-bench --bench mission`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use proptrade::aero::strip::Wake;
use proptrade::mission::{file, study};
use proptrade::sweep;
use proptrade_bench::{sweep_40_points, tbm_mission_path};
use std::hint::black_box;
use std::path::Path;

fn mission(c: &mut Criterion) {
    let m = file::load(&tbm_mission_path()).unwrap();
    // With its two mechanisms (issue 20), and without them (as issue 19 measured it).
    c.bench_function("mission_study_tbm850", |b| {
        b.iter(|| study::run(black_box(&m)).unwrap())
    });
    let fixed_only = proptrade::mission::Mission {
        mechanisms: Vec::new(),
        ..m.clone()
    };
    c.bench_function("mission_study_tbm850_without_mechanisms", |b| {
        b.iter(|| study::run(black_box(&fixed_only)).unwrap())
    });

    designs(c, &m);

    // The ISR patrol chooses no wake, so it flies the default (displaced) one; issue 19's
    // targets were set on the paper's light-loading wake, measured here, with the
    // displaced wake's cost beside it.
    // Measured without its take-off run (issue 41), as before it had one, so that the
    // figures compare across sessions (and the light wake, which cannot fly from rest,
    // flies it); `..._with_takeoff` is the bundled patrol.
    let isr_with_takeoff = file::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/tbm850-isr-patrol.toml"),
    )
    .unwrap();
    let mut isr_displaced = isr_with_takeoff.clone();
    isr_displaced
        .segments
        .retain(|s| s.kind != proptrade::mission::SegmentKind::Takeoff);
    let mut isr = isr_displaced.clone();
    isr.options.wake = Wake::Light;
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    c.bench_function("mission_study_isr_fuel_1_thread", |b| {
        b.iter(|| one.install(|| study::run(black_box(&isr)).unwrap()))
    });
    let isr_fixed = proptrade::mission::Mission {
        mechanisms: Vec::new(),
        ..isr.clone()
    };
    c.bench_function("mission_study_isr_fuel_1_thread_without_mechanisms", |b| {
        b.iter(|| one.install(|| study::run(black_box(&isr_fixed)).unwrap()))
    });
    let isr_displaced_fixed = proptrade::mission::Mission {
        mechanisms: Vec::new(),
        ..isr_displaced.clone()
    };
    // The default wake's studies take a few tenths of a second: ten samples each.
    let mut displaced = c.benchmark_group("isr_displaced_wake");
    displaced.sample_size(10);
    displaced.bench_function("mission_study_isr_fuel_1_thread_without_mechanisms", |b| {
        b.iter(|| one.install(|| study::run(black_box(&isr_displaced_fixed)).unwrap()))
    });
    displaced.bench_function("mission_study_isr_fuel_1_thread", |b| {
        b.iter(|| one.install(|| study::run(black_box(&isr_displaced)).unwrap()))
    });
    displaced.bench_function("mission_study_isr_fuel_1_thread_with_takeoff", |b| {
        b.iter(|| one.install(|| study::run(black_box(&isr_with_takeoff)).unwrap()))
    });
    displaced.finish();

    let (template, varies) = sweep_40_points();
    let points = sweep::grid_size(&varies) as u64;
    let mut group = c.benchmark_group("sweep_40_points");
    group.throughput(Throughput::Elements(points));
    group.sample_size(20);
    for threads in [1, 2] {
        // As the program builds it: two threads on two cores are pinned (`parallel`).
        let pool = proptrade::parallel::pool(threads).unwrap();
        group.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| pool.install(|| sweep::run(&template, &varies, None, &|| {})))
        });
    }
    group.finish();
}

/// The TBM study's best fixed blade and each of its mechanisms, designed as the study
/// designs them (the same points, start blade and known shifts), on one thread: issue 20
/// asks that a mechanism cost no more than the best fixed blade.
fn designs(c: &mut Criterion, m: &proptrade::mission::Mission) {
    use proptrade::mission::verdict;
    use proptrade::optimize::multipoint::{
        Mechanism, ProjectedNewton, best_fixed_twist_settled, best_mechanism_settled,
    };
    let s = study::run(m).unwrap();
    let v = s.verdict.as_ref().unwrap();
    let factors = verdict::design_factors(&s.designs, &v.factors, s.objective);
    let points = verdict::design_points(&s.designs, &factors);
    let n = s.designs.len();
    let start = &s.designs[v.start_blade].design.blade;
    let known: Vec<Option<f64>> = (0..n)
        .map(|k| {
            s.cross[v.start_blade * n + k]
                .result
                .as_ref()
                .ok()
                .map(|x| x.shift)
        })
        .collect();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut group = c.benchmark_group("tbm850_design");
    group.bench_function("best_fixed_blade", |b| {
        b.iter(|| {
            one.install(|| {
                best_fixed_twist_settled(
                    black_box(&points),
                    start,
                    &known,
                    &ProjectedNewton::default(),
                )
                .unwrap()
            })
        })
    });
    for spec in &m.mechanisms {
        let mechanism = Mechanism {
            actuation: proptrade::mission::mechanism_file::actuation(spec, &s.designs),
            limit: spec.limit,
        };
        group.bench_function(format!("mechanism {}", spec.name), |b| {
            b.iter(|| {
                one.install(|| {
                    best_mechanism_settled(
                        black_box(&points),
                        &v.fixed,
                        &mechanism,
                        None,
                        &ProjectedNewton::default(),
                    )
                    .unwrap()
                })
            })
        });
    }
    group.finish();
}

criterion_group!(benches, mission);
criterion_main!(benches);
