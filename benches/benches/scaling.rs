//! The sweep's two-thread speed-up, measured so that the machine's load cancels out as far
//! as it can.
//!
//! Criterion times the one-thread and the two-thread sweep one after the other, some
//! seconds apart; on a shared machine whose load changes from minute to minute, their ratio
//! then measures the neighbours as much as the code. Here the runs are interleaved instead:
//! each round runs the 40-point sweep on one thread, on the program's two-thread pool
//! (`proptrade::parallel::pool`, its workers pinned one to a core), on a two-thread pool
//! left to the kernel's placement (rayon's default, as the program had it before), and on
//! two independent threads (each with its own one-thread pool, the points dealt out
//! alternately: what the machine gives for this work with nothing shared between the
//! threads), in an order that alternates from round to round. The speed-up is the median
//! over rounds of each round's own ratio, whose runs are milliseconds apart.
//!
//! The two-thread run's CPU time over its wall time, from the process's own accounting
//! (`getrusage`), says how many of the two cores it kept busy, beside the wall ratio.
//!
//! The CPU time of each run (summed over the process's threads, from Linux's
//! `/proc/self/task/*/schedstat`) shows whether the second thread adds work: a two-thread
//! run that takes more CPU time than a one-thread run of the same points has either
//! scheduling work of its own or cores that run slower side by side.
//!
//! Run: `cargo bench -p proptrade-bench --bench scaling [-- ROUNDS]` (default 150 rounds,
//! about 7 s on an idle machine).

use proptrade::sweep;
use proptrade_bench::sweep_40_points;
use rayon::ThreadPool;
use std::hint::black_box;
use std::sync::Mutex;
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

/// The CPU time the process has used so far, user and system, over all its threads [s]:
/// its own accounting, `getrusage(RUSAGE_SELF)` (POSIX).
fn rusage_cpu_s() -> f64 {
    // SAFETY: `getrusage` only writes the `rusage` it is given, which is zeroed and ours.
    let usage = unsafe {
        let mut usage: libc::rusage = std::mem::zeroed();
        if libc::getrusage(libc::RUSAGE_SELF, &mut usage) != 0 {
            return f64::NAN;
        }
        usage
    };
    let seconds = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    seconds(usage.ru_utime) + seconds(usage.ru_stime)
}

/// How long the first of two threads to run out of points waits for the other to finish
/// its last one [s], from each point's `(thread, finish time)`; a thread that finished no
/// point waited from the start.
fn tail(ends: &[(usize, f64)]) -> f64 {
    let last = |thread: usize| {
        ends.iter()
            .filter(|e| e.0 == thread)
            .map(|e| e.1)
            .fold(0.0, f64::max)
    };
    (last(0) - last(1)).abs()
}

/// The median and the quartiles of `values` (sorted in place).
fn quartiles(values: &mut [f64]) -> [f64; 3] {
    values.sort_by(f64::total_cmp);
    let at = |q: f64| values[((values.len() - 1) as f64 * q).round() as usize];
    [at(0.25), at(0.5), at(0.75)]
}

/// A pool of `threads` workers as the program builds it (pinned when it takes every core).
fn pool(threads: usize) -> ThreadPool {
    proptrade::parallel::pool(threads).expect("a thread pool")
}

/// A pool of `threads` workers left to the kernel's placement.
fn unpinned_pool(threads: usize) -> ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

/// One way of running the sweep, timed in every round (its index in [`RUNS`] is its
/// discriminant).
#[derive(Clone, Copy, PartialEq)]
enum Run {
    OneThread,
    TwoThreads,
    Unpinned,
    Independent,
}

const RUNS: [Run; 4] = [
    Run::OneThread,
    Run::TwoThreads,
    Run::Unpinned,
    Run::Independent,
];

