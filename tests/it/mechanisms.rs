//! Issue 20: mechanisms a designer could build, through the binary on the bundled TBM
//! loiter-dash mission and variants of it: the bounds, the limits of no and unlimited
//! authority, every setting inside its limit, and the file's errors.

use crate::common::*;
use serde_json::Value;

/// The bundled TBM loiter-dash mission without its mechanisms, with `mechanisms` (TOML)
/// appended instead.
fn tbm_with(mechanisms: &str) -> String {
    let text = std::fs::read_to_string(tbm_mission()).unwrap();
    let base = &text[..text
        .find("[[mechanism]]")
        .expect("the bundled mission has mechanisms")];
    format!("{base}\n{mechanisms}")
}

fn mechanisms_of(text: &str) -> Vec<Value> {
    let (_dir, path) = mission_in_tempdir(text);
    let json = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    json["mechanisms"]
        .as_array()
        .expect("JSON mechanisms")
        .clone()
}

fn row<'a>(rows: &'a [Value], name: &str) -> &'a Value {
    rows.iter()
        .find(|r| r["name"] == name)
        .unwrap_or_else(|| panic!("no row {name}"))
}

/// The bundled mission: the best fixed row is the verdict's best fixed blade and the ideal
/// row its variable-twist blade. Their lost energy at the design points is the verdict's
/// (the same blades flown at the same points, to the last digits); their shaft energy, the
/// measure of the headline of a mission without an sfc, is the energy table's, and the
/// ideal's saving and break-even mass are the headline's (issue 35: one definition).
#[test]
fn the_bundled_mission_sets_its_mechanisms_between_the_bounds() {
    let json = run_json(&["mission", &tbm_mission(), "--format", "json"]);
    let v = &json["verdict"];
    let rows = json["mechanisms"].as_array().unwrap();
    let (fixed, ideal) = (
        row(rows, "best fixed blade"),
        row(rows, "ideal variable twist"),
    );
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
    assert!(close(
        num(fixed, "lost_energy_j"),
        num(v, "best_fixed_loss_j")
    ));
    assert!(close(
        num(ideal, "lost_energy_j"),
        num(v, "variable_twist_loss_j")
    ));
    let energy = json["energy"].as_array().unwrap();
    let shaft = |blade: &str| {
        num(
            energy.iter().find(|e| e["blade"] == blade).unwrap(),
            "shaft_energy_j",
        )
    };
    assert!(close(num(fixed, "shaft_energy_j"), shaft("best fixed")));
    assert!(close(num(ideal, "shaft_energy_j"), shaft("variable twist")));
    assert_eq!(v["measure"], "shaft-energy");
    assert!(close(
        num(ideal, "saving_percent"),
        num(v, "shaft_energy_saving_percent")
    ));
    assert!(close(
        num(ideal, "break_even_mass_kg"),
        num(v, "break_even_mass_kg")
    ));
    assert_eq!(num(fixed, "fraction_of_ideal"), 0.0);
    for name in ["root torsion", "limited twist", "camber flap"] {
        let m = row(rows, name);
        let f = num(m, "fraction_of_ideal");
        // A mechanism is a subset of the ideal and contains the best fixed blade.
        assert!((0.0..=1.0 + 1e-9).contains(&f), "{name}: {f}");
        assert!(f > 0.01, "{name} keeps {f} of the ideal");
        let limit = num(m, "limit_deg");
        for s in m["segments"].as_array().unwrap() {
            for u in s["settings_deg"].as_array().unwrap() {
                assert!(u.as_f64().unwrap().abs() <= limit + 1e-12, "{name}: {s}");
            }
        }
    }
}

