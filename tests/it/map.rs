//! `proptrade map` (issue 14): the off-design map of a blade, against the paper's numbers
//! and physical limits, and its files.

use crate::common::*;

fn tbm() -> String {
    root()
        .join("missions/props/tbm850.toml")
        .to_str()
        .unwrap()
        .to_string()
}

/// The bundled TBM blade is the paper's dash optimum (850 hp at 300 kt, sea level, 2000
/// rpm): its map at the file's pitch passes through the paper's dash point, CP 0.2118 at
/// J 2.00 (Table 5, read from data/paper), and CT there equals Table 5's within 1%, in the
/// paper's light-loading wake.
#[test]
fn the_map_passes_through_the_papers_dash_point() {
    let (header, rows) = read_csv(&reference_data("paper/table5_loiter_dash.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let dash = rows.iter().find(|r| r[0] == "dash").unwrap();
    let (j, cp, ct) = (
        dash[col("J")].parse::<f64>().unwrap(),
        dash[col("CP")].parse::<f64>().unwrap(),
        dash[col("CT")].parse::<f64>().unwrap(),
    );
    let v = run_json(&[
        "map",
        &tbm(),
        "-J",
        &format!("{j}..{j}:1"),
        "--rpm",
        "2000",
        "--wake",
        "light",
        "--format",
        "json",
    ]);
    let p = &v["points"][0];
    // The file's blade is read off the optimum at 10 stations: 1% on CP (the earlier
    // test of the bundled blade finds 0.2%), 1% on CT (the paper rounds CT to 3 digits).
    assert!((num(p, "cp") / cp - 1.0).abs() < 0.01, "{p}");
    assert!((num(p, "ct") / ct - 1.0).abs() < 0.01, "{p}");
    assert_eq!(p["regime"], "propulsive");
}

/// Physical shape of every line: efficiency in (0, 1) where propulsive and null elsewhere;
/// CT falls with J beyond the efficiency peak (below it, the quartic polar without stall
/// lets CT rise at a fine pitch); a coarser pitch windmills at a higher J.
#[test]
fn every_line_of_the_map_is_physical() {
    let v = run_json(&[
        "map",
        &tbm(),
        "-J",
        "0.2..3.0:29",
        "--pitch-range",
        "20deg..50deg:4",
        "--rpm",
        "2000",
        "--format",
        "json",
    ]);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 4 * 29);
    let mut last_propulsive_j = Vec::new();
    for line in points.chunks(29) {
        let mut last = 0.0;
        let peak = (0..line.len())
            .max_by(|&a, &b| {
                let eta = |k: usize| line[k]["efficiency"].as_f64().unwrap_or(-1.0);
                eta(a).total_cmp(&eta(b))
            })
            .unwrap();
        for pair in line[peak..].windows(2) {
            assert!(num(&pair[1], "ct") < num(&pair[0], "ct"), "{pair:?}");
        }
        for p in line {
            match p["efficiency"].as_f64() {
                Some(eta) => {
                    assert!(eta > 0.0 && eta < 1.0, "{p}");
                    assert_eq!(p["regime"], "propulsive");
                    last = num(p, "advance_ratio");
                }
                None => assert_ne!(p["regime"], "propulsive"),
            }
        }
        last_propulsive_j.push(last);
    }
    for w in last_propulsive_j.windows(2) {
        assert!(w[1] > w[0], "{last_propulsive_j:?}");
    }
}

#[test]
fn map_writes_tables_and_plots_and_refuses_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("map");
    let o = run(&[
        "map",
        &tbm(),
        "--speed",
        "100kt..300kt:5",
        "--pitch",
        "35 deg",
        "--pitch",
        "45 deg",
        "--rpm",
        "2000",
        "--altitude",
        "10000 ft",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "map.csv",
        "map.parquet",
        "map.md",
        "map_efficiency.svg",
        "map_ct.svg",
        "map_cp.svg",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(out.join("map.csv")).unwrap();
    assert!(csv.starts_with(
        "rpm,altitude_m,advance_ratio,speed_kt,beta75_deg,ct,cp,efficiency,figure_of_merit,thrust_n,power_kw,regime,tip_mach"
    ));
    assert_eq!(csv.lines().count(), 1 + 10);
    let svg = std::fs::read_to_string(out.join("map_efficiency.svg")).unwrap();
    assert!(svg.contains("beta_0.75 = 35 deg") && svg.contains("beta_0.75 = 45 deg"));
    for (args, field) in [
        (vec!["--rpm", "2000"], "--advance-ratio"),
        (vec!["-J", "0.5..1:0", "--rpm", "2000"], "COUNT"),
        (
            vec!["--advance-ratio=-0.5..1:3", "--rpm", "2000"],
            "zero (static) or positive",
        ),
        (
            vec!["-J", "0..1:3", "--rpm", "2000", "--wake", "light"],
            "light wake",
        ),
        (
            vec!["-J", "0.5..1:3", "--rpm", "2000", "--pitch", "95 deg"],
            "90 deg",
        ),
        (vec!["-J", "0.5..1:3", "--rpm", "-5"], "--rpm"),
    ] {
        let mut full = vec!["map".to_string(), tbm()];
        full.extend(args.iter().map(|s| s.to_string()));
        let o = run(&full);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(field), "{args:?}: {e}");
    }
}

/// `mission --out` maps every designed blade and the best fixed blade, each segment's
/// operating point marked.
#[test]
fn mission_out_maps_every_blade() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m");
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let o = run(&[
        "mission",
        m.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    for blade in ["dash", "loiter", "best-fixed"] {
        for q in ["efficiency", "ct", "cp"] {
            let svg = std::fs::read_to_string(out.join(format!("maps/{blade}_{q}.svg"))).unwrap();
            // Both segments are marked (their names as text) where the blade flies them.
            assert!(svg.contains("\nloiter\n"), "{blade} {q}");
        }
        assert!(out.join(format!("maps/{blade}.csv")).is_file());
    }
}

/// The map on the Beech blade agrees with `analyze` at each (J, pitch) to 1e-9, and no
/// pitch line's peak efficiency beats `optimize --max-efficiency` at that J (the optimum
/// twist for that condition is the best any blade can do there).
#[test]
fn the_map_is_analyze_at_each_point_and_below_the_optimum() {
    let prop = beech_path();
    let p = prop.to_str().unwrap();
    let v = run_json(&[
        "map",
        p,
        "-J",
        "0.6..2.2:5",
        "--pitch",
        "30 deg",
        "--pitch",
        "45 deg",
        "--rpm",
        "1700",
        "--format",
        "json",
    ]);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 10);
    for q in points {
        let (j, pitch) = (num(q, "advance_ratio"), num(q, "beta75_deg"));
        let a = run_json(&[
            "analyze",
            p,
            "-J",
            &format!("{j:?}"),
            "--rpm",
            "1700",
            "--pitch",
            &format!("{pitch:?} deg"),
            "--format",
            "json",
        ]);
        for key in ["ct", "cp"] {
            assert!(
                (num(q, key) - num(&a, key)).abs() <= 1e-9 * num(&a, key).abs().max(1e-3),
                "J {j} pitch {pitch} {key}: map {} analyze {}",
                num(q, key),
                num(&a, key)
            );
        }
    }
    for line in points.chunks(5) {
        let Some(peak) = line
            .iter()
            .filter(|q| q["efficiency"].is_number())
            .max_by(|a, b| num(a, "efficiency").total_cmp(&num(b, "efficiency")))
        else {
            continue;
        };
        let j = num(peak, "advance_ratio");
        let o = run_json(&[
            "optimize",
            p,
            "-J",
            &format!("{j:?}"),
            "--rpm",
            "1700",
            "--max-efficiency",
            "--format",
            "json",
        ]);
        assert!(
            num(peak, "efficiency") <= num(&o, "efficiency") + 1e-9,
            "J {j}: map {} above the optimum {}",
            num(peak, "efficiency"),
            num(&o, "efficiency")
        );
    }
}

/// Issue 22, item 12: on every committed mission report's maps, every blade flown at every
/// segment lies on a line of its map: some row of `maps/BLADE.csv` at the blade's pitch
/// there (1e-9 deg) has the segment's CT and efficiency (1e-9 relative: the same analysis at
/// the same condition), because each line is drawn at its segments' own rpm and altitude
/// and their advance ratios are on the grid. (The reports are checked to be fresh by
/// `reports::*_report_is_fresh`.)
#[test]
fn every_marked_point_lies_on_its_curve() {
    use crate::common::{read_csv, root};
    let mut checked = 0;
    for report in [
        "beech1900d-takeoff-climb-cruise",
        "beech1900d-field",
        "tbm850-loiter-dash",
        "tbm850-isr-patrol",
    ] {
        let dir = root().join("reports").join(report);
        let (head, rows) = read_csv(&dir.join("cross.csv"));
        let col = |h: &[String], name: &str| h.iter().position(|c| c == name).unwrap();
        let (b, s, ct, eff, beta) = (
            col(&head, "blade"),
            col(&head, "segment"),
            col(&head, "ct"),
            col(&head, "efficiency"),
            col(&head, "beta75_deg"),
        );
        for r in rows.iter().filter(|r| !r[ct].is_empty()) {
            let stem: String = r[b]
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                        c
                    } else {
                        '-'
                    }
                })
                .collect();
            let (mh, map) = read_csv(&dir.join("maps").join(format!("{stem}.csv")));
            let (mct, meff, mbeta) = (
                col(&mh, "ct"),
                col(&mh, "efficiency"),
                col(&mh, "beta75_deg"),
            );
            let want: (f64, f64, f64) = (
                r[ct].parse().unwrap(),
                r[eff].parse().unwrap(),
                r[beta].parse().unwrap(),
            );
            let on_curve = map.iter().any(|m| {
                let (c, e, p): (f64, f64, f64) = (
                    m[mct].parse().unwrap(),
                    m[meff].parse().unwrap_or(f64::NAN),
                    m[mbeta].parse().unwrap(),
                );
                (p - want.2).abs() < 1e-9
                    && (c - want.0).abs() <= 1e-9 * want.0.abs()
                    && (e - want.1).abs() <= 1e-9 * want.1.abs()
            });
            assert!(
                on_curve,
                "{report}: blade {} at {} is off its map",
                r[b], r[s]
            );
            checked += 1;
        }
    }
    assert!(checked > 20, "{checked} points");
}

