//! The committed reference outputs under reports/ are what the current code produces:
//! each is regenerated into a temporary folder and compared file by file (text files:
//! CSV, Markdown, SVG). When this fails, run scripts/reproduce.sh and commit.

use crate::common::{root, run};
use std::path::Path;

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
        assert!(
            fresh == old,
            "{}/{name} is stale: run scripts/reproduce.sh and commit",
            committed.display()
        );
        compared += 1;
    }
    assert!(compared >= 5);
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

#[test]
fn tbm850_report_is_fresh() {
    let m = root().join("missions/tbm850-loiter-dash.toml");
    assert_fresh(
        &["mission", m.to_str().unwrap()],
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
fn paper_report_is_fresh() {
    let p = root().join("missions/props/beech1900d.toml");
    let data = root().join("../shared/data");
    assert_fresh(
        &[
            "paper",
            p.to_str().unwrap(),
            "--data",
            data.to_str().unwrap(),
        ],
        "reports/paper",
    );
}
