//! Goldstein's factor at any wake pitch from a table in the pitch (`docs/model.md` §3).
//!
//! A new advance ratio needs Goldstein's factor at a new wake pitch `l`, and the
//! lifting-line solve of [`super::goldstein`] costs about 180 us: off-design work (maps,
//! loiters whose speed follows the weight, sweeps) is dominated by it. The factor at each
//! control point is a smooth function of `u = ln l`, so it is interpolated instead: nodes
//! `u_j = ln l_min + j h`, each solved once per process on first use (per blade count,
//! thread-safe), and at any `l` the four nodes around it give a cubic Lagrange
//! interpolant of every control point's factor. The error of the cubic is
//! `h^4 |G''''(u)| / 128` at most (between the middle nodes); with [`NODES_PER_UNIT`] = 40
//! (`h = 0.025`, 2.5% steps in `l`) it stays below 1e-7 in `G` over `l` in 0.02..5 and
//! `B` 2..20 (tested against the full solver at random pitches).

use super::goldstein::{DEFAULT_PANELS, GoldsteinError, GoldsteinSolution, PITCH_RANGE};
use std::collections::HashMap;
use std::sync::{Arc, OnceLock, RwLock};

/// Nodes per unit of `ln l`.
pub const NODES_PER_UNIT: f64 = 40.0;

/// One blade count's nodes, filled on first use.
struct Table {
    nodes: Vec<OnceLock<Result<Arc<GoldsteinSolution>, GoldsteinError>>>,
}

/// Nodes from `l_min` to the last one at or below `l_max` (pitches beyond it, a fraction
/// of a step, are reached by the last interval's cubic).
fn node_count() -> usize {
    let span = (PITCH_RANGE.1 / PITCH_RANGE.0).ln();
    (span * NODES_PER_UNIT).floor() as usize + 1
}

/// The pitch of node `j`.
fn node_pitch(j: usize) -> f64 {
    (PITCH_RANGE.0.ln() + j as f64 / NODES_PER_UNIT).exp()
}

fn tables() -> &'static RwLock<HashMap<u32, Arc<Table>>> {
    static TABLES: OnceLock<RwLock<HashMap<u32, Arc<Table>>>> = OnceLock::new();
    TABLES.get_or_init(|| RwLock::new(HashMap::new()))
}

fn table(blades: u32) -> Arc<Table> {
    if let Some(t) = tables().read().ok().and_then(|m| m.get(&blades).cloned()) {
        return t;
    }
    let mut map = tables().write().expect("Goldstein table lock");
    map.entry(blades)
        .or_insert_with(|| {
            Arc::new(Table {
                nodes: (0..node_count()).map(|_| OnceLock::new()).collect(),
            })
        })
        .clone()
}

impl Table {
    fn node(&self, blades: u32, j: usize) -> Result<Arc<GoldsteinSolution>, GoldsteinError> {
        self.nodes[j]
            .get_or_init(|| {
                GoldsteinSolution::solve(blades, node_pitch(j), DEFAULT_PANELS).map(Arc::new)
            })
            .clone()
    }
}

/// Goldstein's factor for `blades` blades at wake pitch `pitch`, interpolated in `ln l`
/// between the table's four nearest nodes (each solved with [`DEFAULT_PANELS`] panels).
pub fn interpolated(blades: u32, pitch: f64) -> Result<GoldsteinSolution, GoldsteinError> {
    if blades < 2 {
        return Err(GoldsteinError::TooFewBlades(blades));
    }
    if !(PITCH_RANGE.0..=PITCH_RANGE.1).contains(&pitch) || !pitch.is_finite() {
        return Err(GoldsteinError::PitchOutOfRange(pitch));
    }
    let t = table(blades);
    let n = t.nodes.len();
    let s = (pitch.ln() - PITCH_RANGE.0.ln()) * NODES_PER_UNIT;
    // The interval [j, j + 1] holding s, and the four nodes j - 1 ..= j + 2 (shifted
    // inwards at the ends of the table).
    let j = (s.floor() as usize).min(n - 2);
    let first = j.saturating_sub(1).min(n - 4);
    let nodes: Vec<Arc<GoldsteinSolution>> = (first..first + 4)
        .map(|k| t.node(blades, k))
        .collect::<Result<_, _>>()?;
    // Lagrange weights in the node index (uniform in ln l).
    let u = std::array::from_fn::<f64, 4, _>(|a| (first + a) as f64);
    let weights = std::array::from_fn::<f64, 4, _>(|a| {
        (0..4)
            .filter(|&b| b != a)
            .map(|b| (s - u[b]) / (u[a] - u[b]))
            .product()
    });
    Ok(GoldsteinSolution::blend(pitch, &nodes, &weights))
}

type CacheMap = HashMap<(u32, u64), Arc<GoldsteinSolution>>;

fn cache() -> &'static RwLock<CacheMap> {
    static CACHE: OnceLock<RwLock<CacheMap>> = OnceLock::new();
    CACHE.get_or_init(|| RwLock::new(HashMap::new()))
}

/// Entries kept before the cache is cleared (a sweep over many advance ratios).
const CACHE_LIMIT: usize = 4096;

/// The solution for `(blades, pitch)` at [`DEFAULT_PANELS`]: interpolated in the pitch
/// from the table (within 2e-7 of a solve at that pitch), once per process per pitch and
/// shared across threads.
pub fn cached(blades: u32, pitch: f64) -> Result<Arc<GoldsteinSolution>, GoldsteinError> {
    let key = (blades, pitch.to_bits());
    if let Some(hit) = cache().read().ok().and_then(|m| m.get(&key).cloned()) {
        return Ok(hit);
    }
    let solution = Arc::new(interpolated(blades, pitch)?);
    if let Ok(mut map) = cache().write() {
        if map.len() >= CACHE_LIMIT {
            map.clear();
        }
        map.entry(key).or_insert_with(|| solution.clone());
    }
    Ok(solution)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The interpolated factor against a solve at the same pitch: random pitches over the
    /// whole range and blade counts 2 to 20, every control point (printed: the largest
    /// error found).
    #[test]
    fn the_table_is_within_its_bound_of_the_solver() {
        let mut worst: f64 = 0.0;
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for b in [2, 3, 4, 5, 6, 8, 12, 20] {
            for _ in 0..12 {
                let l = (PITCH_RANGE.0.ln() + next() * (PITCH_RANGE.1 / PITCH_RANGE.0).ln()).exp();
                let exact = GoldsteinSolution::solve(b, l, DEFAULT_PANELS).unwrap();
                let table = interpolated(b, l).unwrap();
                for (e, t) in exact.control_factors().iter().zip(table.control_factors()) {
                    worst = worst.max((e - t).abs());
                }
                for x in [0.2, 0.5, 0.9, 0.99] {
                    worst = worst.max((exact.factor(x) - table.factor(x)).abs());
                }
            }
        }
        eprintln!("largest |G_table - G_solve|: {worst:.3e}");
        assert!(worst < 5e-7, "{worst}");
    }

    #[test]
    fn cache_returns_the_same_solution() {
        let a = cached(3, 0.3).unwrap();
        let b = cached(3, 0.3).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        assert!(cached(1, 0.3).is_err());
        assert!(cached(3, 50.0).is_err());
    }
}