/// Issue 22, item 12: a supersonic tip at the map's largest advance ratio is a row with its
/// regime (`supersonic-tip`, the coefficients empty, no NaN), not the end of the whole
/// map; a map of which no point can be analysed is refused, naming the lowest such J.
#[test]
fn a_supersonic_point_is_a_row_of_the_map() {
    let beech = crate::common::beech_path();
    let p = beech.to_str().unwrap();
    let o = run(&[
        "map",
        p,
        "-J",
        "1.0..2.5:4",
        "--pitch",
        "40deg",
        "--rpm",
        "1900",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = String::from_utf8_lossy(&o.stdout);
    assert!(
        !csv.contains("NaN") && !csv.to_lowercase().contains("nan,"),
        "{csv}"
    );
    let last = csv.lines().last().unwrap();
    assert!(
        last.contains(",2.5,") && last.contains("supersonic-tip"),
        "{last}"
    );
    assert!(
        csv.lines().filter(|l| l.contains(",propulsive,")).count() >= 2,
        "{csv}"
    );
    let o = run(&[
        "map",
        p,
        "-J",
        "2.0..6.0:5",
        "--pitch",
        "40deg",
        "--rpm",
        "2000",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("at J = 2.0000") && err.contains("subsonic"),
        "{err}"
    );
}

/// Issue 22, item 12: `map --out` with several blade angles draws the engineer's carpet
/// chart, CP against J with a line per blade angle and labelled contours of efficiency.
#[test]
fn map_draws_the_carpet_chart() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m");
    let o = run(&[
        "map",
        crate::common::beech_path().to_str().unwrap(),
        "-J",
        "0.2..2.4:23",
        "--pitch-range",
        "20deg..50deg:4",
        "--rpm",
        "1500",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(out.join("map_carpet.svg")).unwrap();
    for b in ["20", "30", "40", "50"] {
        assert!(svg.contains(&format!("beta_0.75 = {b} deg")), "line {b}");
    }
    assert!(
        svg.contains("η 0.8") && svg.contains("η 0.5"),
        "contour labels"
    );
    assert!(svg.contains("power coefficient CP"));
}