/// No authority is the best fixed blade; an unlimited twist (30 deg, the file's largest,
/// far beyond what the ideal asks) keeps the ideal's saving to 0.1% of it (the issue's
/// bound); a larger authority never keeps less.
#[test]
fn authority_limits_bound_the_saving() {
    let rows = mechanisms_of(&tbm_with(
        r#"
[[mechanism]]
name = "none"
kind = "twist-modes"
modes = ["linear", "quadratic"]
limit = "0 deg"

[[mechanism]]
name = "unlimited"
kind = "twist-limited"
limit = "30 deg"

[[mechanism]]
name = "half"
kind = "twist-limited"
limit = "0.5 deg"

[[mechanism]]
name = "one"
kind = "twist-limited"
limit = "1 deg"
"#,
    ));
    let fixed = num(row(&rows, "best fixed blade"), "lost_energy_j");
    assert_eq!(num(row(&rows, "none"), "lost_energy_j"), fixed);
    let unlimited = num(row(&rows, "unlimited"), "fraction_of_ideal");
    assert!(
        (unlimited - 1.0).abs() <= 1e-3,
        "unlimited keeps {unlimited}"
    );
    let (half, one) = (
        num(row(&rows, "half"), "fraction_of_ideal"),
        num(row(&rows, "one"), "fraction_of_ideal"),
    );
    assert!(
        0.0 < half && half <= one && one <= unlimited + 1e-12,
        "{half} {one} {unlimited}"
    );
}

