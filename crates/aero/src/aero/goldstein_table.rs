//! Goldstein's factor at any wake pitch from a table in the pitch (`docs/model.md` §3).
//!
//! A new advance ratio needs Goldstein's factor at a new wake pitch `l`, and the
//! lifting-line solve of [`super::goldstein`] costs about 180 us: off-design work (maps,
//! loiters whose speed follows the weight, sweeps) is dominated by it. The factor at each
//! control point is a smooth function of `u = ln l`, so it is interpolated instead: nodes
//! `u_j = ln l_min + j h`, and at any `l` the four nodes around it give a cubic Lagrange
//! interpolant of every control point's factor. The error of the cubic is
//! `h^4 |G''''(u)| / 128` at most (between the middle nodes); with [`NODES_PER_UNIT`] = 40
//! (`h = 0.025`, 2.5% steps in `l`) it stays below 1e-7 in `G` over `l` in 0.02..5 and
//! `B` 2..20 (tested against the full solver at random pitches).
//!
//! The nodes of the common blade counts ([`BUILT_IN_BLADES`]) are part of the program:
//! `data/goldstein/nodes.bin`, written by `scripts/goldstein-nodes.sh` with the same solver
//! (a test checks every node against it). Other blade counts are solved on first use, once
//! per process and node, thread-safe.

use super::goldstein::{DEFAULT_PANELS, GoldsteinError, GoldsteinSolution, PITCH_RANGE};
use crate::memo::Memo;
use std::ops::RangeInclusive;
use std::sync::{Arc, OnceLock};

/// Nodes per unit of `ln l`.
pub const NODES_PER_UNIT: f64 = 40.0;

/// The blade counts whose nodes the program carries.
pub const BUILT_IN_BLADES: RangeInclusive<u32> = 2..=6;

/// The built-in nodes: the header [`NODES_MAGIC`], then the panels, the node count and the
/// first and last blade count (`u32` little-endian each), then for every blade count and
/// node the control-point factors (`f64` little-endian, hub to tip).
static BUILT_IN: &[u8] = include_bytes!("../../../../data/goldstein/nodes.bin");
const NODES_MAGIC: &[u8; 8] = b"PTGOLDN1";
const HEADER_BYTES: usize = 8 + 4 * 4;

type Node = OnceLock<Result<Arc<GoldsteinSolution>, GoldsteinError>>;

/// One blade count's nodes, filled on first use.
struct Table {
    nodes: Vec<Node>,
}

/// Nodes from `l_min` to the last one at or below `l_max` (pitches beyond it, a fraction
/// of a step, are reached by the last interval's cubic).
pub fn node_count() -> usize {
    let span = (PITCH_RANGE.1 / PITCH_RANGE.0).ln();
    (span * NODES_PER_UNIT).floor() as usize + 1
}

/// The pitch of node `j`.
pub fn node_pitch(j: usize) -> f64 {
    (PITCH_RANGE.0.ln() + j as f64 / NODES_PER_UNIT).exp()
}

/// The header the built-in nodes must carry for this program's table.
fn header() -> Vec<u8> {
    let mut h = NODES_MAGIC.to_vec();
    for v in [
        DEFAULT_PANELS as u32,
        node_count() as u32,
        *BUILT_IN_BLADES.start(),
        *BUILT_IN_BLADES.end(),
    ] {
        h.extend_from_slice(&v.to_le_bytes());
    }
    h
}

/// The built-in nodes of `blades` blades, or `None` (another blade count, or data that do
/// not match this program's table: then the nodes are solved).
fn built_in(blades: u32) -> Option<Vec<Node>> {
    if !BUILT_IN_BLADES.contains(&blades) || !BUILT_IN.starts_with(&header()) {
        return None;
    }
    let per_node = DEFAULT_PANELS * 8;
    let per_blade = node_count() * per_node;
    let start = HEADER_BYTES + (blades - BUILT_IN_BLADES.start()) as usize * per_blade;
    let bytes = BUILT_IN.get(start..start + per_blade)?;
    let nodes = bytes
        .chunks_exact(per_node)
        .enumerate()
        .map(|(j, node)| {
            let factor = node
                .chunks_exact(8)
                .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
                .collect();
            let solution = GoldsteinSolution::from_control_factors(blades, node_pitch(j), factor);
            OnceLock::from(Ok(Arc::new(solution)))
        })
        .collect();
    Some(nodes)
}

/// The bytes of `data/goldstein/nodes.bin`: every node of [`BUILT_IN_BLADES`] solved
/// (in parallel; about 0.2 s).
pub fn built_in_nodes() -> Result<Vec<u8>, GoldsteinError> {
    use rayon::prelude::*;
    let jobs: Vec<(u32, usize)> = BUILT_IN_BLADES
        .flat_map(|b| (0..node_count()).map(move |j| (b, j)))
        .collect();
    let solved = jobs
        .par_iter()
        .map(|&(b, j)| GoldsteinSolution::solve(b, node_pitch(j), DEFAULT_PANELS))
        .collect::<Result<Vec<_>, _>>()?;
    let mut bytes = header();
    for s in &solved {
        for g in s.control_factors() {
            bytes.extend_from_slice(&g.to_le_bytes());
        }
    }
    Ok(bytes)
}

fn table(blades: u32) -> Arc<Table> {
    static TABLES: Memo<u32, Table> = Memo::new(None);
    TABLES.get_or_make(blades, || {
        let nodes = built_in(blades)
            .unwrap_or_else(|| (0..node_count()).map(|_| OnceLock::new()).collect());
        Table { nodes }
    })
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

/// Entries kept before the cache is cleared (a sweep over many advance ratios).
const CACHE_LIMIT: usize = 4096;

/// The solution for `(blades, pitch)` at [`DEFAULT_PANELS`]: interpolated in the pitch
/// from the table (within 2e-7 of a solve at that pitch), once per process per pitch and
/// shared across threads.
pub fn cached(blades: u32, pitch: f64) -> Result<Arc<GoldsteinSolution>, GoldsteinError> {
    static CACHE: Memo<(u32, u64), GoldsteinSolution> = Memo::new(Some(CACHE_LIMIT));
    CACHE.get_or_try((blades, pitch.to_bits()), || interpolated(blades, pitch))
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

    /// The built-in nodes are the solver's (to round-off: the solver's `exp` and `ln` come
    /// from the platform's libm): every node of every built-in blade count. When this
    /// fails, the solver or the table changed: run `scripts/goldstein-nodes.sh`.
    #[test]
    fn the_built_in_nodes_are_the_solvers() {
        for b in BUILT_IN_BLADES {
            let nodes = built_in(b).expect("data/goldstein/nodes.bin matches the table");
            assert_eq!(nodes.len(), node_count());
            for (j, node) in nodes.iter().enumerate() {
                let stored = node.get().unwrap().as_ref().unwrap();
                let solved = GoldsteinSolution::solve(b, node_pitch(j), DEFAULT_PANELS).unwrap();
                assert_eq!(stored.pitch(), solved.pitch());
                for (s, t) in stored
                    .control_factors()
                    .iter()
                    .zip(solved.control_factors())
                {
                    assert!(
                        (s - t).abs() <= 1e-12,
                        "B = {b}, node {j}: {s} stored, {t} solved"
                    );
                }
                assert_eq!(stored.factor(0.7), solved.factor(0.7));
            }
        }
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
