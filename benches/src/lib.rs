//! Shared set-ups of `proptrade`'s benchmarks (see `benches/`): the sweep that both the
//! criterion throughput benchmark and the two-thread scaling measurement run.

use proptrade::sweep;
use std::path::{Path, PathBuf};

/// The bundled TBM 850 mission (loiter and dash), which the mission benchmarks run.
pub fn tbm_mission_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/tbm850-loiter-dash.toml")
}

/// The 40-point sweep of the TBM mission that issue 19's throughput and speed-up targets
/// are set on: the dash speed 220-320 kt in 10 values by the loiter's duration 1-6 h in 4.
pub fn sweep_40_points() -> (sweep::Template, Vec<sweep::Vary>) {
    let template = sweep::Template::load(&tbm_mission_path()).expect("the bundled mission loads");
    let names = template.segment_names();
    let varies = ["dash.speed=220kt..320kt:10", "loiter.duration=1h..6h:4"]
        .iter()
        .map(|v| sweep::parse_vary(v, &names, &[]).expect("a valid --vary"))
        .collect();
    (template, varies)
}
