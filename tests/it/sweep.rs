//! Sweeps: grid, thread independence, shards, bad specs.

use crate::common::{read_csv, root, run, tbm_mission};
use proptrade::sweep;

fn sweep_csv(extra: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let m = tbm_mission();
    let mut args = vec![
        "sweep",
        m.as_str(),
        "--vary",
        "dash.speed=240kt..300kt:4",
        "--vary",
        "loiter.duration=1h..5h:3",
    ];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.join("sweep.parquet").exists() && out.join("saving.svg").exists());
    std::fs::read_to_string(out.join("sweep.csv")).unwrap()
}

#[test]
fn identical_with_one_and_two_threads() {
    let one = sweep_csv(&["--threads", "1"]);
    let two = sweep_csv(&["--threads", "2"]);
    assert_eq!(one, two);
    assert_eq!(one.lines().count(), 1 + 12);
    assert!(one.lines().skip(1).all(|l| l.ends_with(",ok")));
}

#[test]
fn shards_recombine_to_the_full_sweep() {
    let full = sweep_csv(&[]);
    let mut header = None;
    let mut rows: Vec<(u64, String)> = Vec::new();
    for shard in ["1/3", "2/3", "3/3"] {
        let part = sweep_csv(&["--shard", shard]);
        let mut lines = part.lines();
        let h = lines.next().unwrap().to_string();
        assert_eq!(header.get_or_insert(h.clone()), &h);
        rows.extend(lines.map(|l| (l.split(',').next().unwrap().parse().unwrap(), l.to_string())));
    }
    rows.sort();
    let recombined: Vec<String> = std::iter::once(header.unwrap())
        .chain(rows.into_iter().map(|r| r.1))
        .collect();
    assert_eq!(recombined.join("\n") + "\n", full);
}

#[test]
fn grid_order_and_values() {
    let segments = vec!["dash".to_string(), "loiter".to_string()];
    let a = sweep::parse_vary("dash.speed=220kt..320kt:11", &segments, &[]).unwrap();
    assert_eq!(a.label, "dash.speed_kt");
    assert_eq!(a.values.len(), 11);
    assert!((a.shown[1] - 230.0).abs() < 1e-9);
    assert!((a.values[0] - 220.0 * 1852.0 / 3600.0).abs() < 1e-9);
    let b = sweep::parse_vary("loiter.duration=1h..6h:6", &segments, &[]).unwrap();
    let varies = [a, b];
    assert_eq!(sweep::check_grid(&varies).unwrap(), 66);
    assert_eq!(sweep::grid_size(&varies), 66);
    assert_eq!(sweep::point_at(&varies, 1), vec![0, 1]);
    assert_eq!(sweep::point_at(&varies, 6), vec![1, 0]);
    assert_eq!(sweep::point_at(&varies, 65), vec![10, 5]);
    assert_eq!(sweep::parse_shard("2/4").unwrap(), (2, 4));
    assert!(sweep::parse_shard("5/4").is_err() && sweep::parse_shard("0/4").is_err());
}

