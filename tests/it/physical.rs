//! Every answer physical or refused (issue 11): each numbered case through the binary,
//! with the exit code and the message the user gets.

use crate::common::{beech_path, mission_in_tempdir, root, run, run_json};
use std::path::Path;

/// Runs the binary and checks exit 2 with a one-line message mentioning `expect`.
fn refused<S: AsRef<str>>(args: &[S], expect: &[&str]) {
    let args: Vec<&str> = args.iter().map(AsRef::as_ref).collect();
    let out = run(&args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}: stdout not empty");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    for e in expect {
        assert!(
            stderr.contains(e),
            "{args:?}: '{stderr}' should mention '{e}'"
        );
    }
}

fn beech() -> String {
    beech_path().to_str().unwrap().to_string()
}

/// `COMMAND beech -J 0.7173 --rpm 1725 EXTRA...`: the paper's take-off condition.
fn takeoff(command: &str, extra: &[&str]) -> Vec<String> {
    [command, &beech(), "-J", "0.7173", "--rpm", "1725"]
        .iter()
        .chain(extra)
        .map(|s| s.to_string())
        .collect()
}

/// A file in a temporary folder (kept alive by the returned guard).
fn file_with(name: &str, text: &str) -> (tempfile::TempDir, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap().to_string();
    (dir, p)
}

fn beech_with(from: &str, to: &str) -> (tempfile::TempDir, String) {
    let text = std::fs::read_to_string(beech_path()).unwrap();
    assert!(text.contains(from), "{from}");
    file_with("p.toml", &text.replacen(from, to, 1))
}

/// A TBM mission with its propeller beside it, edited.
fn tbm_mission_with(from: &str, to: &str) -> (tempfile::TempDir, String) {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    assert!(text.contains(from), "{from}");
    let (dir, path) = mission_in_tempdir(&text.replacen(from, to, 1));
    (dir, path.to_str().unwrap().to_string())
}

/// Case 1: at 300 stations no station's blade angle wraps past 90 deg.
#[test]
fn case_1_no_wrapped_station() {
    let v = run_json(&takeoff(
        "optimize",
        &["--stations", "300", "--format", "json"],
    ));
    for s in v["stations"].as_array().unwrap() {
        let beta = s["beta_deg"].as_f64().unwrap();
        assert!(beta.abs() < 90.0, "x = {}: beta {beta}", s["x"]);
    }
}

/// Case 4: a windmilling blade gets no efficiency; a multiplier outside the propulsive
/// family is refused with the range.
#[test]
fn case_4_windmilling_has_no_efficiency() {
    let v = run_json(&[
        "analyze",
        &beech(),
        "-J",
        "1.4",
        "--rpm",
        "1725",
        "--pitch",
        "29 deg",
        "--format",
        "json",
    ]);
    assert!(v["cp"].as_f64().unwrap() < 0.0);
    assert!(v["efficiency"].is_null(), "{}", v["efficiency"]);
    assert_eq!(v["regime"], "windmilling");
    assert!(v["tip_mach"].as_f64().unwrap() > 0.5);
    refused(
        &takeoff("optimize", &["--multiplier", "1e9"]),
        &["not propulsive", "spans lambda"],
    );
}

