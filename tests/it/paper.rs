//! The paper's single-condition results (Tables 2-3, Figs. 3, 6 as the text describes
//! them), through the library and through `proptrade paper`.

use crate::common::{beech, beech_path, model, read_csv, reference_data, root, run_in, table2};
use proptrade::aero::strip::ModelOptions;
use proptrade::optimize::{self, Objective};

#[test]
fn table3_within_two_percent() {
    // Calibration check, not an independent one: the bundled blade's hub ratio and Cd_min
    // (which the paper does not give) were fitted to Table 3 (reports/paper/paper.md).
    // It guards the calibration against model changes.
    let (_, rows) = read_csv(&reference_data("paper/table3_unconstrained.csv"));
    for ((name, j, rpm, alt, _), row) in table2().into_iter().zip(rows) {
        assert_eq!(name, row[0]);
        let m = model(&beech(), j, rpm, alt, ModelOptions::default());
        let d = optimize::optimize(&m, Objective::MaxEfficiency).unwrap();
        let c = d.coefficients;
        for (ours, theirs) in [(c.ct, &row[1]), (c.cp, &row[2]), (c.efficiency(j), &row[3])] {
            let theirs: f64 = theirs.parse().unwrap();
            assert!(
                (ours / theirs - 1.0).abs() < 0.02,
                "{name}: {ours} vs {theirs}"
            );
        }
    }
}

#[test]
fn twist_is_as_the_text_describes() {
    // Figs. 3 and 6: 40 to 45 deg of total twist (we allow 38-46: the paper reads it off a
    // plot); inboard of 0.4R the constrained climb blade has about 17 deg of twist and
    // cruise about 13 deg (+-2 deg); the constrained optimum is always less efficient.
    for (name, j, rpm, alt, cp0) in table2() {
        let m = model(&beech(), j, rpm, alt, ModelOptions::default());
        let free = optimize::optimize(&m, Objective::MaxEfficiency).unwrap();
        let con = optimize::optimize(
            &m,
            Objective::MaxThrust {
                power_coefficient: cp0,
            },
        )
        .unwrap();
        for d in [&free, &con] {
            let total = (d.blade.beta_hub - d.blade.beta_tip).to_degrees();
            assert!(
                (38.0..=46.0).contains(&total),
                "{name}: total twist {total}"
            );
        }
        assert!(con.coefficients.efficiency(j) < free.coefficients.efficiency(j));
        let s04 = m.station_at(0.4).unwrap();
        let lambda = con.multiplier;
        let cl = optimize::euler_lagrange::optimal_lift(&s04, lambda, None).unwrap();
        let inboard = (con.blade.beta_hub - s04.blade_angle_at_lift(cl)).to_degrees();
        let expected = match name.as_str() {
            "climb" => Some(17.0),
            "cruise" => Some(13.0),
            _ => None,
        };
        if let Some(e) = expected {
            assert!(
                (inboard - e).abs() < 2.0,
                "{name}: inboard twist {inboard} vs about {e}"
            );
        }
    }
}

/// `proptrade paper` needs nothing beside the binary: run from a folder that holds no
/// repository files, with the bundled tables and with `--data` pointing at a copy of them.
#[test]
fn paper_command_writes_the_report() {
    let dir = tempfile::tempdir().unwrap();
    let beech = beech_path();
    let bundled = dir.path().join("bundled");
    let o = run_in(
        dir.path(),
        &["paper", beech.to_str().unwrap(), "--out", "bundled"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "paper.md",
        "table3_unconstrained.csv",
        "table3_unconstrained.parquet",
        "constrained.md",
        "fig3_twist_unconstrained.svg",
        "fig5_pitch_vs_multiplier.svg",
        "fig6_twist_constrained.svg",
        "lock_multiplier.csv",
    ] {
        assert!(bundled.join(f).exists(), "{f} missing");
    }
    let md = std::fs::read_to_string(bundled.join("paper.md")).unwrap();
    assert!(md.contains("hub_ratio = 0.2") && md.contains("Table 3"));
    // The terminal says what was compared (issue 22, item 16): each condition's Table 3
    // deviations, as the report gives them, and the worst one against its aim.
    let said = String::from_utf8_lossy(&o.stdout);
    for line in md
        .lines()
        .filter(|l| l.starts_with("- ") && l.contains(": CT "))
    {
        // "- takeoff: CT -0.86%, CP -0.99%, efficiency +0.11%; lambda = ..."
        let (name, rest) = line[2..].split_once(": ").unwrap();
        let figures = rest.split(';').next().unwrap();
        assert!(
            said.contains(&format!("{name}: Table 3 {figures}")),
            "{name}: '{figures}' not in\n{said}"
        );
    }
    assert!(said.contains("largest Table 3 deviation"), "{said}");

    // --data reads the same tables from a folder: the same report.
    let data = root().join("data/paper");
    let o = run_in(
        dir.path(),
        &[
            "paper",
            beech.to_str().unwrap(),
            "--data",
            data.to_str().unwrap(),
            "--out",
            "folder",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let from_folder = std::fs::read_to_string(dir.path().join("folder/paper.md")).unwrap();
    assert_eq!(md, from_folder);

    // A --data folder without the tables is an input error naming the file.
    let o = run_in(
        dir.path(),
        &[
            "paper",
            beech.to_str().unwrap(),
            "--data",
            ".",
            "--out",
            "x",
        ],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("table2_beech1900d_conditions.csv"));
}