#[test]
fn bad_vary_specs_exit_2() {
    let m = tbm_mission();
    for (spec, expect) in [
        ("dsh.speed=220kt..320kt:3", "no segment or mechanism 'dsh'"),
        ("dash.sped=220kt..320kt:3", "cannot be varied"),
        ("dash.speed=220hp..320hp:3", "power"),
        ("dash.speed=220kt..320kt:0", "COUNT"),
        ("dash.speed=320kt..220kt:3", "below START"),
        ("dash.speed=220kt..320kt", "COUNT"),
        ("dash.speed", "SEGMENT.FIELD=START..END:COUNT"),
        ("loiter.speed=100kt..120kt:3", "loiter"),
    ] {
        let o = run(&["sweep", m.as_str(), "--vary", spec]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{spec}: {stderr}");
        assert!(o.stdout.is_empty());
        assert!(
            stderr.contains(expect),
            "{spec}: '{stderr}' should mention '{expect}'"
        );
    }
    let o = run(&[
        "sweep",
        m.as_str(),
        "--vary",
        "dash.speed=220kt..320kt:2",
        "--shard",
        "3/2",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn json_has_one_object_per_point() {
    let m = tbm_mission();
    let v = crate::common::run_json(&[
        "sweep",
        m.as_str(),
        "--vary",
        "loiter.duration=1h..3h:3",
        "--format",
        "json",
    ]);
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r["point"], k as u64);
        assert!(r["lost_energy_saving_percent"].is_number() && r["loiter.duration_h"].is_number());
        assert_eq!(r["status"], "ok");
        assert!(
            r["warnings"].is_array(),
            "warnings as a list: {}",
            r["warnings"]
        );
    }
    // Longer loiter, more loss for the variable-twist blade too.
    let loss = |r: &serde_json::Value| r["variable_twist_loss_kwh"].as_f64().unwrap();
    assert!(loss(&rows[0]) < loss(&rows[1]) && loss(&rows[1]) < loss(&rows[2]));
}

/// Sweeps vary what a designer trades (issue 22, case 15): the engine's rating, sfc and
/// lapse, the propeller's diameter, a cruise's distance and a climb's rate; each moves the
/// answer, a point the engine cannot fly says why, and a field that does not apply is
/// refused.
#[test]
fn sweeps_vary_the_engine_the_diameter_the_distance_and_the_climb() {
    let m = root().join("missions/tbm850-isr-patrol.toml");
    let m = m.to_str().unwrap();
    let sweep = |vary: &str| -> Vec<serde_json::Value> {
        let v = crate::common::run_json(&["sweep", m, "--vary", vary, "--format", "json"]);
        v.as_array().unwrap().clone()
    };
    let fuel = |r: &serde_json::Value| r["fuel_saving_kg"].as_f64();
    for vary in [
        "propeller.diameter=88in..94in:2",
        "outbound.distance=100nmi..300nmi:2",
        "climb.climb_rate=1000ft/min..1400ft/min:2",
        "engine.sfc=0.5lb/hp/h..0.7lb/hp/h:2",
    ] {
        let rows = sweep(vary);
        assert_eq!(rows.len(), 2, "{vary}");
        assert!(rows.iter().all(|r| r["status"] == "ok"), "{vary}: {rows:?}");
        let (a, b) = (fuel(&rows[0]).unwrap(), fuel(&rows[1]).unwrap());
        assert!((a - b).abs() > 1e-6 * a.abs(), "{vary}: {a} and {b}");
    }
    // 600 hp cannot lift the climb's 656 hp: that point has no verdict and says why.
    let rows = sweep("engine.max_power=600hp..900hp:2");
    let status = rows[0]["status"].as_str().unwrap();
    assert!(
        status.contains("600.0 hp") && status.contains("climb"),
        "{status}"
    );
    assert!(fuel(&rows[0]).is_none());
    assert_eq!(rows[1]["status"], "ok");
    // The dash is a cruise: it has no climb rate.
    let o = run(&[
        "sweep",
        m,
        "--vary",
        "dash.climb_rate=1000ft/min..2000ft/min:2",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a climb"));
}

/// A sweep's warnings column holds compact codes (issue 22, item 14), not ~500 characters
/// of text a row: `SEGMENT:kind` entries; the terminal summary of a sweep written to files
/// gives each code once, with how many points show it and its text.
#[test]
fn sweep_warnings_are_codes_with_their_text_once_in_the_summary() {
    let mission = root().join("missions/tbm850-isr-patrol.toml");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep");
    let args = [
        "sweep",
        mission.to_str().unwrap(),
        "--vary",
        "dash.speed=250kt..300kt:2",
        "--out",
        out.to_str().unwrap(),
    ];
    let run_out = run(&args);
    assert!(run_out.status.success());
    let summary = String::from_utf8_lossy(&run_out.stdout);
    let (header, rows) = read_csv(&out.join("sweep.csv"));
    let col = header.iter().position(|h| h == "warnings").unwrap();
    let mut codes = Vec::new();
    for row in &rows {
        for code in row[col].split("; ").filter(|c| !c.is_empty()) {
            let (segment, kind) = code.split_once(':').expect("SEGMENT:kind");
            assert!(!segment.is_empty() && !kind.contains(' '), "{code}");
            codes.push(code.to_string());
        }
    }
    assert!(!codes.is_empty(), "the ISR dash warns of drag divergence");
    for code in &codes {
        let lines = summary
            .lines()
            .filter(|l| l.trim_start().starts_with(code.as_str()));
        assert_eq!(lines.count(), 1, "{code} in\n{summary}");
    }
    assert!(summary.contains("Korn's drag rise"), "{summary}");
}

/// A sweep varies a mechanism's authority (`MECHANISM.limit`): each point designs that
/// mechanism alone, so its saving at each limit is what `mission --authority` reports at
/// that limit. There each limit starts from the smaller one's design, here from the best
/// fixed blade: the same optimum to the optimiser's tolerance (1e-6 of the saving, far
/// below the 10% that separates neighbouring limits). No authority saves nothing, and the
/// saving never falls as the authority grows.
#[test]
fn a_sweep_varies_a_mechanism_authority() {
    let m = tbm_mission();
    let swept = crate::common::run_json(&[
        "sweep",
        m.as_str(),
        "--vary",
        "root torsion.limit=0deg..3deg:4",
        "--format",
        "json",
    ]);
    let rows = swept.as_array().unwrap();
    assert_eq!(rows.len(), 4);
    let column = "mechanism_root torsion_saving_percent";
    let saving: Vec<f64> = rows.iter().map(|r| crate::common::num(r, column)).collect();
    assert_eq!(saving[0], 0.0, "no authority saves nothing");
    assert!(saving.windows(2).all(|w| w[1] > w[0]), "{saving:?}");
    // Only the varied mechanism is designed: the others have no columns.
    assert!(
        rows[0]
            .get("mechanism_camber flap_saving_percent")
            .is_none()
    );
    let study = crate::common::run_json(&[
        "mission",
        m.as_str(),
        "--authority",
        "1,2,3",
        "--format",
        "json",
    ]);
    for (k, limit) in [1.0, 2.0, 3.0].into_iter().enumerate() {
        let p = study["authority"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| {
                p["mechanism"] == "root torsion"
                    && (crate::common::num(p, "limit_deg") - limit).abs() < 1e-9
            })
            .unwrap();
        let want = crate::common::num(p, "saving_percent");
        let got = saving[k + 1];
        assert!(
            (got - want).abs() <= 1e-6 * want,
            "{limit} deg: sweep {got}% against --authority {want}%"
        );
    }
}

/// A mechanism's vary names the mechanism and field it cannot take, and a limit beyond the
/// reader's range is refused before any point runs.
#[test]
fn mechanism_varies_are_checked() {
    let m = tbm_mission();
    for (spec, says) in [
        (
            "flap.limit=0deg..4deg:3",
            "mechanisms: root torsion, limited twist, camber flap",
        ),
        ("root torsion.chord=0.1..0.2:2", "use one of: limit, mass"),
        (
            "root torsion.limit=40deg..45deg:2",
            "must be from 0 to 30 deg",
        ),
        ("root torsion.limit=-1deg..1deg:2", "must not be negative"),
    ] {
        let o = run(&["sweep", m.as_str(), "--vary", spec]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{spec}: {err}");
        assert!(err.contains(says), "{spec}: {err}");
    }
}

/// Issue 39, item 7: a sweep whose later values the reader refuses (a mechanism's limit up
/// to 40 deg, beyond its 30 deg range) was checked point by point, each such point a
/// failure after the study; now every value of every vary is checked before any work:
/// exit 2, nothing on stdout, the vary and the range named.
#[test]
fn a_sweep_value_out_of_range_is_refused_before_any_work() {
    let out = run(&[
        "sweep",
        &tbm_mission(),
        "--vary",
        "dash.speed=250kt..300kt:2",
        "--vary",
        "limited twist.limit=1deg..40deg:5",
        "--wake",
        "light",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(out.stdout.is_empty());
    assert!(
        err.contains("--vary limited twist.limit")
            && err.contains("30.250 deg must be from 0 to 30 deg"),
        "{err}"
    );
    // The same vary within the range runs.
    let ok = run(&[
        "sweep",
        &tbm_mission(),
        "--vary",
        "limited twist.limit=1deg..30deg:2",
        "--wake",
        "light",
    ]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
}

/// Issue 40, item 2: a sweep answers in the headline's measure. Each point carries every
/// candidate's total (fuel with an `sfc`, else shaft energy), the saving in that measure and
/// the break-even mass, and its `saving.svg` shows that saving (the lost energy of the paper
/// is `lost_energy_saving.svg`). At the bundled missions' own points the sweep's figures are
/// the `mission` command's (a different path through the program: its JSON verdict), and
/// each row's totals, saving and percent agree with each other.
#[test]
fn a_sweep_answers_in_the_headline_measure() {
    let value = |header: &[String], row: &[String], key: &str| -> f64 {
        let k = header
            .iter()
            .position(|h| h == key)
            .unwrap_or_else(|| panic!("no column {key} in {header:?}"));
        row[k].parse().unwrap()
    };
    for (mission, vary, unit, kg_or_kwh) in [
        (
            "missions/tbm850-isr-patrol.toml",
            "dash.speed=290kt..290kt:1",
            "fuel_kg",
            1.0,
        ),
        (
            "missions/tbm850-loiter-dash.toml",
            "dash.speed=300kt..300kt:1",
            "shaft_energy_kwh",
            3.6e6,
        ),
    ] {
        let m = root().join(mission);
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("s");
        let o = run(&[
            "sweep",
            m.to_str().unwrap(),
            "--vary",
            vary,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let (header, rows) = read_csv(&out.join("sweep.csv"));
        let row = &rows[0];
        let measure = unit.trim_end_matches("_kg").trim_end_matches("_kwh");
        let best = value(&header, row, &format!("best_fixed_{unit}"));
        let vt = value(&header, row, &format!("variable_twist_{unit}"));
        let saving_key = if measure == "fuel" {
            "fuel_saving_kg"
        } else {
            "shaft_energy_saving_kwh"
        };
        let saving = value(&header, row, saving_key);
        let percent = value(&header, row, &format!("{measure}_saving_percent"));
        assert!(
            (best - vt - saving).abs() <= 1e-9 * best,
            "{mission}: {best} - {vt} != {saving}"
        );
        assert!(
            (100.0 * saving / best - percent).abs() <= 1e-9 * percent,
            "{mission}"
        );
        assert!(value(&header, row, "break_even_mass_kg") > 0.0);
        // Each point's warnings counted in a column (issue 40, item 3), as many as its codes.
        let codes = &row[header.iter().position(|h| h == "warnings").unwrap()];
        let count = codes.split("; ").filter(|c| !c.is_empty()).count();
        assert_eq!(
            value(&header, row, "warning_count") as usize,
            count,
            "{codes}"
        );
        // The mission's own answer at the same point.
        let v = crate::common::run_json(&["mission", m.to_str().unwrap(), "--format", "json"]);
        let verdict = &v["verdict"];
        let mission_saving = if measure == "fuel" {
            verdict["fuel_saving_kg"].as_f64().unwrap()
        } else {
            verdict["shaft_energy_saving_j"].as_f64().unwrap()
        };
        assert!(
            (saving * kg_or_kwh - mission_saving).abs() <= 1e-9 * mission_saving,
            "{mission}: sweep {saving} against mission {mission_saving}"
        );
        if measure == "fuel" {
            let b = verdict["best_fixed_fuel_kg"].as_f64().unwrap();
            assert!(
                (best - b).abs() <= 1e-9 * b,
                "{mission}: {best} against {b}"
            );
        }
        let svg = std::fs::read_to_string(out.join("saving.svg")).unwrap();
        let shown = if measure == "fuel" {
            "fuel saved as flown"
        } else {
            "shaft energy saved as flown"
        };
        assert!(
            svg.contains(shown),
            "{mission}: saving.svg shows another measure"
        );
        assert!(out.join("lost_energy_saving.svg").exists());
    }
}