/// Case 5: no NaN with exit 0.
#[test]
fn case_5_no_nan() {
    refused(
        &takeoff("analyze", &["--pitch", "1e80 deg"]),
        &["--pitch", "90 deg"],
    );
    let (_d, m) = tbm_mission_with("duration = \"1 h\"", "duration = \"0 h\"");
    let text = std::fs::read_to_string(&m)
        .unwrap()
        .replace("\"3 h\"", "\"0 h\"");
    std::fs::write(&m, text).unwrap();
    refused(&["mission", &m], &["duration", "0 s"]);
    // The paper report for conditions that Table 3 lacks says so, and prints no NaN.
    let data = tempfile::tempdir().unwrap();
    let paper = root().join("data/paper");
    for f in ["table1_lock_comparison.csv", "table3_unconstrained.csv"] {
        std::fs::copy(paper.join(f), data.path().join(f)).unwrap();
    }
    let t2 = std::fs::read_to_string(paper.join("table2_beech1900d_conditions.csv")).unwrap();
    std::fs::write(
        data.path().join("table2_beech1900d_conditions.csv"),
        t2.replace("takeoff,", "hover,")
            .replace("climb,", "descent,")
            .replace("cruise,", "ferry,"),
    )
    .unwrap();
    let out = data.path().join("out");
    let o = run(&[
        "paper",
        &beech(),
        "--data",
        data.path().to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in std::fs::read_dir(&out).unwrap() {
        let p = f.unwrap().path();
        if p.extension().is_some_and(|e| e == "md" || e == "csv") {
            let text = std::fs::read_to_string(&p).unwrap();
            assert!(!text.contains("NaN"), "{}", p.display());
        }
    }
    let md = std::fs::read_to_string(out.join("paper.md")).unwrap();
    assert!(md.contains("None of these conditions is in Table 3"));
}

/// Case 7: one CD0 source, and every dash's CD0 positive.
#[test]
fn case_7_cd0_is_positive_and_single() {
    let (_d, m) = tbm_mission_with("aspect_ratio = 8.216", "aspect_ratio = 8.216\ncd0 = 0.02");
    refused(&["mission", &m], &["aircraft.cd0", "one or the other"]);
    let second = "\n[[segment]]\nname = \"slow\"\nkind = \"dash\"\nspeed = \"90 kt\"\nrpm = 2000\naltitude = \"0 ft\"\npower = \"60 hp\"\n";
    let (_d, m) = tbm_mission_with(
        "duration = \"3 h\"",
        &format!("duration = \"3 h\"\n{second}"),
    );
    refused(&["mission", &m], &["segment[slow]", "CD0"]);
}

/// Case 8: a supersonic tip is refused at any number of stations.
#[test]
fn case_8_supersonic_tip_refused_at_any_station_count() {
    for n in ["4", "40"] {
        refused(
            &[
                "optimize",
                &beech(),
                "-J",
                "0.7",
                "--rpm",
                "2450",
                "--stations",
                n,
            ],
            &["x = 1.0000", "Mach"],
        );
    }
}

/// Case 9: blade angles and section constants out of physical range.
#[test]
fn case_9_physical_ranges() {
    let cases = [
        (
            "beta = [\"60 deg\", \"20 deg\"]",
            "beta = [\"600 deg\", \"20 deg\"]",
            "beta",
        ),
        (
            "zero_lift_angle = \"0 deg\"",
            "zero_lift_angle = \"1000 deg\"",
            "zero_lift_angle",
        ),
        (
            "cl_at_min_drag = 0.0",
            "cl_at_min_drag = 1e6",
            "cl_at_min_drag",
        ),
        ("lift_slope = 6.3", "lift_slope = 1e10", "lift_slope"),
        ("chord = \"9 in\"", "chord_over_radius = 100", "chord"),
        ("blades = 4", "blades = 1e30", "blades"),
    ];
    for (from, to, field) in cases {
        let (_d, p) = beech_with(from, to);
        refused(&["analyze", &p, "-J", "0.7173", "--rpm", "1725"], &[field]);
    }
    refused(&takeoff("analyze", &["--pitch", "1000 deg"]), &["--pitch"]);
}

/// Case 10: a key above [propeller] is refused, not ignored.
#[test]
fn case_10_key_outside_the_propeller_table() {
    let text = std::fs::read_to_string(beech_path()).unwrap();
    let (_d, p) = file_with("p.toml", &format!("korn_factor = 0.95\n{text}"));
    refused(
        &["analyze", &p, "-J", "0.7173", "--rpm", "1725"],
        &["korn_factor", "outside [propeller]"],
    );
}

/// Case 11: a segment named like a table column is refused up front.
#[test]
fn case_11_reserved_segment_name() {
    let (_d, m) = tbm_mission_with("name = \"loiter\"", "name = \"segment\"");
    refused(
        &["mission", &m],
        &["segment[segment].name", "cannot name a segment"],
    );
}

/// Cases 12-13: a field varied twice, huge grids and thread counts, before any work.
#[test]
fn case_12_13_sweep_limits() {
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let m = m.to_str().unwrap();
    refused(
        &[
            "sweep",
            m,
            "--vary",
            "dash.speed=200kt..300kt:3",
            "--vary",
            "dash.speed=100m/s..150m/s:2",
        ],
        &["varied twice"],
    );
    refused(
        &[
            "sweep",
            m,
            "--vary",
            "dash.speed=200kt..300kt:18446744073709551615",
        ],
        &["COUNT"],
    );
    refused(
        &[
            "sweep",
            m,
            "--vary",
            "dash.speed=200kt..300kt:100000",
            "--vary",
            "loiter.duration=1h..3h:100000",
        ],
        &["more than 1000000 points"],
    );
    refused(
        &[
            "sweep",
            m,
            "--vary",
            "dash.speed=200kt..300kt:2",
            "--threads",
            "100000",
        ],
        &["--threads"],
    );
}

/// Case 14: negative altitudes, --stations named, huge counts, devices as input.
#[test]
fn case_14_command_line_details() {
    let v = run_json(&takeoff(
        "analyze",
        &["--altitude", "-500 m", "--format", "json"],
    ));
    assert!(v["density"].as_f64().unwrap() > 1.225);
    let m = root().join("missions/tbm850-loiter-dash.toml");
    refused(
        &["mission", m.to_str().unwrap(), "--stations", "0"],
        &["--stations"],
    );
    if Path::new("/dev/zero").exists() {
        refused(
            &["analyze", "/dev/zero", "-J", "1", "--rpm", "2000"],
            &["MiB"],
        );
    }
}

/// Case 15: an --out folder that is not proptrade's is refused before the work.
#[test]
fn case_15_out_refused_before_work() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("thesis.tex"), "mine").unwrap();
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let start = std::time::Instant::now();
    refused(
        &[
            "sweep",
            m.to_str().unwrap(),
            "--vary",
            "dash.speed=200kt..300kt:400",
            "--out",
            dir.path().to_str().unwrap(),
        ],
        &["--out", "not written by proptrade"],
    );
    // 400 points take seconds; the refusal comes first (generous bound for slow machines).
    assert!(start.elapsed().as_secs_f64() < 2.0);
    assert_eq!(
        std::fs::read_to_string(dir.path().join("thesis.tex")).unwrap(),
        "mine"
    );
}

