//! The committed reference outputs under reports/ are what the current code produces:
//! each is regenerated into a temporary folder and compared file by file (text files:
//! CSV, Markdown, SVG). Words must match exactly and numbers to 1e-5 relative: a real
//! change of the model moves them far more, while the last bits of libm's transcendental
//! functions, which may differ between processors, do not. When this fails, run
//! scripts/reproduce.sh and commit.

use crate::common::{root, run};
use std::path::Path;

/// Splits text into words and numbers.
fn tokens(text: &str) -> Vec<&str> {
    text.split(|c: char| c.is_whitespace() || ",|\"<>=():;#*`![]{}/".contains(c))
        .filter(|t| !t.is_empty())
        .collect()
}

/// Compares two texts: equal words, and numbers within 1e-5 relative (1e-12 absolute).
fn same(fresh: &str, old: &str) -> Result<(), String> {
    let (a, b) = (tokens(fresh), tokens(old));
    if a.len() != b.len() {
        return Err(format!("{} tokens against {}", a.len(), b.len()));
    }
    for (x, y) in a.iter().zip(&b) {
        match (x.parse::<f64>(), y.parse::<f64>()) {
            (Ok(u), Ok(v)) => {
                if (u - v).abs() > 1e-5 * u.abs().max(v.abs()) + 1e-12 {
                    return Err(format!("{x} against {y}"));
                }
            }
            _ if x == y => {}
            _ => return Err(format!("'{x}' against '{y}'")),
        }
    }
    Ok(())
}

fn assert_fresh(args: &[&str], committed: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut full: Vec<&str> = args.to_vec();
    full.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = run(&full);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let committed = root().join(committed);
    let mut compared = 0;
    for entry in std::fs::read_dir(&out).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if !["csv", "md", "svg"].iter().any(|e| name.ends_with(e)) {
            continue;
        }
        let fresh = std::fs::read_to_string(&path).unwrap();
        let old = std::fs::read_to_string(committed.join(&name)).unwrap_or_else(|_| {
            panic!(
                "{} has no {name}: run scripts/reproduce.sh",
                committed.display()
            )
        });
        if let Err(why) = same(&fresh, &old) {
            panic!(
                "{}/{name} is stale ({why}): run scripts/reproduce.sh and commit",
                committed.display()
            );
        }
        compared += 1;
    }
    assert!(compared >= 5);
    // Both ways: a committed output the fresh run no longer writes has vanished.
    for entry in std::fs::read_dir(&committed).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().to_string();
        assert!(
            out.join(&name).exists(),
            "{}/{name} is committed but no longer written: run scripts/reproduce.sh",
            committed.display()
        );
    }
    assert!(
        Path::new(&committed)
            .join(if committed.ends_with("paper") {
                "paper.md"
            } else {
                "report.md"
            })
            .exists()
    );
}

/// The authorities of the TBM missions' committed authority curves (scripts/reproduce.sh).
const AUTHORITY: &str = "0.5,1,2,4,8";

#[test]
fn tbm850_report_is_fresh() {
    let m = root().join("missions/tbm850-loiter-dash.toml");
    assert_fresh(
        &["mission", m.to_str().unwrap(), "--authority", AUTHORITY],
        "reports/tbm850-loiter-dash",
    );
}

#[test]
fn beech_report_is_fresh() {
    let m = root().join("missions/beech1900d-takeoff-climb-cruise.toml");
    assert_fresh(
        &["mission", m.to_str().unwrap()],
        "reports/beech1900d-takeoff-climb-cruise",
    );
}

#[test]
fn beech_field_report_is_fresh() {
    let m = root().join("missions/beech1900d-field.toml");
    assert_fresh(
        &["mission", m.to_str().unwrap()],
        "reports/beech1900d-field",
    );
}

#[test]
fn isr_patrol_report_is_fresh() {
    let m = root().join("missions/tbm850-isr-patrol.toml");
    assert_fresh(
        &["mission", m.to_str().unwrap(), "--authority", AUTHORITY],
        "reports/tbm850-isr-patrol",
    );
}

#[test]
fn paper_report_is_fresh() {
    let p = root().join("missions/props/beech1900d.toml");
    assert_fresh(&["paper", p.to_str().unwrap()], "reports/paper");
}
