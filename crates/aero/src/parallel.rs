//! Worker threads: rayon pools whose workers are pinned one to a core when the pool takes
//! every core the process may run on.
//!
//! Left to itself, the kernel often places a rayon worker that another worker wakes on the
//! waker's own core (the scheduler's wake-affine placement, which favours a warm cache); the
//! two then share one core until the load balancer moves one of them, milliseconds later.
//! A sweep point costs about 0.3 ms, so that is several points run at half speed. On the
//! project's two-core machine the 40-point sweep took 7.0-8.9 ms (medians of three runs)
//! on a two-thread pool left to the kernel, with a quarter of its runs above 9.6-11.1 ms,
//! against 6.6-6.8 ms pinned (`cargo bench -p proptrade-bench --bench scaling`,
//! `docs/performance.md`). Since the sweep's points are one job each (`sweep::run`), a
//! worker that starts late loses less, and the difference is within the noise (-0.8% to
//! 4% in the medians of eight runs).
//!
//! A pool of fewer threads than the process's cores is not pinned: it leaves cores to
//! other work, and a pinned thread could not move away from a core that other work takes.
//! Setting the environment variable [`PIN_VARIABLE`] to `0` leaves every pool unpinned.

use rayon::{ThreadPool, ThreadPoolBuildError, ThreadPoolBuilder};

/// The environment variable that turns pinning off when set to `0`.
pub const PIN_VARIABLE: &str = "PROPTRADE_PIN";

/// The cores that the workers of a pool of `threads` threads are pinned to, in worker
/// order, given the cores the process may run on (`allowed`): all of them when the pool
/// takes every one and there are at least two, else none.
pub fn placement(threads: usize, allowed: &[usize]) -> Option<Vec<usize>> {
    (threads >= 2 && threads == allowed.len()).then(|| allowed.to_vec())
}

/// Whether pinning is on: [`PIN_VARIABLE`] is unset or anything but `0`.
fn pinning_on() -> bool {
    std::env::var(PIN_VARIABLE).map_or(true, |v| v.trim() != "0")
}

/// The cores the calling thread may run on (its affinity mask), in increasing order;
/// empty where the platform does not say.
fn allowed_cores() -> Vec<usize> {
    let mut cores: Vec<usize> = core_affinity::get_core_ids()
        .unwrap_or_default()
        .into_iter()
        .map(|c| c.id)
        .collect();
    cores.sort_unstable();
    cores
}

/// A builder of `threads` workers, pinned as [`placement`] says (when pinning is on). A
/// core a worker cannot be pinned to (the platform refuses) leaves that worker free.
fn builder(threads: usize) -> ThreadPoolBuilder {
    let cores = pinning_on()
        .then(|| placement(threads, &allowed_cores()))
        .flatten();
    let builder = ThreadPoolBuilder::new().num_threads(threads);
    match cores {
        Some(cores) => builder.start_handler(move |worker| {
            if let Some(&id) = cores.get(worker) {
                core_affinity::set_for_current(core_affinity::CoreId { id });
            }
        }),
        None => builder,
    }
}

/// A pool of `threads` workers (see the module's text).
pub fn pool(threads: usize) -> Result<ThreadPool, ThreadPoolBuildError> {
    builder(threads).build()
}

/// Rayon's global pool, pinned as [`pool`] is: as many workers as `RAYON_NUM_THREADS`
/// asks (a positive whole number, as rayon reads it), else one per core. Call it before
/// any parallel work: once the global pool exists it cannot be replaced, and the call
/// returns its error.
pub fn configure_global_pool() -> Result<(), ThreadPoolBuildError> {
    let asked = std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n > 0);
    let threads =
        asked.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    builder(threads).build_global()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rayon::prelude::*;

    /// Pinned only when the pool takes every allowed core, and at least two.
    #[test]
    fn a_pool_is_pinned_only_when_it_takes_every_core() {
        assert_eq!(placement(2, &[0, 1]), Some(vec![0, 1]));
        assert_eq!(placement(3, &[2, 5, 7]), Some(vec![2, 5, 7]));
        assert_eq!(
            placement(1, &[0]),
            None,
            "one thread has nothing to keep apart"
        );
        assert_eq!(placement(1, &[0, 1]), None);
        assert_eq!(
            placement(2, &[0, 1, 2, 3]),
            None,
            "cores left to other work"
        );
        assert_eq!(placement(4, &[0, 1]), None, "more threads than cores");
        assert_eq!(placement(2, &[]), None, "the platform does not say");
    }

    /// A pinned pool of every core runs work on all its workers and gives the same sums
    /// as a pool of one thread (pinning changes where work runs, never what it computes).
    #[test]
    fn a_pool_of_every_core_runs_its_work() {
        let cores = allowed_cores().len().max(1);
        let work = |p: &ThreadPool| {
            p.install(|| {
                (0..10_000u64)
                    .into_par_iter()
                    .map(|i| (i as f64).sqrt())
                    .collect::<Vec<_>>()
            })
        };
        let all = pool(cores).expect("a pool of every core");
        assert_eq!(all.current_num_threads(), cores);
        assert_eq!(work(&all), work(&pool(1).expect("a pool of one thread")));
    }
}