/// Case 16: a run killed between the two renames of a replace is recovered by the next.
#[test]
fn case_16_crashed_replace_is_recovered() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let args = [
        "mission",
        m.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    assert!(run(&args).status.success());
    // Simulate the kill: the old output moved aside, no new one in place, a stale partial.
    let old = dir.path().join(".study.old-99999");
    std::fs::rename(&out, &old).unwrap();
    std::fs::create_dir(dir.path().join(".study.partial-stale")).unwrap();
    let stale = std::time::SystemTime::now() - std::time::Duration::from_secs(3600);
    std::fs::File::open(dir.path().join(".study.partial-stale"))
        .unwrap()
        .set_modified(stale)
        .unwrap();
    assert!(run(&args).status.success());
    let left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert_eq!(left, vec!["study".to_string()], "{left:?}");
    assert!(out.join("report.md").is_file());
}

/// Case 17: --write-blade never overwrites without --force, and a folder is refused.
#[test]
fn case_17_write_blade_is_careful() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("thesis.tex");
    std::fs::write(&target, "mine").unwrap();
    let base = [
        "optimize".to_string(),
        beech(),
        "-J".into(),
        "0.7173".into(),
        "--rpm".into(),
        "1725".into(),
        "--write-blade".into(),
    ];
    let with = |extra: &[&str]| -> Vec<String> {
        base.iter()
            .cloned()
            .chain(extra.iter().map(|s| s.to_string()))
            .collect()
    };
    refused(
        &with(&[target.to_str().unwrap()]),
        &["--write-blade", "--force"],
    );
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "mine");
    refused(
        &with(&[dir.path().to_str().unwrap()]),
        &["--write-blade", "folder"],
    );
    let o = run(&with(&[target.to_str().unwrap(), "--force"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        std::fs::read_to_string(&target)
            .unwrap()
            .contains("[propeller]")
    );
}

/// Warnings travel with every result: JSON `warnings` arrays, stderr for tables.
#[test]
fn warnings_are_reported() {
    let v = run_json(&takeoff(
        "analyze",
        &["--pitch", "45 deg", "--format", "json"],
    ));
    let w: Vec<String> = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap().to_string())
        .collect();
    assert!(w.iter().any(|w| w.contains("Cl =")), "{w:?}");
    let o = run(&takeoff("analyze", &["--pitch", "45 deg"]));
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning: "));
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let v = run_json(&["mission", m.to_str().unwrap(), "--format", "json"]);
    assert!(v["warnings"].is_array());
    assert!(v["segments"][0]["name"].is_string());
}

