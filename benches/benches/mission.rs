//! Benchmarks of the mission layer (criterion): one complete TBM 850 study (designs,
//! cross-evaluation, best fixed blade, with and without its three mechanisms), the ISR
//! patrol in fuel on one thread (every blade flown through its steps; light-loading wake,
//! and without mechanisms also displaced), and sweep throughput with 1 and 2 threads.
//! Run: `cargo bench -p proptrade-bench --bench mission`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use proptrade::aero::strip::Wake;
use proptrade::mission::{file, study};
use proptrade::sweep;
use std::hint::black_box;
use std::path::Path;

fn mission_path() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/tbm850-loiter-dash.toml")
}

fn mission(c: &mut Criterion) {
    let m = file::load(&mission_path()).unwrap();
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

    // The ISR patrol chooses no wake, so it flies the default (displaced) one; issue 19's
    // targets were set on the paper's light-loading wake, measured here, with the
    // displaced wake's cost beside it.
    let isr_displaced = file::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/tbm850-isr-patrol.toml"),
    )
    .unwrap();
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
        ..isr_displaced
    };
    c.bench_function(
        "mission_study_isr_fuel_1_thread_without_mechanisms_displaced_wake",
        |b| b.iter(|| one.install(|| study::run(black_box(&isr_displaced_fixed)).unwrap())),
    );

    let template = sweep::Template::load(&mission_path()).unwrap();
    let names = template.segment_names();
    let varies = vec![
        sweep::parse_vary("dash.speed=220kt..320kt:10", &names, &[]).unwrap(),
        sweep::parse_vary("loiter.duration=1h..6h:4", &names, &[]).unwrap(),
    ];
    let points = sweep::grid_size(&varies) as u64;
    let mut group = c.benchmark_group("sweep_40_points");
    group.throughput(Throughput::Elements(points));
    group.sample_size(20);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        group.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| pool.install(|| sweep::run(&template, &varies, None, &|| {})))
        });
    }
    group.finish();
}

criterion_group!(benches, mission);
criterion_main!(benches);