impl Run {
    fn label(self) -> &'static str {
        match self {
            Run::OneThread => "one thread",
            Run::TwoThreads => "two threads (pinned pool)",
            Run::Unpinned => "two threads (unpinned)",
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
    let (one, two, unpinned) = (pool(1), pool(2), unpinned_pool(2));
    let lone = [unpinned_pool(1), unpinned_pool(1)];
    // The pool's sweep records when each of its threads finishes a point (the progress
    // callback runs on the thread that finished it): the gap between the two threads'
    // last points is time one of them waits with nothing left to take.
    let finished = Mutex::new(Vec::with_capacity(points));
    let sweep_on = |p: &ThreadPool, start: Instant| {
        p.install(|| {
            sweep::run(template, varies, None, &|| {
                let at = start.elapsed().as_secs_f64();
                let thread = rayon::current_thread_index().unwrap_or(0);
                finished.lock().expect("finish times").push((thread, at));
            })
        })
    };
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
        let (cpu, used, start) = (process_cpu_ns(), rusage_cpu_s(), Instant::now());
        match r {
            Run::OneThread => drop(black_box(sweep_on(&one, start))),
            Run::TwoThreads => drop(black_box(sweep_on(&two, start))),
            Run::Unpinned => drop(black_box(sweep_on(&unpinned, start))),
            Run::Independent => independent(),
        }
        let wall = start.elapsed().as_secs_f64();
        let cpu = cpu.zip(process_cpu_ns()).map(|(a, b)| (b - a) * 1e-9);
        (wall, cpu, rusage_cpu_s() - used)
    };
    for r in RUNS {
        for _ in 0..10 {
            run(r);
        }
    }
    let mut wall = [const { Vec::new() }; 4];
    let mut cpu = [const { Vec::new() }; 4];
    let mut tails = Vec::with_capacity(rounds);
    // The two-thread runs' CPU time over their wall time (getrusage): how many of the two
    // cores the run kept busy.
    let mut busy = Vec::with_capacity(rounds);
    for round in 0..rounds {
        let mut order = RUNS;
        if round % 2 == 1 {
            order.reverse();
        }
        for r in order {
            let (w, c, used) = run(r);
            let ends = std::mem::take(&mut *finished.lock().expect("finish times"));
            if r == Run::TwoThreads {
                tails.push(tail(&ends));
                if used.is_finite() {
                    busy.push(used / w);
                }
            }
            wall[r as usize].push(w);
            cpu[r as usize].extend(c);
        }
    }
    let ratio = |a: usize, b: usize| -> Vec<f64> {
        wall[a].iter().zip(&wall[b]).map(|(x, y)| x / y).collect()
    };
    let one_thread = Run::OneThread as usize;
    let (mut speed_up, mut left, mut independent_ratio) = (
        ratio(one_thread, Run::TwoThreads as usize),
        ratio(one_thread, Run::Unpinned as usize),
        ratio(one_thread, Run::Independent as usize),
    );

    println!(
        "sweep of {points} points (the TBM mission), {rounds} rounds, each round every run once"
    );
    println!(
        "{:<27} {:>12} {:>22} {:>14} {:>10}",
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
            "{:<27} {:>9.2} ms {:>10.2}-{:.2} ms {:>14.0} {:>10}",
            r.label(),
            m * 1e3,
            q1 * 1e3,
            q3 * 1e3,
            points as f64 / m,
            cpu_median
        );
    }
    let [s1, s, s3] = quartiles(&mut speed_up);
    let [u1, u, u3] = quartiles(&mut left);
    let [c1, c, c3] = quartiles(&mut independent_ratio);
    println!(
        "two-thread speed-up, the median of each round's ratio: {s:.3}x (quartiles {s1:.3}-{s3:.3})"
    );
    println!("left to the kernel's placement: {u:.3}x (quartiles {u1:.3}-{u3:.3})");
    if busy.len() == rounds {
        let [b1, b, b3] = quartiles(&mut busy);
        println!(
            "two threads: CPU time over wall time (getrusage, the process's own accounting): {b:.3} (quartiles {b1:.3}-{b3:.3}; 2 is both cores busy throughout)"
        );
    }
    let [t1, t, t3] = quartiles(&mut tails);
    println!(
        "two threads: the first to run out of points waits {:.3} ms for the other (quartiles {:.3}-{:.3})",
        t * 1e3,
        t1 * 1e3,
        t3 * 1e3
    );
    println!(
        "two independent threads (a static split, nothing shared): {c:.3}x (quartiles {c1:.3}-{c3:.3})"
    );
}