/// Case 14b: the help and the messages say what a user needs.
#[test]
fn case_14b_help_and_messages() {
    let help = String::from_utf8_lossy(&run(&["--help"]).stdout).to_string();
    for unit in ["lb", "kg", "ft2", "min", " h."] {
        assert!(help.contains(unit), "top-level help lacks {unit}");
    }
    let analyze = String::from_utf8_lossy(&run(&["analyze", "--help"]).stdout).to_string();
    assert!(
        analyze.contains("Output: a readable table"),
        "--format undocumented"
    );
    assert!(!analyze.contains("[`"), "rustdoc syntax in help");
    let goldstein = String::from_utf8_lossy(&run(&["goldstein", "--help"]).stdout).to_string();
    assert!(goldstein.contains("--wake-pitch") && goldstein.contains("not a blade angle"));
    refused(
        &["analyze", &beech(), "--rpm", "1725"],
        &["--advance-ratio", "--speed"],
    );
    let (_d, p) = beech_with("diameter = \"110 in\"", "diameter = 106");
    refused(
        &["analyze", &p, "-J", "1", "--rpm", "1000"],
        &["needs a unit", "in"],
    );
    let (_d, m) = tbm_mission_with("wing_area = \"193.75 ft2\"", "wing_area = \"193.75 kt\"");
    refused(&["mission", &m], &["an area"]);
}

/// Cases 2 and 3 through the binary: the efficiency optimum is the best member of the
/// family (no --multiplier beats it), and a cambered blade at low J optimises in every
/// mode.
#[test]
fn case_2_3_global_optimum_and_camber() {
    let base = ["-J", "0.2", "--rpm", "2100", "--format", "json"];
    let mut args = vec!["optimize".to_string(), beech()];
    args.extend(base.iter().map(|s| s.to_string()));
    let argv = |extra: &[&str]| -> Vec<String> {
        args.iter()
            .cloned()
            .chain(extra.iter().map(|s| s.to_string()))
            .collect()
    };
    let best = run_json(&argv(&[]))["efficiency"].as_f64().unwrap();
    for lambda in ["0.5", "1.0", "1.5", "2.0", "3.0", "4.0"] {
        let o = run(&argv(&["--multiplier", lambda]));
        if o.status.success() {
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            let e = v["efficiency"].as_f64().unwrap();
            assert!(
                e <= best + 1e-9,
                "lambda {lambda}: {e} above the optimum {best}"
            );
        }
    }
    let (_d, p) = beech_with("cl_at_min_drag = 0.0", "cl_at_min_drag = 0.55");
    for mode in [
        &[][..],
        &["--power-coefficient", "0.05"],
        &["--thrust-coefficient", "0.05"],
    ] {
        let mut a = vec![
            "optimize",
            p.as_str(),
            "-J",
            "0.12",
            "--rpm",
            "1725",
            "--format",
            "json",
        ];
        a.extend_from_slice(mode);
        let v = run_json(&a);
        let e = v["efficiency"].as_f64().unwrap();
        assert!(e > 0.0 && e < 1.0, "{mode:?}: {e}");
    }
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let v = run_json(&["mission", m.to_str().unwrap(), "--format", "json"]);
    assert!(v["segments"][0]["tip_mach"].as_f64().unwrap() > 0.5);
}

