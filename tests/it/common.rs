//! Helpers shared by the integration tests.

use proptrade::aero::strip::{Condition, ModelOptions, StripModel};
use proptrade::propeller::{Propeller, TableCurve, TableData};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A reference file of the repository's `data/` folder, e.g. `paper/table3_unconstrained.csv`.
pub fn reference_data(name: &str) -> PathBuf {
    root().join("data").join(name)
}

/// The bundled Beech 1900D propeller file.
/// The bundled TBM 850 loiter-dash mission, as a command-line argument.
pub fn tbm_mission() -> String {
    root()
        .join("missions/tbm850-loiter-dash.toml")
        .to_str()
        .unwrap()
        .to_string()
}

pub fn beech_path() -> PathBuf {
    root().join("missions/props/beech1900d.toml")
}

pub fn beech() -> Propeller {
    Propeller::load(&beech_path()).expect("bundled propeller loads")
}

/// Reads a CSV of `data/` (lines starting with '#' are comments) as header + rows.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).expect("reference data");
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (header, rows)
}

/// The Table 2 conditions of the paper: (name, J, rpm, altitude m, CP0).
pub fn table2() -> Vec<(String, f64, f64, f64, f64)> {
    let (_, rows) = read_csv(&reference_data("paper/table2_beech1900d_conditions.csv"));
    rows.iter()
        .map(|r| {
            (
                r[0].clone(),
                r[1].parse().unwrap(),
                r[2].parse().unwrap(),
                r[3].parse::<f64>().unwrap() * 0.3048,
                r[4].parse().unwrap(),
            )
        })
        .collect()
}

pub fn model(
    propeller: &Propeller,
    j: f64,
    rpm: f64,
    altitude: f64,
    options: ModelOptions,
) -> StripModel {
    let cond = Condition::new(j, rpm, altitude).unwrap();
    StripModel::new(propeller, &cond, &options).unwrap()
}

/// Runs the binary with `args` from the repository root.
pub fn run<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> Output {
    run_in(&root(), args)
}

/// Runs the binary with `args` from the folder `cwd`.
pub fn run_in<S: AsRef<std::ffi::OsStr>>(cwd: &Path, args: &[S]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_proptrade"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("binary runs")
}

/// Runs the binary and parses its JSON output; panics with stderr on failure.
pub fn run_json<S: AsRef<std::ffi::OsStr> + std::fmt::Debug>(args: &[S]) -> serde_json::Value {
    let out = run(args);
    assert!(
        out.status.success(),
        "proptrade {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON output")
}

/// A field of a JSON object as f64.
pub fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

/// A mission file with text `text` in a fresh temporary folder, with the bundled TBM
/// propeller beside it (`props/tbm850.toml`), as the bundled mission refers to it.
pub fn mission_in_tempdir(text: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("props")).unwrap();
    std::fs::copy(
        root().join("missions/props/tbm850.toml"),
        dir.path().join("props/tbm850.toml"),
    )
    .unwrap();
    let path = dir.path().join("m.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

/// `analyze FILE` at the condition of a mission's segment (`seg`: a JSON `segments` row),
/// with `extra` arguments (a re-pitch), parsed from its JSON.
pub fn analyze_at_segment(
    file: &Path,
    seg: &serde_json::Value,
    extra: &[&str],
) -> serde_json::Value {
    let (j, rpm, altitude) = (
        format!("{}", num(seg, "advance_ratio")),
        format!("{}", num(seg, "rpm")),
        format!("{} m", num(seg, "altitude_m")),
    );
    // The segment's own wake model (the mission's).
    let wake = seg["wake"].as_str().expect("a segment states its wake");
    let mut args = vec![
        "analyze",
        file.to_str().unwrap(),
        "-J",
        &j,
        "--rpm",
        &rpm,
        "--altitude",
        &altitude,
        "--wake",
        wake,
        "--format",
        "json",
    ];
    args.extend_from_slice(extra);
    run_json(&args)
}

/// A section table's curve at Reynolds number `reynolds` (one of its files, to within 1).
pub fn curve_at(data: &TableData, reynolds: f64) -> &TableCurve {
    let k = data
        .reynolds
        .iter()
        .position(|&r| (r - reynolds).abs() < 1.0)
        .unwrap_or_else(|| panic!("a file at Re {reynolds:e}"));
    &data.curves[k]
}

/// The index of a curve's least drag among `range`.
pub fn least_drag(c: &TableCurve, range: std::ops::RangeInclusive<usize>) -> usize {
    range.min_by(|&a, &b| c.cd[a].total_cmp(&c.cd[b])).unwrap()
}

/// `mission MISSION --format json --out DIR` into a fresh temporary folder: the folder (kept
/// alive by the first value), `DIR` and the JSON.
pub fn mission_with_out(mission: &Path) -> (tempfile::TempDir, PathBuf, serde_json::Value) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let json = run_json(&[
        "mission",
        mission.to_str().unwrap(),
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ]);
    (dir, out, json)
}

/// The bundled Beech mission flown with another propeller file (`props/...`), and in the
/// wake `wake` where given.
pub fn beech_mission_with(prop: &str, wake: Option<&str>) -> proptrade::mission::Mission {
    let text =
        std::fs::read_to_string(root().join("missions/beech1900d-takeoff-climb-cruise.toml"))
            .unwrap();
    let mut edited = text.replace("props/beech1900d.toml", prop);
    assert_ne!(edited, text);
    if let Some(w) = wake {
        edited = edited.replace("wake = \"light\"", &format!("wake = \"{w}\""));
    }
    let table: toml::Table = edited.parse().unwrap();
    proptrade::mission::file::from_table(&table, &root().join("missions"), "m").unwrap()
}

/// The bundled ISR patrol's text without its take-off segment: for the tests of what
/// comes after the run (their figures were set on the patrol before it took off, and they
/// index its segments from the climb) and of the light wake, which cannot fly from rest.
pub fn isr_patrol_without_takeoff() -> String {
    let text = std::fs::read_to_string(root().join("missions/tbm850-isr-patrol.toml")).unwrap();
    let start = text
        .find("# Take-off from a sea-level field")
        .expect("the patrol's take-off");
    let end = text
        .find("[[segment]]\nname = \"climb\"")
        .expect("the patrol's climb");
    format!("{}{}", &text[..start], &text[end..])
}
