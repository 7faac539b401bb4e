//! The sweep's two-thread speed-up, measured so that the machine's load cancels out as far
//! as it can.
//!
//! Criterion times the one-thread and the two-thread sweep one after the other, some
//! seconds apart; on a shared machine whose load changes from minute to minute, their ratio
//! then measures the neighbours as much as the code. Here the runs are interleaved instead:
//! each round runs the 40-point sweep on one thread, on a two-thread pool, and on two
//! independent threads (each with its own one-thread pool, the points dealt out alternately:
//! what the machine gives for this work with nothing shared between the threads), in an
//! order that alternates from round to round. The speed-up is the median over rounds of
//! each round's own ratio, whose runs are milliseconds apart.
//!
//! The CPU time of each run (summed over the process's threads, from Linux's
//! `/proc/self/task/*/schedstat`) shows whether the second thread adds work: a two-thread
//! run that takes more CPU time than a one-thread run of the same points has either
//! scheduling work of its own or cores that run slower side by side.
//!
//! Run: `cargo bench -p proptrade-bench --bench scaling [-- ROUNDS]` (default 150 rounds,
//! about 5 s on an idle machine).

use proptrade::sweep;
use proptrade_bench::sweep_40_points;
use rayon::ThreadPool;
use std::hint::black_box;
use std::time::Instant;

/// The CPU time the process has used so far, summed over its threads (ns); `None` where
/// `/proc/self/task/*/schedstat` cannot be read (not Linux, or no scheduler statistics).
fn process_cpu_ns() -> Option<f64> {
    let mut total = 0.0;
    for task in std::fs::read_dir("/proc/self/task").ok()?.flatten() {
        // A thread that ends meanwhile leaves; the scoped threads that do are idle.
        let Ok(stat) = std::fs::read_to_string(task.path().join("schedstat")) else {
            continue;
        };
        total += stat.split_whitespace().next()?.parse::<f64>().ok()?;
    }
    Some(total)
}

/// The median and the quartiles of `values` (sorted in place).
fn quartiles(values: &mut [f64]) -> [f64; 3] {
    values.sort_by(f64::total_cmp);
    let at = |q: f64| values[((values.len() - 1) as f64 * q).round() as usize];
    [at(0.25), at(0.5), at(0.75)]
}

fn pool(threads: usize) -> ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

/// One way of running the sweep, timed in every round.
#[derive(Clone, Copy, PartialEq)]
enum Run {
    OneThread,
    TwoThreads,
    Independent,
}

const RUNS: [Run; 3] = [Run::OneThread, Run::TwoThreads, Run::Independent];

impl Run {
    fn label(self) -> &'static str {
        match self {
            Run::OneThread => "one thread",
            Run::TwoThreads => "two threads (one pool)",
            Run::Independent => "two independent threads",
        }
    }
}

fn main() {
    // `cargo bench` passes `--bench` and any criterion filter on to every benchmark: the
    // first whole number among the arguments is the number of rounds.
    let rounds: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .filter(|&n| n > 0)
        .unwrap_or(150);
    let (template, varies) = sweep_40_points();
    let (template, varies) = (&template, varies.as_slice());
    let points = sweep::grid_size(varies);
    let (one, two, lone) = (pool(1), pool(2), [pool(1), pool(1)]);
    let sweep_on = |p: &ThreadPool| p.install(|| sweep::run(template, varies, None, &|| {}));
    // The points dealt out alternately to two threads with nothing shared between them:
    // each installs its own one-thread pool, whose worker runs its points.
    let independent = || {
        std::thread::scope(|s| {
            for (k, p) in lone.iter().enumerate() {
                s.spawn(move || {
                    p.install(|| {
                        for i in (k..points).step_by(2) {
                            let at = sweep::point_at(varies, i);
                            black_box(sweep::run_point(template, varies, i, &at));
                        }
                    })
                });
            }
        })
    };
    // Every pool's workers outlive the run, so the process's CPU time after it (read while
    // they sleep) holds all of the run's.
    let run = |r: Run| {
        let (cpu, start) = (process_cpu_ns(), Instant::now());
        match r {
            Run::OneThread => drop(black_box(sweep_on(&one))),
            Run::TwoThreads => drop(black_box(sweep_on(&two))),
            Run::Independent => independent(),
        }
        let wall = start.elapsed().as_secs_f64();
        (wall, cpu.zip(process_cpu_ns()).map(|(a, b)| (b - a) * 1e-9))
    };
    for r in RUNS {
        for _ in 0..10 {
            run(r);
        }
    }
    let mut wall = [const { Vec::new() }; 3];
    let mut cpu = [const { Vec::new() }; 3];
    for round in 0..rounds {
        let mut order = RUNS;
        if round % 2 == 1 {
            order.reverse();
        }
        for r in order {
            let (w, c) = run(r);
            let k = RUNS.iter().position(|&x| x == r).expect("a run");
            wall[k].push(w);
            cpu[k].extend(c);
        }
    }
    let ratio = |a: usize, b: usize| -> Vec<f64> {
        wall[a].iter().zip(&wall[b]).map(|(x, y)| x / y).collect()
    };
    let (mut speed_up, mut ceiling) = (ratio(0, 1), ratio(0, 2));

    println!(
        "sweep of {points} points (the TBM mission), {rounds} rounds, each round every run once"
    );
    println!(
        "{:<26} {:>12} {:>22} {:>14} {:>10}",
        "run", "median", "quartiles", "points/s", "CPU time"
    );
    for (k, r) in RUNS.iter().enumerate() {
        let [q1, m, q3] = quartiles(&mut wall[k]);
        let cpu_median = if cpu[k].len() == rounds {
            format!("{:.2} ms", quartiles(&mut cpu[k])[1] * 1e3)
        } else {
            "-".into()
        };
        println!(
            "{:<26} {:>9.2} ms {:>10.2}-{:.2} ms {:>14.0} {:>10}",
            r.label(),
            m * 1e3,
            q1 * 1e3,
            q3 * 1e3,
            points as f64 / m,
            cpu_median
        );
    }
    let [s1, s, s3] = quartiles(&mut speed_up);
    let [c1, c, c3] = quartiles(&mut ceiling);
    println!(
        "two-thread speed-up, the median of each round's ratio: {s:.3}x (quartiles {s1:.3}-{s3:.3})"
    );
    println!(
        "the machine's ceiling, one thread / two independent threads: {c:.3}x (quartiles {c1:.3}-{c3:.3})"
    );
}