/// Issue 22, case 4: section data out of physics is refused, naming the field or row and
/// the valid range: an infinite Cd, a lift that falls with the angle, a reference Reynolds
/// number of 1e300, and `polar --reynolds 1e-300`.
#[test]
fn section_data_out_of_physics_is_refused() {
    let param = root().join("missions/props/beech1900d-parametric.toml");
    let text = std::fs::read_to_string(&param).unwrap();
    let huge = text.replacen("reynolds_ref = 1e6", "reynolds_ref = 1e300", 1);
    assert_ne!(huge, text);
    let (_d, p) = file_with("p.toml", &huge);
    refused(
        &["analyze", &p, "-J", "0.7", "--rpm", "1700"],
        &["reynolds_ref", "1e300", "from 1e3 to 1e9"],
    );
    refused(
        &[
            "polar",
            param.to_str().unwrap(),
            "--x",
            "0.75",
            "--reynolds",
            "1e-300",
            "--mach",
            "0.3",
        ],
        &["--reynolds", "1e-300", "from 1e3 to 1e9"],
    );
    // Table sections: a CSV beside a propeller file that uses it.
    let dir = tempfile::tempdir().unwrap();
    let beech = std::fs::read_to_string(beech_path()).unwrap();
    let good = "alpha_deg,cl,cd\n-2,-0.2,0.01\n0,0.0,0.01\n2,0.2,0.01\n4,0.4,0.012\n";
    // Each: the CSV, a key added to the polar, what the refusal names. The last three: a
    // table's critical Mach number (its Mach-reduced stall bound, docs/model.md §4c).
    for (csv, extra, says) in [
        (
            "alpha_deg,cl,cd\n-2,-0.2,0.01\n0,0.0,0.01\n2,0.2,inf\n4,0.4,0.012\n",
            "",
            ["s.csv", "finite Cd"],
        ),
        (
            "alpha_deg,cl,cd\n-2,0.4,0.01\n0,0.3,0.01\n2,0.2,0.01\n4,0.1,0.012\n",
            "",
            ["s.csv", "does not rise"],
        ),
        (good, "mach_crit = 1.5\n", ["mach_crit", "(0, 1)"]),
        (good, "mach_crit = 0\n", ["mach_crit", "(0, 1)"]),
        (good, "mach_crit = -0.2\n", ["mach_crit", "(0, 1)"]),
    ] {
        std::fs::write(dir.path().join("s.csv"), csv).unwrap();
        let prop = format!(
            "{beech}\n[propeller.polar]\nkind = \"table\"\nfiles = [\"s.csv\"]\nreynolds = [1e6]\n{extra}"
        );
        let path = dir.path().join("p.toml");
        std::fs::write(&path, prop).unwrap();
        refused(
            &[
                "analyze",
                path.to_str().unwrap(),
                "-J",
                "0.7",
                "--rpm",
                "1700",
            ],
            &says,
        );
    }
}

/// Issue 40, item 3: the ISR patrol printed drag-divergence warnings 0.0003 Mach above
/// divergence, where Korn's rise adds 5e-10 to Cd. Every drag-divergence warning of its
/// study now names a station whose rise is at least the documented 5e-4, and its figure is
/// Korn's `1.1 u^3`, `u = (M - M_DD)/(1 - M_DD)`, recomputed here from the Mach numbers the
/// warning prints (to their 3 decimals: the margin to +-0.001, 5% of the rise at the
/// dash tip's 0.062; 6% allowed).
#[test]
fn drag_divergence_warnings_are_worth_their_line() {
    let v = run_json(&[
        "mission",
        root()
            .join("missions/tbm850-isr-patrol.toml")
            .to_str()
            .unwrap(),
        "--format",
        "json",
    ]);
    let warnings: Vec<String> = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap().to_string())
        .filter(|w| w.contains("drag-divergence"))
        .collect();
    assert!(!warnings.is_empty(), "the dash's tips are past divergence");
    let number_after = |w: &str, key: &str| -> f64 {
        let at = w.find(key).unwrap_or_else(|| panic!("{key} in {w}")) + key.len();
        let t: String = w[at..]
            .chars()
            .take_while(|c| c.is_ascii_digit() || *c == '.')
            .collect();
        t.parse().unwrap()
    };
    for w in &warnings {
        let mach = number_after(w, "is at Mach ");
        let mdd = number_after(w, "drag-divergence Mach ");
        let rise = number_after(w, "adds ");
        assert!(rise >= 5e-4, "{w}");
        let u = (mach - mdd) / (1.0 - mdd);
        let korn = 1.1 * u * u * u;
        assert!(
            (rise - korn).abs() <= 0.06 * korn + 5e-5,
            "{w}: Korn gives {korn}"
        );
    }
}