/// The files: the mechanism tables in CSV, Parquet and Markdown, and report.md's section.
#[test]
fn the_mechanism_tables_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = run(&["mission", &tbm_mission(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for stem in ["mechanisms", "mechanism_segments"] {
        for ext in ["csv", "parquet", "md"] {
            assert!(out.join(format!("{stem}.{ext}")).exists(), "{stem}.{ext}");
        }
    }
    let (header, rows) = read_csv(&out.join("mechanisms.csv"));
    assert!(header.contains(&"fraction_of_ideal".to_string()));
    assert_eq!(rows.len(), 5, "best fixed, three mechanisms, ideal");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Mechanisms a designer could build"));
    let terminal = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(terminal.contains("root torsion") && terminal.contains("of ideal"));
}

/// Errors name the field and what would be valid.
#[test]
fn mechanism_errors_name_the_field() {
    for (text, expect) in [
        (
            "name = \"m\"\nkind = \"twist\"\nlimit = \"1 deg\"",
            "mechanism[0].kind",
        ),
        (
            "name = \"m\"\nkind = \"camber-flap\"\nlimit = \"1 deg\"",
            "mechanism[0].chord_fraction",
        ),
        (
            "name = \"m\"\nkind = \"camber-flap\"\nlimit = \"1 deg\"\nchord_fraction = 0.7\nx_start = 0.5",
            "from 0.05 to 0.5",
        ),
        (
            "name = \"m\"\nkind = \"camber-flap\"\nlimit = \"1 deg\"\nchord_fraction = 0.2\nx_start = 0.5\nx_end = 0.4",
            "mechanism[0].x_end",
        ),
        (
            "name = \"m\"\nkind = \"camber-flap\"\nlimit = \"1 deg\"\nchord_fraction = 0.2\nx_start = 0.1",
            "inside the hub",
        ),
        (
            "name = \"m\"\nkind = \"camber-flap\"\nlimit = \"1 deg\"\nchord_fraction = 0.2\nx_start = 0.5\nmodes = [\"linear\"]",
            "modes",
        ),
        (
            "name = \"m\"\nkind = \"twist-limited\"",
            "mechanism[0].limit",
        ),
        (
            "name = \"m\"\nkind = \"twist-limited\"\nlimit = \"40 deg\"",
            "from 0 to 30 deg",
        ),
        (
            "name = \"m\"\nkind = \"twist-limited\"\nlimit = \"-1 deg\"",
            "from 0 to 30 deg",
        ),
        (
            "name = \"m\"\nkind = \"twist-limited\"\nlimit = \"1 m\"",
            "mechanism[0].limit",
        ),
        (
            "name = \"m\"\nkind = \"twist-modes\"\nlimit = \"1 deg\"",
            "modes",
        ),
        (
            "name = \"m\"\nkind = \"twist-modes\"\nmodes = [\"cubic\"]\nlimit = \"1 deg\"",
            "mechanism[0].modes[0]",
        ),
        (
            "name = \"m\"\nkind = \"twist-limited\"\nlimit = \"1 deg\"\nmodes = [\"linear\"]",
            "modes",
        ),
        (
            "name = \"m\"\nkind = \"twist-modes\"\nlimit = \"1 deg\"\n[[mechanism.mode]]\nx = [0.0, 0.1]\nshape = [1.0, 0.0]",
            "zero on the blade",
        ),
        (
            "name = \"m\"\nkind = \"twist-modes\"\nlimit = \"1 deg\"\n[[mechanism.mode]]\nx = [0.5, 0.4]\nshape = [1.0, 0.0]",
            "rise strictly",
        ),
    ] {
        let (_dir, path) = mission_in_tempdir(&tbm_with(&format!("[[mechanism]]\n{text}\n")));
        let o = run(&["mission", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "accepted: {text}");
        assert!(err.contains(expect), "{text}: {err}");
    }
}

/// `--authority`: every mechanism at every limit, the saving kept never falling as the
/// authority grows (each limit started from the one before; to round-off, 1e-9), no
/// authority keeping nothing, and the curve written as a table and a plot.
#[test]
fn authority_curves_rise_with_the_authority() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let json = run_json(&[
        "mission",
        &tbm_mission(),
        "--authority",
        "0,0.25,1,3",
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let points = json["authority"].as_array().unwrap();
    assert_eq!(points.len(), 3 * 4, "three mechanisms at four limits");
    for name in ["root torsion", "limited twist", "camber flap"] {
        let curve: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p["mechanism"] == name)
            .map(|p| (num(p, "limit_deg"), num(p, "fraction_of_ideal")))
            .collect();
        assert_eq!(curve.len(), 4);
        assert_eq!(curve[0], (0.0, 0.0), "{name}: no authority keeps nothing");
        for w in curve.windows(2) {
            assert!(
                w[0].0 < w[1].0 && w[1].1 >= w[0].1 - 1e-9,
                "{name}: {curve:?}"
            );
        }
    }
    for file in [
        "authority.csv",
        "authority.parquet",
        "authority.md",
        "authority.svg",
    ] {
        assert!(out.join(file).exists(), "{file}");
    }
}

#[test]
fn authority_errors_name_the_flag() {
    let beech = root().join("missions/beech1900d-takeoff-climb-cruise.toml");
    for (args, expect) in [
        (
            vec![tbm_mission(), "--authority".into(), "40".into()],
            "from 0 to 30 deg",
        ),
        (
            vec![tbm_mission(), "--authority".into(), "-1".into()],
            "from 0 to 30 deg",
        ),
        (
            vec![
                beech.to_str().unwrap().into(),
                "--authority".into(),
                "1".into(),
            ],
            "no [[mechanism]]",
        ),
    ] {
        let mut full = vec!["mission".to_string()];
        full.extend(args);
        let o = run(&full);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            !o.status.success() && err.contains("--authority") && err.contains(expect),
            "{full:?}: {err}"
        );
    }
}

/// With `--out`, every mechanism's blade in every segment is a propeller file that
/// `analyze`, re-pitched there to the segment's constraint, flies at the mechanism's own
/// power and thrust (to 1e-8: angles pass through decimal degrees and the blade is
/// re-sampled at the stations); the root-torsion blades of two segments differ by a
/// multiple of the linear mode (and their collectives), at most twice its limit.
#[test]
fn mechanism_blades_are_written_and_fly_back() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let json = run_json(&[
        "mission",
        &tbm_mission(),
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let segments = json["segments"].as_array().unwrap();
    let rows = json["mechanisms"].as_array().unwrap();
    for name in ["root torsion", "limited twist"] {
        let m = row(rows, name);
        for s in m["segments"].as_array().unwrap() {
            let seg = segments.iter().find(|g| g["name"] == s["segment"]).unwrap();
            let file = out.join(format!(
                "blades/{}-{}.toml",
                name.replace(' ', "-"),
                s["segment"].as_str().unwrap()
            ));
            let constraint = if seg["evaluate"] == "thrust" {
                ["--thrust".to_string(), format!("{} N", num(s, "thrust_n"))]
            } else {
                ["--power".to_string(), format!("{} hp", num(s, "power_hp"))]
            };
            let a = analyze_at_segment(&file, seg, &[&constraint[0], &constraint[1]]);
            for (key, want) in [
                ("power_hp", num(s, "power_hp")),
                ("thrust_n", num(s, "thrust_n")),
            ] {
                let got = num(&a, key);
                assert!(
                    (got / want - 1.0).abs() < 1e-8,
                    "{name} {}: {key} {got} vs {want}",
                    s["segment"]
                );
            }
        }
    }
    // Root torsion: beta_dash(x) - beta_loiter(x) = (a_dash - a_loiter) (1 - x)/(1 - x_hub)
    // plus the collectives' difference (the value at the tip, where the mode is zero).
    let load = |seg: &str| {
        proptrade::propeller::Propeller::load(&out.join(format!("blades/root-torsion-{seg}.toml")))
            .unwrap()
    };
    let (dash, loiter) = (load("dash"), load("loiter"));
    let diff = |x: f64| dash.blade_angle(x).unwrap() - loiter.blade_angle(x).unwrap();
    let hub = dash.hub_ratio;
    let amplitude = |x: f64| (diff(x) - diff(1.0)) / ((1.0 - x) / (1.0 - hub));
    let a = amplitude(hub);
    let limit = num(row(rows, "root torsion"), "limit_deg").to_radians();
    assert!(a.abs() <= 2.0 * limit * (1.0 + 1e-9), "{a}");
    for x in [0.3, 0.5, 0.7, 0.9] {
        // Linear interpolation between the written stations of a linear change: exact to
        // the written digits.
        assert!(
            (amplitude(x) - a).abs() < 1e-9,
            "x = {x}: {} against {a}",
            amplitude(x)
        );
    }
}

/// What the ideal asks for: a limited twist with the largest actuation of any segment as
/// its limit can fly every segment's own optimum about the best fixed blade (that is a
/// point of its box), so it keeps the whole ideal saving (to 1e-6 of it: the optimiser's
/// stopping rule); the actuation is centred (its extremes are +-largest).
#[test]
fn a_limited_twist_with_the_ideal_actuation_keeps_the_ideal_saving() {
    let json = run_json(&["mission", &tbm_mission(), "--format", "json"]);
    let actuation = json["actuation"].as_array().unwrap();
    assert_eq!(actuation.len(), 2);
    let mut needed: f64 = 0.0;
    for a in actuation {
        let largest = num(a, "largest_deg");
        let changes: Vec<f64> = a["change_deg"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p[1].as_f64().unwrap())
            .collect();
        let hi = changes.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let lo = changes.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!(
            (hi - largest).abs() < 1e-9 && (lo + largest).abs() < 1e-9,
            "{a}"
        );
        needed = needed.max(largest);
    }
    let rows = mechanisms_of(&tbm_with(&format!(
        "[[mechanism]]\nname = \"enough\"\nkind = \"twist-limited\"\nlimit = \"{} deg\"\n",
        needed * (1.0 + 1e-6)
    )));
    let f = num(row(&rows, "enough"), "fraction_of_ideal");
    assert!(f >= 1.0 - 1e-6, "keeps {f}");
}

/// The break-even mass of a mechanism is the root of its own flights made heavier (issue
/// 35): the ideal's is the headline's, and a mechanism given its own break-even mass as its
/// `mass` nets nothing (checked by a second study, which flies it that heavy: the root's
/// tolerance is 1e-12 of the mission's fuel, the net saving here is held to 1e-6 kg). A
/// mass below it nets a saving that falls with the mass (the ISR patrol, in fuel).
#[test]
fn a_mechanism_mass_enters_its_net_saving_and_break_even() {
    let isr = std::fs::read_to_string(root().join("missions/tbm850-isr-patrol.toml")).unwrap();
    let with_mass = |mass_kg: f64| {
        let text = isr.replace(
            "name = \"root torsion\"\nkind = \"twist-modes\"",
            &format!("name = \"root torsion\"\nmass = \"{mass_kg} kg\"\nkind = \"twist-modes\""),
        );
        assert!(text.contains(&format!("mass = \"{mass_kg} kg\"")));
        let (_dir, path) = mission_in_tempdir(&text);
        run_json(&["mission", path.to_str().unwrap(), "--format", "json"])
    };
    let json = with_mass(4.0);
    let rows = json["mechanisms"].as_array().unwrap();
    let fixed = num(row(rows, "best fixed blade"), "fuel_kg");
    assert!(
        (fixed - num(&json["verdict"], "best_fixed_fuel_kg")).abs() <= 1e-9 * fixed,
        "the best fixed row is the headline's"
    );
    let ideal = row(rows, "ideal variable twist");
    assert!(
        (num(ideal, "break_even_mass_kg") - num(&json["verdict"], "break_even_mass_kg")).abs()
            <= 1e-9 * num(ideal, "break_even_mass_kg")
    );
    let r = row(rows, "root torsion");
    let saving = fixed - num(r, "fuel_kg");
    let be = num(r, "break_even_mass_kg");
    let net4 = num(r, "net_fuel_saving_kg");
    assert!(
        saving > 0.0 && be > 4.0,
        "{saving} kg saved, break-even {be} kg"
    );
    assert!(0.0 < net4 && net4 < saving, "net {net4} of {saving} kg");
    // The net saving is nearly linear in the mass: 4 kg of `be` costs about 4/be of it.
    let linear = saving * (1.0 - 4.0 / be);
    assert!((net4 - linear).abs() <= 0.01 * saving, "{net4} vs {linear}");
    let at_root = with_mass(be);
    let net = num(
        row(at_root["mechanisms"].as_array().unwrap(), "root torsion"),
        "net_fuel_saving_kg",
    );
    assert!(net.abs() <= 1e-6, "{be} kg nets {net} kg");
}

/// A section at a flap deflection through `polar`: its zero-lift angle moves by
/// `-tau eta delta` with Glauert's `tau = 1 - (theta_f - sin theta_f)/pi`, `theta_f =
/// acos(2E - 1)` (closed form here) at chord fractions 0.1 to 0.4, and at the same lift
/// its drag is the unflapped section's plus `k E delta^2`.
#[test]
fn polar_shows_a_deflected_flap() {
    let prop = root().join("missions/props/tbm850.toml");
    let prop = prop.to_str().unwrap();
    let rows = |extra: &[&str], from: f64| -> Vec<(f64, f64, f64)> {
        let (a, b) = (format!("{from}"), format!("{}", from + 1.0));
        let mut args = vec![
            "polar", prop, "--x", "0.75", "--alpha", &a, &b, "0.25", "--format", "csv",
        ];
        args.extend_from_slice(extra);
        let o = run(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .skip(1)
            .map(|l| {
                let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
                (v[0], v[1], v[2])
            })
            .collect()
    };
    let (delta, eta, k) = (4.0f64, 0.8, 0.5);
    for e in [0.1, 0.2, 0.3, 0.4] {
        let theta = (2.0 * e - 1.0f64).acos();
        let tau = 1.0 - (theta - theta.sin()) / std::f64::consts::PI;
        let shift = tau * eta * delta; // deg
        let flap = format!("{e}");
        let flapped = rows(
            &["--flap-chord", &flap, "--flap-deflection", "4 deg"],
            -shift,
        );
        // At alpha = -shift the flapped section has no lift (the paper's linear lift).
        assert!(
            flapped[0].1.abs() < 1e-12,
            "E = {e}: Cl {} at alpha {}",
            flapped[0].1,
            flapped[0].0
        );
        // The unflapped section at alpha + shift: the same lift, less drag by k E delta^2.
        let plain = rows(&[], 0.0);
        let extra = k * e * delta.to_radians().powi(2);
        for (f, p) in flapped.iter().zip(&plain) {
            assert!((f.1 - p.1).abs() < 1e-12, "E = {e}: {f:?} against {p:?}");
            assert!(
                (f.2 - p.2 - extra).abs() < 1e-12,
                "E = {e}: {f:?} against {p:?}"
            );
        }
    }
    let o = run(&[
        "polar",
        prop,
        "--flap-chord",
        "0.7",
        "--flap-deflection",
        "4 deg",
    ]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--flap-chord"));
}

/// Issue 35 on the ISR patrol, in fuel, with its own 850 hp engine and with a 652 hp one
/// that binds the climb: the mechanism table's best fixed and ideal rows are the energy
/// table's best fixed and variable-twist rows (fuel, 1e-9: the same flights), the ideal's
/// saving and break-even mass the headline's; every mechanism flies the mission (its row is
/// there: its flight failed nowhere) and needs no more power than the engine gives at any
/// segment's design point; with `--authority 30` the limited twist keeps the whole ideal
/// (at least 0.999 of it: it holds its settings through a segment where the ideal
/// re-optimises at every step, measured 0.9998).
#[test]
fn mechanism_rows_are_the_headlines_even_where_the_engine_binds() {
    let isr = std::fs::read_to_string(root().join("missions/tbm850-isr-patrol.toml")).unwrap();
    for hp in [850.0, 652.0] {
        let text = isr.replace(
            "max_power = \"850 hp\"",
            &format!("max_power = \"{hp} hp\""),
        );
        assert!(text.contains(&format!("\"{hp} hp\"")));
        let (_dir, path) = mission_in_tempdir(&text);
        let json = run_json(&[
            "mission",
            path.to_str().unwrap(),
            "--authority",
            "30",
            "--format",
            "json",
        ]);
        let rows = json["mechanisms"].as_array().expect("the mechanism table");
        let energy = json["energy"].as_array().unwrap();
        let fuel = |blade: &str| {
            num(
                energy.iter().find(|e| e["blade"] == blade).unwrap(),
                "fuel_kg",
            )
        };
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
        let (fixed, ideal) = (
            row(rows, "best fixed blade"),
            row(rows, "ideal variable twist"),
        );
        assert!(close(num(fixed, "fuel_kg"), fuel("best fixed")), "{hp} hp");
        assert!(
            close(num(ideal, "fuel_kg"), fuel("variable twist")),
            "{hp} hp"
        );
        let v = &json["verdict"];
        assert!(close(
            num(ideal, "saving_percent"),
            num(v, "fuel_saving_percent")
        ));
        if let Some(be) = v["break_even_mass_kg"].as_f64() {
            assert!(close(num(ideal, "break_even_mass_kg"), be));
        }
        for name in ["root torsion", "limited twist", "camber flap"] {
            for s in row(rows, name)["segments"].as_array().unwrap() {
                assert!(
                    num(s, "power_hp") <= hp * (1.0 + 1e-9),
                    "{hp} hp: {name} at {s}"
                );
            }
        }
        let limited = json["authority"]
            .as_array()
            .unwrap()
            .iter()
            .find(|a| a["mechanism"] == "limited twist")
            .unwrap()
            .clone();
        assert!(
            num(&limited, "fraction_of_ideal") >= 0.999,
            "{hp} hp: {limited}"
        );
    }
}

/// Issue 35: a camber flap's blades round-trip. `mission --out` writes
/// `blades/camber-flap-SEGMENT.toml` with the flap as set there (`[propeller.flap]`), and
/// each, analysed at its segment's condition and re-pitched to the thrust the mechanism
/// gives there, needs the mechanism's own power (1e-9: the same blade, flap angle and drag
/// at the same stations, one pitch solve apart). The flap file's polar at a flapped station
/// is the unflapped file's with the same flap given by `polar`'s flags (the same lift and
/// drag, 1e-12), and off the flap it is the plain section's. A bad flap names its field.
#[test]
fn camber_flap_blades_round_trip() {
    let isr = root().join("missions/tbm850-isr-patrol.toml");
    let (dir, out, json) = mission_with_out(&isr);
    let rows = json["mechanisms"].as_array().unwrap();
    let flap = row(rows, "camber flap");
    let segments = json["segments"].as_array().unwrap();
    let mut checked = 0;
    for s in flap["segments"].as_array().unwrap() {
        let name = s["segment"].as_str().unwrap();
        let at = segments.iter().find(|d| d["name"] == name).unwrap();
        let file = out.join(format!("blades/camber-flap-{name}.toml"));
        let text = std::fs::read_to_string(&file).unwrap();
        assert!(text.contains("[propeller.flap]"), "{}", file.display());
        let analysed = run_json(&[
            "analyze",
            file.to_str().unwrap(),
            "-J",
            &format!("{}", num(at, "advance_ratio")),
            "--rpm",
            &format!("{}", num(at, "rpm")),
            "--altitude",
            &format!("{} m", num(at, "altitude_m")),
            "--thrust",
            &format!("{} N", num(s, "thrust_n")),
            "--format",
            "json",
        ]);
        let (p, own) = (num(&analysed, "power_hp"), num(s, "power_hp"));
        assert!(
            (p - own).abs() <= 1e-9 * own,
            "{name}: {p} hp against {own} hp"
        );
        checked += 1;
    }
    assert_eq!(checked, segments.len());

    // polar: the file's flap against the flags' on the unflapped blade.
    let base = out.join("blades/best-fixed.toml");
    let flapped = out.join("blades/camber-flap-dash.toml");
    let csv = |args: &[&str]| -> Vec<Vec<f64>> {
        let o = run(args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect()
    };
    let deflection = {
        let text = std::fs::read_to_string(&flapped).unwrap();
        let line = text
            .lines()
            .find(|l| l.starts_with("deflection = "))
            .unwrap()
            .to_string();
        line.trim_start_matches("deflection = ")
            .trim_matches('"')
            .to_string()
    };
    for (x, on) in [("0.5", true), ("0.9", false)] {
        let from_file = csv(&[
            "polar",
            flapped.to_str().unwrap(),
            "--x",
            x,
            "--format",
            "csv",
        ]);
        let mut args = vec!["polar", base.to_str().unwrap(), "--x", x, "--format", "csv"];
        if on {
            args.extend_from_slice(&["--flap-chord", "0.2", "--flap-deflection", &deflection]);
        }
        let from_flags = csv(&args);
        assert_eq!(from_file.len(), from_flags.len());
        for (a, b) in from_file.iter().zip(&from_flags) {
            for (u, v) in a.iter().zip(b) {
                assert!(
                    (u - v).abs() <= 1e-12 * v.abs().max(1.0),
                    "x = {x}: {a:?} against {b:?}"
                );
            }
        }
    }

    let text = std::fs::read_to_string(&flapped).unwrap().replace(
        &format!("deflection = \"{deflection}\""),
        "deflection = \"40 deg\"",
    );
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, text).unwrap();
    let o = run(&["analyze", bad.to_str().unwrap(), "-J", "1", "--rpm", "2000"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("propeller.flap.deflection") && err.contains("30 deg"),
        "{err}"
    );
}

/// A mechanism that cannot fly the mission is its own row's failure, not the table's
/// (issue 39, item 4): on the ISR patrol with a 650 hp engine every mechanism's design
/// needs a little more than the engine at the climb, so each is left out with the segment
/// and the engine's power named, while the bounds stay and are the headline's.
#[test]
fn a_mechanism_that_cannot_fly_is_its_own_rows_failure() {
    let isr = crate::common::isr_patrol_without_takeoff();
    let text = isr.replace("max_power = \"850 hp\"", "max_power = \"650 hp\"");
    let (_dir, path) = mission_in_tempdir(&text);
    let json = run_json(&["mission", path.to_str().unwrap(), "--format", "json"]);
    let failures = json["mechanism_failures"].as_array().unwrap();
    assert!(!failures.is_empty(), "{json}");
    for f in failures {
        let why = f["reason"].as_str().unwrap();
        assert!(why.contains("'climb'") && why.contains("650.0"), "{why}");
    }
    let rows = json["mechanisms"].as_array().unwrap();
    let energy = json["energy"].as_array().unwrap();
    let fuel = |blade: &str| {
        num(
            energy.iter().find(|e| e["blade"] == blade).unwrap(),
            "fuel_kg",
        )
    };
    let fixed = num(row(rows, "best fixed blade"), "fuel_kg");
    assert!((fixed - fuel("best fixed")).abs() <= 1e-9 * fixed);
    let ideal = num(row(rows, "ideal variable twist"), "fuel_kg");
    assert!((ideal - fuel("variable twist")).abs() <= 1e-9 * ideal);
    assert_eq!(
        rows.len() + failures.len(),
        5,
        "every mechanism is a row or a failure"
    );
    let o = run(&["mission", path.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("left out: root torsion"));
}

/// Issue 39, item 5: linearly dependent twist modes are refused, naming them (two linear
/// modes with a 2 deg limit would move the blade by 4 deg); a linear and a quadratic mode,
/// and a tabulated mode that is not a multiple of them, are independent and accepted.
#[test]
fn dependent_twist_modes_are_refused() {
    let refused = |modes: &str, extra: &str| {
        let text = tbm_with(&format!(
            "[[mechanism]]\nname = \"m\"\nkind = \"twist-modes\"\nmodes = {modes}\nlimit = \"2 deg\"\n{extra}"
        ));
        let (_dir, path) = mission_in_tempdir(&text);
        let o = run(&["mission", path.to_str().unwrap()]);
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    let (code, err) = refused("[\"linear\", \"linear\"]", "");
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("modes[1]") && err.contains("combination of modes[0]"),
        "{err}"
    );
    // A table that is the linear mode scaled (it is scaled to 1 anyway) depends on it too.
    let (code, err) = refused(
        "[\"linear\"]",
        "[[mechanism.mode]]\nx = [0.2, 1.0]\nshape = [2.0, 0.0]\n",
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("mode[0]") && err.contains("modes[0]"), "{err}");
    let (code, err) = refused("[\"linear\", \"quadratic\"]", "");
    assert_eq!(code, Some(0), "{err}");
}

/// Issue 39, item 6: names that collide as file names (`root torsion` and `root-torsion`
/// both give `root-torsion-dash.toml`) overwrote each other's blade files, and a
/// 200-character name failed with "File name too long" after the whole study. Now each
/// blade gets a file of its own (the later one numbered, a long name cut to 80
/// characters): every mechanism's blade at every segment is a file whose header names its
/// own mechanism, and each reads back with `analyze`.
#[test]
fn mechanism_blade_files_never_overwrite_each_other() {
    let long = "l".repeat(200);
    let text = tbm_with(&format!(
        "[[mechanism]]\nname = \"root torsion\"\nkind = \"twist-modes\"\nmodes = [\"linear\"]\nlimit = \"2 deg\"\n\n\
         [[mechanism]]\nname = \"root-torsion\"\nkind = \"twist-limited\"\nlimit = \"1 deg\"\n\n\
         [[mechanism]]\nname = \"{long}\"\nkind = \"twist-limited\"\nlimit = \"0.5 deg\"\n"
    ));
    let (_dir, path) = mission_in_tempdir(&text);
    let out = path.parent().unwrap().join("out");
    let o = run(&[
        "mission",
        path.to_str().unwrap(),
        "--wake",
        "light",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let blades = out.join("blades");
    for (file, mechanism) in [
        ("root-torsion-dash.toml", "mechanism root torsion at"),
        ("root-torsion-dash-2.toml", "mechanism root-torsion at"),
        ("root-torsion-loiter.toml", "mechanism root torsion at"),
        ("root-torsion-loiter-2.toml", "mechanism root-torsion at"),
        (
            &format!("{}.toml", "l".repeat(80)),
            &format!("mechanism {long} at segment dash"),
        ),
        (
            &format!("{}-2.toml", "l".repeat(80)),
            &format!("mechanism {long} at segment loiter"),
        ),
    ] {
        let path = blades.join(file);
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            text.contains(mechanism),
            "{file} is not {mechanism}'s: {text}"
        );
        let a = run(&[
            "analyze",
            path.to_str().unwrap(),
            "-J",
            "1",
            "--rpm",
            "2000",
        ]);
        assert!(
            a.status.success(),
            "{file}: {}",
            String::from_utf8_lossy(&a.stderr)
        );
    }
}

/// Issue 39, item 6: a mechanism named as a row the mechanism table has of its own ("best
/// fixed blade", in any case) gave two rows of that name; it is refused before any work.
#[test]
fn a_mechanism_named_as_a_table_row_is_refused() {
    for name in ["best fixed blade", "Ideal Variable Twist", " given "] {
        let text = tbm_with(&format!(
            "[[mechanism]]\nname = \"{name}\"\nkind = \"twist-limited\"\nlimit = \"1 deg\"\n"
        ));
        let (_dir, path) = mission_in_tempdir(&text);
        let o = run(&["mission", path.to_str().unwrap(), "--wake", "light"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(o.stdout.is_empty(), "{name}");
        assert!(
            err.contains("mechanism[0].name") && err.contains("names a row"),
            "{name}: {err}"
        );
    }
}
