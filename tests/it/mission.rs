//! The mission layer: Table 5, the aircraft arithmetic by hand, the structure of Figs. 7
//! and 8, the cross-evaluation's invariants, and bad mission files through the binary.

use crate::common::{mission_with_out, num, read_csv, reference_data, root, run, run_json};
use approx::assert_relative_eq;
use proptrade::mission::{Aircraft, file, study};

fn tbm() -> study::Study {
    let m = file::load(&root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    study::run(&m).unwrap()
}

fn beech() -> study::Study {
    let m = file::load(&root().join("missions/beech1900d-takeoff-climb-cruise.toml")).unwrap();
    study::run(&m).unwrap()
}

#[test]
fn tbm850_matches_table5() {
    let (header, rows) = read_csv(&reference_data("paper/table5_loiter_dash.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let row = |cond: &str| rows.iter().find(|r| r[0] == cond).unwrap();
    let get = |cond: &str, name: &str| -> f64 { row(cond)[col(name)].parse().unwrap() };
    let s = tbm();
    let dash = &s.designs[0];
    let loiter = &s.designs[1];
    let within = |ours: f64, theirs: f64, tol: f64, what: &str| {
        assert!(
            (ours / theirs - 1.0).abs() < tol,
            "{what}: {ours} vs {theirs} (tolerance {tol})"
        );
    };
    // Inputs of the paper turned into coefficients and the aircraft's polar: 1%.
    within(dash.model.advance_ratio(), get("dash", "J"), 0.01, "dash J");
    within(
        dash.design.coefficients.cp,
        get("dash", "CP"),
        0.01,
        "dash CP",
    );
    within(
        dash.flight.unwrap().cdi,
        get("dash", "CD_i"),
        0.01 + 0.00005 / 0.0008,
        "dash CD_i",
    );
    let (cd0, _) = s.cd0.clone().unwrap();
    within(cd0, get("dash", "CD_0"), 0.01, "CD0");
    within(
        loiter.airspeed() / 0.514_444,
        get("loiter", "v_kt"),
        0.01,
        "loiter airspeed",
    );
    within(
        loiter.model.advance_ratio(),
        get("loiter", "J"),
        0.01,
        "loiter J",
    );
    within(
        loiter.design.coefficients.ct,
        get("loiter", "CT"),
        0.01,
        "loiter CT",
    );
    within(
        loiter.flight.unwrap().cd,
        get("loiter", "CD_tot"),
        0.01,
        "loiter CD_tot",
    );
    within(
        loiter.flight.unwrap().cdi,
        get("loiter", "CD_i"),
        0.01,
        "loiter CD_i",
    );
    // These depend on the blade's unknown Cd_min: 3%.
    within(
        dash.design.coefficients.ct,
        get("dash", "CT"),
        0.03,
        "dash CT",
    );
    within(
        loiter.design.coefficients.cp,
        get("loiter", "CP"),
        0.03,
        "loiter CP",
    );
}

#[test]
fn aircraft_arithmetic_by_hand() {
    // A second aircraft with its own numbers: W = 10 kN, S = 15 m^2, AR = 10, e = 0.85,
    // CD0 = 0.025, rho = 1.0 kg/m^3, v = 50 m/s.
    let a = Aircraft {
        weight: 10_000.0,
        wing_area: 15.0,
        aspect_ratio: 10.0,
        oswald_efficiency: 0.85,
        cd0: Some(0.025),
        cl_max: None,
        min_speed_ratio: 1.2,
    };
    // q = 1250 Pa, qS = 18 750 N: CL = 0.533 333; CDi = CL^2/(pi 0.85 10) = 0.010 651 9;
    // drag = (0.025 + 0.010 652) 18 750 = 668.474 N.
    let f = a.level_flight(1.0, 50.0, 0.025);
    assert_relative_eq!(f.cl, 0.533_333_3, max_relative = 1e-6);
    assert_relative_eq!(f.cdi, 0.010_651_94, max_relative = 1e-6);
    assert_relative_eq!(f.drag, 668.4739, max_relative = 1e-6);
    // Endurance: CL = sqrt(3 0.025 26.7035) = 1.415 19; v = sqrt(2 W/(rho S CL)) = 30.6946 m/s;
    // CDi = 3 CD0 = 0.075; drag = 4 CD0 q S = 706.618 N.
    let e = a.endurance(1.0, 0.025);
    assert_relative_eq!(e.cl, 1.415_191, max_relative = 1e-6);
    assert_relative_eq!(e.airspeed, 30.694_59, max_relative = 1e-6);
    assert_relative_eq!(e.cdi, 0.075, max_relative = 1e-12);
    assert_relative_eq!(e.drag, 706.6184, max_relative = 1e-6);
    // The dash inverse: the thrust that flies at 50 m/s implies the CD0 we started from.
    let back = a.cd0_from_thrust(1.0, 50.0, f.drag);
    assert_relative_eq!(back.cd0, 0.025, max_relative = 1e-12);
}

fn efficiency(s: &study::Study, blade: usize, segment: usize) -> f64 {
    s.at(blade, segment).result.as_ref().unwrap().efficiency
}

fn power_hp(s: &study::Study, blade: usize, segment: usize) -> f64 {
    s.at(blade, segment).result.as_ref().unwrap().power / proptrade::units::HORSEPOWER
}

#[test]
fn each_row_is_best_at_its_own_blade() {
    for s in [tbm(), beech()] {
        let n = s.designs.len();
        for k in 0..n {
            for b in 0..n {
                assert!(
                    efficiency(&s, b, k) <= efficiency(&s, k, k) + 1e-12,
                    "{}: blade {b} beats the own blade at segment {k}",
                    s.name
                );
            }
        }
    }
}

#[test]
fn loiter_and_dash_blades_differ_as_the_paper_says() {
    // figure_claims.md, Fig. 8: the loiter blade is about 4% more efficient in loiter, the
    // dash blade about 3.5% more efficient at dash; the dash blade needs about 10 hp more to
    // loiter and about 35 hp less at dash. We check the directions and that the sizes are
    // "a few percent" (1-8%) and "some hp" (3-30 hp in loiter, 10-80 hp at dash).
    let s = tbm();
    let (dash, loiter) = (0, 1);
    let at_loiter = efficiency(&s, loiter, loiter) / efficiency(&s, dash, loiter) - 1.0;
    let at_dash = efficiency(&s, dash, dash) / efficiency(&s, loiter, dash) - 1.0;
    assert!(
        (0.01..0.08).contains(&at_loiter),
        "loiter advantage {at_loiter}"
    );
    assert!((0.01..0.08).contains(&at_dash), "dash advantage {at_dash}");
    let more_to_loiter = power_hp(&s, dash, loiter) - power_hp(&s, loiter, loiter);
    let less_at_dash = power_hp(&s, loiter, dash) - power_hp(&s, dash, dash);
    assert!((3.0..30.0).contains(&more_to_loiter), "{more_to_loiter} hp");
    assert!((10.0..80.0).contains(&less_at_dash), "{less_at_dash} hp");
    // Fig. 9: almost the same total twist; the largest difference, about 8 deg, near 0.5R.
    let (_, _, diff, x) = proptrade::report::mission::largest_twist_difference(&s).unwrap();
    assert!(
        (2.0..15.0).contains(&diff),
        "largest twist difference {diff} deg at x = {x}"
    );
}

#[test]
fn beech_rows_vary_little_and_cruise_spreads_most() {
    // Fig. 7: CT and efficiency vary little along each row; the largest spread is in
    // cruise, about 2% between the takeoff- and cruise-optimised blades.
    let s = beech();
    let spread = |k: usize| {
        let e: Vec<f64> = (0..3).map(|b| efficiency(&s, b, k)).collect();
        e.iter().cloned().fold(f64::MIN, f64::max) / e.iter().cloned().fold(f64::MAX, f64::min)
            - 1.0
    };
    let cruise = spread(2);
    assert!(cruise > spread(0) && cruise > spread(1));
    assert!((0.01..0.04).contains(&cruise), "cruise spread {cruise}");
    let takeoff_blade_in_cruise = efficiency(&s, 0, 2);
    assert_relative_eq!(
        efficiency(&s, 2, 2) / takeoff_blade_in_cruise - 1.0,
        cruise,
        max_relative = 1e-12
    );
}

#[test]
fn every_blade_reproduces_its_design_point() {
    for s in [tbm(), beech()] {
        for (k, d) in s.designs.iter().enumerate() {
            let v = s.at(k, k).result.as_ref().unwrap();
            assert!(
                v.shift.abs() < 1e-10,
                "{}: own blade re-pitched by {}",
                d.segment.name,
                v.shift
            );
            assert!((v.coefficients.ct - d.design.coefficients.ct).abs() < 1e-12);
            assert!((v.coefficients.cp - d.design.coefficients.cp).abs() < 1e-12);
        }
    }
}

#[test]
fn cross_evaluation_does_not_depend_on_the_thread_count() {
    let m = file::load(&root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    let with = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| study::run(&m).unwrap())
    };
    let (one, two) = (with(1), with(2));
    assert_eq!(one.cross, two.cross);
    assert_eq!(one.energy, two.energy);
}

#[test]
fn mission_command_writes_tables_plots_and_json() {
    let mission = root().join("missions/tbm850-loiter-dash.toml");
    let (_dir, out, v) = crate::common::mission_with_out(&mission);
    for s in v["segments"].as_array().unwrap() {
        for key in [
            "name",
            "kind",
            "advance_ratio",
            "rpm",
            "altitude_m",
            "speed_kt",
            "ct",
            "cp",
            "efficiency",
            "multiplier",
            "beta75_deg",
            "thrust_n",
            "power_hp",
            "cl",
            "cd0",
            "cdi",
            "cd",
        ] {
            assert!(!s[key].is_null(), "segment key {key}");
        }
    }
    let cross = v["cross"].as_array().unwrap();
    // Two blades at two segments, then the best fixed blade at both.
    assert_eq!(cross.len(), 6);
    assert_eq!(cross[4]["blade"], "best fixed");
    for c in cross {
        for key in [
            "blade",
            "segment",
            "ct",
            "cp",
            "efficiency",
            "power_hp",
            "beta75_deg",
        ] {
            assert!(!c[key].is_null(), "cross key {key}");
        }
    }
    assert_relative_eq!(
        num(&v["segments"][0], "power_hp"),
        850.0,
        max_relative = 1e-9
    );
    for f in [
        "report.md",
        "designs.csv",
        "designs.parquet",
        "designs.md",
        "cross.csv",
        "cross.parquet",
        "efficiency_matrix.csv",
        "efficiency_matrix.md",
        "energy.csv",
        "twist.svg",
        "efficiency_matrix.svg",
        "beta75.svg",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let matrix = std::fs::read_to_string(out.join("efficiency_matrix.csv")).unwrap();
    assert!(matrix.starts_with("segment,dash,loiter"));
}

/// A mission file that fails: exit 2, the segment and field named, no output directory.
fn mission_fails(text: &str, expect: &[&str]) {
    let (dir, path) = crate::common::mission_in_tempdir(text);
    let out = dir.path().join("study");
    let o = run(&[
        "mission",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(o.stdout.is_empty());
    assert!(!stderr.contains("panicked"), "{stderr}");
    for e in expect {
        assert!(stderr.contains(e), "'{stderr}' should mention '{e}'");
    }
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(
        !out.exists() && leftovers.len() == 2,
        "output left behind: {leftovers:?}"
    );
}

#[test]
fn bad_mission_files_name_the_segment_and_field() {
    let base = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    mission_fails(
        &base.replace("kind = \"loiter\"", "kind = \"orbit\""),
        &["segment[loiter].kind", "orbit"],
    );
    // Fields that do not apply are refused, not ignored (issue 22, case 9).
    mission_fails(
        &base.replace(
            "kind = \"loiter\"",
            "kind = \"loiter\"\nclimb_rate = \"500 ft/min\"",
        ),
        &["segment[loiter].climb_rate", "climb segments only"],
    );
    mission_fails(
        &base.replace("kind = \"loiter\"", "kind = \"loiter\"\nsteps = 4"),
        &["segment[loiter].steps", "engine.sfc"],
    );
    mission_fails(
        &base.replace("[aircraft]", "[aircraft]\nmin_speed_ratio = 1.3"),
        &["aircraft.min_speed_ratio", "cl_max"],
    );
    // A mechanism mass without an aircraft to carry it (issue 39, item 7): refused, not
    // ignored. The bundled Beech mission has no [aircraft]; its propeller path is made
    // absolute, since the file is copied elsewhere.
    let without_aircraft =
        std::fs::read_to_string(root().join("missions/beech1900d-takeoff-climb-cruise.toml"))
            .unwrap();
    assert!(!without_aircraft.contains("[aircraft]"));
    let beech_props = root().join("missions/props");
    let with_mass = format!(
        "{}\n[variable_twist]\nmass = \"10 kg\"\n",
        without_aircraft.replace(
            "propeller = \"props/",
            &format!("propeller = \"{}/", beech_props.display())
        )
    );
    mission_fails(&with_mass, &["variable_twist.mass", "[aircraft]"]);
    // A segment named as a candidate blade of the outputs (issue 39, item 6): refused
    // before any work, the reserved names listed.
    for reserved in ["given", "Best-Fixed", "variable twist"] {
        mission_fails(
            &base.replace("name = \"loiter\"", &format!("name = \"{reserved}\"")),
            &[
                &format!("segment[{reserved}].name"),
                "cannot name a segment",
                "given",
            ],
        );
    }
    // A name that would become a file name longer than file systems allow (issue 22, case
    // 10): refused before any work, the limit named.
    mission_fails(
        &base.replace(
            "name = \"loiter\"",
            &format!("name = \"{}\"", "l".repeat(300)),
        ),
        &["name", "300 bytes long", "at most 64 bytes"],
    );
    mission_fails(
        &base.replace("kind = \"dash\"", "kind = \"power\""),
        &["segment[loiter]", "CD0"],
    );
    mission_fails(
        &base.replacen("rpm = 2000\n", "", 1),
        &["segment[dash].rpm", "missing"],
    );
    mission_fails(
        &base.replace("duration = \"3 h\"", "duration = \"-3 h\""),
        &["segment[loiter].duration"],
    );
    mission_fails(
        &base.replace("power = \"850 hp\"", "power = \"85000 hp\""),
        &[
            "segment[dash]",
            "85000.0 hp",
            "raise the rpm or the diameter",
        ],
    );
    mission_fails(
        &base.replace("power = \"850 hp\"", "power = \"850 kt\""),
        &["segment[dash].power", "speed"],
    );
    mission_fails(
        &base.replace("props/tbm850.toml", "props/missing.toml"),
        &["propeller", "missing.toml"],
    );
    mission_fails(
        &base.replace("wing_area = \"193.75 ft2\"\n", ""),
        &["aircraft.wing_area", "missing"],
    );
    // Issue 39, item 7: `weight` in a segment was the weighting's older spelling, so
    // `weight = 7000` multiplied the segment's lost energy by 7000 (the answer moved from
    // 14.19 kWh / 187 lb to 33.07 kWh / 432.5 lb); the word is the aircraft's mass.
    for weight in [
        "weight = 7000",
        "weight = \"7000 lb\"",
        "weight = 2.0\nweighting = 2.0",
    ] {
        mission_fails(
            &base.replace(
                "duration = \"3 h\"",
                &format!("duration = \"3 h\"\n{weight}"),
            ),
            &[
                "segment[loiter].weight",
                "no weight of its own",
                "weighting",
            ],
        );
    }
    mission_fails(
        &base.replace("duration = \"3 h\"", "duration = \"3 h\"\nweighting = -1.0"),
        &["segment[loiter].weighting", "negative"],
    );
}

#[test]
fn inline_propeller_model_table_and_overrides() {
    // The propeller inline, a [model] table, a thrust segment given by its thrust, and a
    // max-efficiency segment; then the command line overrides the model.
    let prop = std::fs::read_to_string(root().join("missions/props/tbm850.toml")).unwrap();
    let prop = prop
        .lines()
        .filter(|l| !l.starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n");
    let text = format!(
        r#"name = "inline"
[model]
tip_loss = "prandtl"
stations = 24
[[segment]]
name = "climb"
kind = "thrust"
speed = "150 kt"
rpm = 2000
altitude = "5000 ft"
thrust = "700 lbf"
[[segment]]
name = "best"
kind = "max-efficiency"
advance_ratio = 1.5
rpm = 1900
altitude = "10000 ft"
{prop}
"#
    );
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.toml");
    std::fs::write(&path, text).unwrap();
    let m = file::load(&path).unwrap();
    assert_eq!(
        m.options.tip_loss,
        proptrade::aero::tiploss::TipLoss::Prandtl
    );
    assert_eq!(m.options.stations, 24);
    let s = study::run(&m).unwrap();
    let climb = &s.designs[0];
    assert_relative_eq!(
        climb.dimensional(climb.design.coefficients).0,
        700.0 * 4.448_221_615_260_5,
        max_relative = 1e-9
    );
    assert_eq!(
        climb.segment.evaluate,
        proptrade::mission::CrossConstraint::Thrust
    );
    assert_eq!(
        s.designs[1].segment.evaluate,
        proptrade::mission::CrossConstraint::Power
    );
    let v = run_json(&[
        "mission",
        path.to_str().unwrap(),
        "--format",
        "json",
        "--tip-loss",
        "goldstein",
        "--stations",
        "32",
    ]);
    assert_eq!(v["segments"].as_array().unwrap().len(), 2);
    // The override changes the answer: Goldstein is not Prandtl.
    assert!(
        (num(&v["segments"][1], "efficiency") - s.designs[1].design.coefficients.efficiency(1.5))
            .abs()
            > 1e-6
    );
}

#[test]
fn out_never_replaces_a_folder_proptrade_did_not_write() {
    let dir = tempfile::tempdir().unwrap();
    let precious = dir.path().join("thesis");
    std::fs::create_dir(&precious).unwrap();
    std::fs::write(precious.join("chapter1.tex"), "years of work").unwrap();
    let mission = root().join("missions/tbm850-loiter-dash.toml");
    let o = run(&[
        "mission",
        mission.to_str().unwrap(),
        "--out",
        precious.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--out"));
    assert!(o.stdout.is_empty());
    assert_eq!(
        std::fs::read_to_string(precious.join("chapter1.tex")).unwrap(),
        "years of work"
    );
    // Its own earlier output is replaced.
    let own = dir.path().join("study");
    for _ in 0..2 {
        let o = run(&[
            "mission",
            mission.to_str().unwrap(),
            "--out",
            own.to_str().unwrap(),
        ]);
        assert!(o.status.success());
    }
}

/// `mission --out` writes every designed blade and the best fixed blade as propeller files
/// (`blades/NAME.toml`, angles in degrees, the input's diameter units); each designed blade,
/// analysed at its segment's condition, gives its design's CT and CP again (to 1e-9: the
/// angles pass through degrees and the blade is re-sampled at the stations).
#[test]
fn mission_writes_its_blades_and_they_read_back() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let v = run_json(&[
        "mission",
        m.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(out.join("blades/best-fixed.toml").is_file());
    for seg in v["segments"].as_array().unwrap() {
        let name = seg["name"].as_str().unwrap();
        let file = out.join(format!("blades/{name}.toml"));
        let text = std::fs::read_to_string(&file).unwrap();
        assert!(
            text.contains("diameter = \"91 in\"") && text.contains(" deg\""),
            "{text}"
        );
        let a = crate::common::analyze_at_segment(&file, seg, &[]);
        for key in ["ct", "cp"] {
            let (got, want) = (num(&a, key), num(seg, key));
            assert!(
                (got / want - 1.0).abs() < 1e-9,
                "{name} {key}: {got} vs {want}"
            );
        }
    }
}

/// Losses of a mission whose segments carry weightings are labelled as weighted.
#[test]
fn weighted_losses_are_labelled_weighted() {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    let (_d, path) = crate::common::mission_in_tempdir(
        &text.replace("duration = \"3 h\"", "duration = \"3 h\"\nweighting = 2.0"),
    );
    let o = run(&["mission", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("weighted kWh"), "{out}");
    // The verdict table's units line says so too (and the files' column names).
    assert!(
        out.lines()
            .any(|l| l.trim_start().starts_with("weighted kWh") || l.contains("  weighted kWh")),
        "{out}"
    );
    let dir = tempfile::tempdir().unwrap();
    let o = run(&[
        "mission",
        path.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let verdict = std::fs::read_to_string(dir.path().join("o/verdict.csv")).unwrap();
    assert!(verdict.contains("_loss_weighted_kwh"), "{verdict}");
}

/// The terminal tables stay within about 120 columns for the bundled missions, in every
/// unit choice, and show the units asked for.
#[test]
fn terminal_tables_are_narrow_and_in_the_units_asked_for() {
    for m in [
        "missions/tbm850-loiter-dash.toml",
        "missions/beech1900d-takeoff-climb-cruise.toml",
        "missions/beech1900d-field.toml",
        "missions/tbm850-isr-patrol.toml",
    ] {
        let path = root().join(m);
        for (units, has, lacks) in [
            ("si", "kW", Some("hp")),
            ("us", "hp", Some("kW")),
            ("both", "hp", None),
        ] {
            let o = run(&["mission", path.to_str().unwrap(), "--units", units]);
            assert!(o.status.success());
            let out = String::from_utf8_lossy(&o.stdout);
            // The units lines of the tables (words only, no colon).
            let unit_lines: Vec<&str> = out
                .lines()
                .filter(|l| {
                    !l.contains(':')
                        && l.split_whitespace()
                            .all(|w| w.chars().all(|c| c.is_alphabetic() || c == '%'))
                })
                .collect();
            assert!(
                unit_lines
                    .iter()
                    .any(|l| l.split_whitespace().any(|w| w == has)),
                "{m} {units}: no {has}"
            );
            if let Some(lacks) = lacks {
                assert!(
                    !unit_lines
                        .iter()
                        .any(|l| l.split_whitespace().any(|w| w == lacks)),
                    "{m} {units}: {lacks} shown"
                );
            }
            let limit = if units == "both" { 150 } else { 120 };
            for l in out
                .lines()
                .filter(|l| !l.starts_with("  ") && !l.contains(": "))
            {
                assert!(
                    l.chars().count() <= limit,
                    "{m} {units}: {} columns: {l}",
                    l.chars().count()
                );
            }
        }
    }
}

/// `[engine]`: a blade that needs more shaft power than the engine gives at a segment is
/// infeasible there, with the reason (exit 0, every output); available power lapses as
/// `(rho/rho0)^k`.
#[test]
fn engine_limit_marks_pairs_infeasible() {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    let limited = text.replace(
        "[aircraft]",
        "[engine]\nmax_power = \"600 hp\"\nlapse_exponent = 1.0\n\n[aircraft]",
    );
    let (_d, path) = crate::common::mission_in_tempdir(&limited);
    let v = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let cross = v["cross"].as_array().unwrap();
    let dash = cross
        .iter()
        .find(|c| c["blade"] == "dash" && c["segment"] == "dash")
        .unwrap();
    assert_eq!(dash["feasible"], false);
    let note = dash["note"].as_str().unwrap();
    assert!(
        note.contains("850.0 hp") && note.contains("600.0 hp"),
        "{note}"
    );
    let loiter = cross
        .iter()
        .find(|c| c["blade"] == "loiter" && c["segment"] == "loiter")
        .unwrap();
    assert_eq!(loiter["feasible"], true);
    assert!(v["verdict"].is_null() && v["no_verdict"].is_string());
    let table = run(&["mission", path.to_str().unwrap()]);
    assert!(table.status.success());
    assert!(String::from_utf8_lossy(&table.stdout).contains("more than the 600.0 hp"));
    // The lapse: at 5000 m (rho = 0.7364 kg/m3) a lapse exponent of 1 leaves 60.1% of 600 hp.
    let engine = proptrade::mission::Engine {
        max_power: 600.0 * 745.69987,
        lapse_exponent: 1.0,
        sfc: None,
    };
    let rho = proptrade::atmosphere::Atmosphere::at(5000.0)
        .unwrap()
        .density;
    assert!((engine.available_power(rho) / (600.0 * 745.69987) - rho / 1.225).abs() < 1e-4);
    // With an sfc the same engine burns fuel, and says so.
    let (_d2, path2) = crate::common::mission_in_tempdir(&limited.replace(
        "lapse_exponent = 1.0",
        "lapse_exponent = 1.0\nsfc = \"0.58 lb/hp/h\"",
    ));
    let o = run(&["mission", path2.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("Fuel of the variable-twist blade"));
}

/// `cl_max` in `[aircraft]`: the loiter is flown no slower than 1.2 times the stall speed
/// (hand arithmetic: V_s = sqrt(2 W/(rho S CL_max)), so the loiter's CL is CL_max/1.44), the
/// output says so, and a level-flight segment above CL_max is infeasible with the reason.
#[test]
fn aircraft_cl_max_limits_the_loiter_and_refuses_stalled_segments() {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    let slow = "\n[[segment]]\nname = \"slow\"\nkind = \"thrust\"\nlevel_flight = true\nspeed = \"60 kt\"\nrpm = 2000\naltitude = \"0 ft\"\n";
    let limited = text.replace("aspect_ratio = 8.216", "aspect_ratio = 8.216\ncl_max = 1.0") + slow;
    let (_d, path) = crate::common::mission_in_tempdir(&limited);
    let v = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let segs = v["segments"].as_array().unwrap();
    let loiter = segs.iter().find(|s| s["name"] == "loiter").unwrap();
    assert_eq!(loiter["speed_limited"], true);
    let (w, s, rho): (f64, f64, f64) = (7394.0 * 4.4482216152605, 193.75 * 0.09290304, 1.225);
    let vs_kt = (2.0 * w / (rho * s * 1.0)).sqrt() / (1852.0 / 3600.0);
    // 1e-5: the ISA sea-level density is 1.2250 to five digits (p0/(R T0) = 1.224999...).
    assert!((num(loiter, "stall_speed_kt") / vs_kt - 1.0).abs() < 1e-5);
    assert!((num(loiter, "speed_kt") / (1.2 * vs_kt) - 1.0).abs() < 1e-5);
    assert!((num(loiter, "cl") - 1.0 / 1.44).abs() < 1e-9);
    let warnings = v["warnings"].to_string();
    assert!(
        warnings.contains("too close to the stall speed"),
        "{warnings}"
    );
    for c in v["cross"].as_array().unwrap() {
        if c["segment"] == "slow" {
            assert_eq!(c["feasible"], false);
            assert!(c["note"].as_str().unwrap().contains("above its cl_max"));
        }
    }
}

/// Climb and cruise segments (hand arithmetic): a climb at rate `w` and airspeed `V` needs
/// thrust = level-flight drag + W w/V (sin gamma = w/V); a cruise is level flight at its
/// speed, and its `distance` gives its duration (distance/speed).
#[test]
fn climb_and_cruise_segments() {
    let text = std::fs::read_to_string(root().join("missions/tbm850-loiter-dash.toml")).unwrap();
    let extra = "\n[[segment]]\nname = \"climb\"\nkind = \"climb\"\nspeed = \"150 kt\"\nclimb_rate = \"1500 ft/min\"\nrpm = 2000\naltitude = \"0 ft\"\nduration = \"10 min\"\n\n[[segment]]\nname = \"cruise\"\nkind = \"cruise\"\nspeed = \"250 kt\"\ndistance = \"926 km\"\nrpm = 2000\naltitude = \"0 ft\"\n";
    let (_d, path) = crate::common::mission_in_tempdir(&(text + extra));
    let v = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    check_climb_cruise(&v, 926_000.0);
}

fn check_climb_cruise(v: &serde_json::Value, distance_m: f64) {
    let seg = |name: &str| {
        v["segments"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["name"] == name)
            .unwrap()
            .clone()
    };
    let (climb, cruise) = (seg("climb"), seg("cruise"));
    let (w, s) = (7394.0 * 4.4482216152605f64, 193.75 * 0.09290304f64);
    let cd0 = v["cd0"].as_f64().unwrap();
    let rho = 1.225f64;
    let v_climb = 150.0 * 1852.0 / 3600.0;
    let qs = 0.5 * rho * v_climb * v_climb * s;
    let cl = w / qs;
    let drag = (cd0 + cl * cl / (std::f64::consts::PI * 0.8 * 8.216)) * qs;
    let sin_gamma = (1500.0 * 0.3048 / 60.0) / v_climb;
    // 1e-5: the ISA sea-level density is 1.2250 to five digits.
    let want = drag + w * sin_gamma;
    assert!(
        (num(&climb, "thrust_n") / want - 1.0).abs() < 1e-5,
        "{} vs {want}",
        num(&climb, "thrust_n")
    );
    let v_cruise = 250.0 * 1852.0 / 3600.0;
    assert!((num(&cruise, "duration_s") - distance_m / v_cruise).abs() < 1e-6);
    let qs = 0.5 * rho * v_cruise * v_cruise * s;
    let cl = w / qs;
    let drag = (cd0 + cl * cl / (std::f64::consts::PI * 0.8 * 8.216)) * qs;
    assert!((num(&cruise, "thrust_n") / drag - 1.0).abs() < 1e-5);
    assert_eq!(climb["kind"], "climb");
}

/// `[[reference]]`: published values stand beside the study's in JSON, the terminal and
/// report.md, and bad references name the field.
#[test]
fn references_stand_beside_the_studys_values() {
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let v = run_json(&["mission", m.to_str().unwrap(), "--format", "json"]);
    let refs = v["references"].as_array().unwrap();
    let find = |seg: &str, blade: &str, q: &str| {
        refs.iter()
            .find(|r| r["segment"] == seg && r["blade"] == blade && r["quantity"] == q)
            .unwrap_or_else(|| panic!("{seg} {blade} {q}"))
    };
    // The study's own numbers, from the same JSON's segments and cross objects.
    let dash = &v["segments"][0];
    let r = find("dash", "dash", "cp");
    assert_eq!(r["published"].as_f64(), Some(0.2118));
    // The own blade flown at its segment: its design's CP to the pitch solver's 1e-10.
    assert!(
        (num(r, "proptrade") / num(dash, "cp") - 1.0).abs() < 1e-10,
        "{r}"
    );
    let cross = v["cross"].as_array().unwrap();
    let at = |b: &str, s: &str| {
        cross
            .iter()
            .find(|c| c["blade"] == b && c["segment"] == s)
            .unwrap()
    };
    let extra = num(at("dash", "loiter"), "power_hp") - num(at("loiter", "loiter"), "power_hp");
    let r = find("loiter", "dash", "power_vs_own_hp");
    assert!((num(r, "proptrade") - extra).abs() < 1e-9, "{r}");
    assert!((num(r, "difference") - (extra - 10.0)).abs() < 1e-9);
    let text =
        std::fs::read_to_string(root().join("reports/tbm850-loiter-dash/report.md")).unwrap();
    assert!(text.contains("## Against the published values"));
    for (bad, says) in [
        ("segment = \"dash\"\nbogus = 1", "bogus"),
        ("segment = \"nowhere\"\ncp = 1", "nowhere"),
        ("segment = \"dash\"\npower_vs_own_hp = 1", "give the blade"),
        ("segment = \"dash\"", "states no value"),
    ] {
        let text = std::fs::read_to_string(&m).unwrap()
            + &format!("\n[[reference]]\nsource = \"x\"\n{bad}\n");
        let (_d, path) = crate::common::mission_in_tempdir(&text);
        let o = run(&["mission", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains("reference[4]") && e.contains(says), "{bad}: {e}");
    }
}

/// Warnings people read (issue 22, item 14): on every bundled mission, at most one line per
/// kind of warning and segment, and a station warning that holds at several stations says
/// how many and their span.
#[test]
fn bundled_missions_warn_once_per_kind_and_segment() {
    let kinds = [
        "drag-divergence",
        "stalled",
        "stall bound",
        "works at Cl",
        "outside its polar files",
        "beyond its polar table",
        "tip Mach",
    ];
    for name in [
        "tbm850-loiter-dash.toml",
        "tbm850-isr-patrol.toml",
        "beech1900d-takeoff-climb-cruise.toml",
    ] {
        let path = root().join("missions").join(name);
        let v = crate::common::run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
        let warnings: Vec<String> = v["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w.as_str().unwrap().to_string())
            .collect();
        let segments: Vec<String> = v["segments"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["name"].as_str().unwrap().to_string())
            .collect();
        for segment in &segments {
            for kind in kinds {
                let prefix = format!("segment {segment}: ");
                let n = warnings
                    .iter()
                    .filter(|w| w.starts_with(&prefix) && w.contains(kind))
                    .count();
                assert!(
                    n <= 1,
                    "{name}, {segment}, {kind}: {n} lines in {warnings:#?}"
                );
            }
        }
        for w in warnings.iter().filter(|w| w.contains("drag-divergence")) {
            assert!(w.contains(" of 40 stations, x = "), "{name}: {w}");
        }
    }
}

/// Issue 40, item 4: each design carries its stations (Cl, angle of attack, Mach, Reynolds
/// number) in JSON `design_stations`, in the `design_stations` table and in `lift.svg`. The
/// rows are checked against another command: the blade file the study writes, analysed by
/// `analyze` at the segment's condition in the same wake, gives every station's Cl, angle
/// of attack, Mach and Reynolds number again (to 1e-6: the blade file's angles carry 12
/// significant digits).
#[test]
fn designs_carry_their_stations_and_analyze_agrees() {
    let m = root().join("missions/tbm850-isr-patrol.toml");
    let (_dir, out, json) = mission_with_out(&m);
    let rows = json["design_stations"].as_array().unwrap();
    let climb = json["segments"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == "climb")
        .unwrap();
    let ours: Vec<&serde_json::Value> = rows.iter().filter(|r| r["segment"] == "climb").collect();
    assert_eq!(ours.len(), 40);
    let (header, csv) = read_csv(&out.join("design_stations.csv"));
    assert_eq!(csv.len(), rows.len());
    assert!(
        header.starts_with(&["segment".to_string(), "x".to_string()])
            && header.contains(&"cl".to_string())
    );
    assert!(
        std::fs::read_to_string(out.join("lift.svg"))
            .unwrap()
            .contains("climb blade")
    );
    let blade = out.join("blades/climb.toml");
    let analysed = run_json(&[
        "analyze",
        blade.to_str().unwrap(),
        "-J",
        &format!("{}", climb["advance_ratio"].as_f64().unwrap()),
        "--rpm",
        &format!("{}", climb["rpm"].as_f64().unwrap()),
        "--altitude",
        &format!("{} m", climb["altitude_m"].as_f64().unwrap()),
        "--wake",
        "displaced",
        "--format",
        "json",
    ]);
    let stations = analysed["stations"].as_array().unwrap();
    assert_eq!(stations.len(), ours.len());
    for (a, d) in stations.iter().zip(&ours) {
        for key in ["x", "cl", "alpha_deg", "mach"] {
            let (u, v) = (a[key].as_f64().unwrap(), d[key].as_f64().unwrap());
            assert!(
                (u - v).abs() <= 1e-6,
                "{key} at x = {}: analyze {u}, design {v}",
                d["x"]
            );
        }
        let (u, v) = (
            a["reynolds"].as_f64().unwrap(),
            d["reynolds"].as_f64().unwrap(),
        );
        assert!(
            (u - v).abs() <= 1e-6 * v,
            "Re at x = {}: {u} against {v}",
            d["x"]
        );
    }
}

/// Issue 40, item 4: a blade file records the model it was designed with
/// (`[propeller.model]`), and `analyze` uses it unless told otherwise: the light-wake TBM
/// loiter-dash study's dash blade, re-analysed without options at the dash's condition,
/// gives the study's CT and CP (to 1e-9: the file's angles carry 17 digits), where the
/// default displaced wake would give other numbers; asked for the displaced wake, it says
/// the blade was designed in the light one.
#[test]
fn a_blade_file_is_analysed_in_the_model_it_was_designed_with() {
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let (_dir, out, json) = mission_with_out(&m);
    let dash = json["segments"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == "dash")
        .unwrap();
    let blade = out.join("blades/dash.toml");
    let text = std::fs::read_to_string(&blade).unwrap();
    assert!(
        text.contains("[propeller.model]\nwake = \"light\""),
        "{text}"
    );
    let analyse = |extra: &[&str]| {
        let j = format!("{}", dash["advance_ratio"].as_f64().unwrap());
        let rpm = format!("{}", dash["rpm"].as_f64().unwrap());
        let alt = format!("{} m", dash["altitude_m"].as_f64().unwrap());
        let mut args = vec!["analyze", blade.to_str().unwrap(), "-J", &j, "--rpm", &rpm];
        args.extend_from_slice(&["--altitude", &alt, "--format", "json"]);
        args.extend_from_slice(extra);
        run_json(&args)
    };
    let plain = analyse(&[]);
    for key in ["ct", "cp"] {
        let (a, d) = (plain[key].as_f64().unwrap(), dash[key].as_f64().unwrap());
        assert!(
            (a - d).abs() <= 1e-9 * d,
            "{key}: analyze {a}, the study's {d}"
        );
    }
    assert_eq!(plain["wake"], "light");
    let displaced = analyse(&["--wake", "displaced"]);
    assert!(
        (displaced["ct"].as_f64().unwrap() - plain["ct"].as_f64().unwrap()).abs() > 1e-4,
        "the wakes agree: the check above could not fail"
    );
    let warned = displaced["warnings"].as_array().unwrap().iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("designed with the light wake") && w.contains("analysed with the displaced wake")
    });
    assert!(warned, "{}", displaced["warnings"]);
}