/// XROTOR's parametric section above its effective critical Mach number is warned by the
/// same measure, its figure XROTOR's `10 (M - M_crit,eff)^3` from the printed Mach numbers
/// (to their 3 decimals: +-0.001 on a margin of 0.31, 1% of the drag; 2% allowed).
#[test]
fn a_parametric_section_past_its_critical_mach_is_warned_with_its_drag() {
    let p = root().join("missions/props/beech1900d-parametric.toml");
    let v = run_json(&[
        "analyze",
        p.to_str().unwrap(),
        "--speed",
        "300 kt",
        "--rpm",
        "1700",
        "--altitude",
        "20000 ft",
        "--power",
        "1000 hp",
        "--format",
        "json",
    ]);
    let w = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|w| w.as_str())
        .find(|w| w.contains("critical Mach"))
        .unwrap_or_else(|| panic!("no critical-Mach warning in {}", v["warnings"]))
        .to_string();
    let number_after = |key: &str| -> f64 {
        let at = w.find(key).unwrap() + key.len();
        let t: String = w[at..]
            .chars()
            .take_while(|c| c.is_ascii_digit() || *c == '.')
            .collect();
        t.parse().unwrap()
    };
    let (mach, crit, rise) = (
        number_after("is at Mach "),
        number_after("critical Mach "),
        number_after("adds "),
    );
    let xrotor = 10.0 * (mach - crit).powi(3);
    assert!(
        (rise - xrotor).abs() <= 0.02 * xrotor,
        "{w}: XROTOR's gives {xrotor}"
    );
}

/// Issue 40, item 1: XROTOR's parametric section used more than a decade from its
/// reference Reynolds number (1e6 in the bundled file) is warned once, naming the station
/// furthest from it: at 20 rpm every station is below 1e5 and the hub's is the lowest (read
/// from the station table the same run prints); at the paper's take-off (1725 rpm, Re from
/// about 1e6 to 3e6) nothing is said.
#[test]
fn a_parametric_section_far_from_its_reynolds_number_is_warned() {
    let p = root().join("missions/props/beech1900d-parametric.toml");
    let at = |rpm: &str| {
        run_json(&[
            "analyze",
            p.to_str().unwrap(),
            "-J",
            "0.7173",
            "--rpm",
            rpm,
            "--wake",
            "light",
            "--format",
            "json",
        ])
    };
    let far = |v: &serde_json::Value| -> Vec<String> {
        v["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|w| w.as_str())
            .filter(|w| w.contains("more than a decade"))
            .map(String::from)
            .collect()
    };
    let slow = at("20");
    let lines = far(&slow);
    assert_eq!(lines.len(), 1, "{lines:?}");
    let lowest = slow["stations"]
        .as_array()
        .unwrap()
        .iter()
        .min_by(|a, b| {
            a["reynolds"]
                .as_f64()
                .unwrap()
                .total_cmp(&b["reynolds"].as_f64().unwrap())
        })
        .unwrap();
    let x = format!("x = {:.3} is at Re", lowest["x"].as_f64().unwrap());
    assert!(lines[0].contains(&x), "{} should name {x}", lines[0]);
    assert!(far(&at("1725")).is_empty());
}
