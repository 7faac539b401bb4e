//! Bad input through the binary: exit code 2, a one-line message that names the problem,
//! no panic, and nothing on stdout that looks like a result.

use crate::common::{beech_path, root, run};

/// The bundled Beech blade: every case below edits one line of it.
fn prop() -> String {
    std::fs::read_to_string(beech_path()).unwrap()
}

/// Runs `analyze` (or `optimize`) on a propeller text and checks the failure.
fn fails(prop_text: &str, command: &str, extra: &[&str], expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.toml");
    std::fs::write(&path, prop_text).unwrap();
    let mut args = vec![command, path.to_str().unwrap()];
    args.extend_from_slice(extra);
    let out = run(&args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "stdout not empty for {args:?}");
    assert!(!stderr.contains("panicked"), "panic for {args:?}: {stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "one line: {stderr}");
    for e in expect {
        assert!(
            stderr.contains(e),
            "{args:?}: '{stderr}' should mention '{e}'"
        );
    }
}

const TAKEOFF: [&str; 4] = ["-J", "0.7173", "--rpm", "1725"];

#[test]
fn propeller_file_errors_name_the_field() {
    let cases: Vec<(String, Vec<&str>)> = vec![
        (
            prop().replace("diameter = \"110 in\"\n", ""),
            vec!["propeller.diameter", "missing"],
        ),
        (
            prop().replace("\"110 in\"", "\"110 furlong\""),
            vec!["propeller.diameter", "unknown unit"],
        ),
        (
            prop().replace("\"110 in\"", "\"110 hp\""),
            vec!["propeller.diameter", "power"],
        ),
        (
            prop().replace("hub_ratio = 0.2", "hub_ratio = 1.0"),
            vec!["propeller.hub_ratio"],
        ),
        (
            prop().replace("x = [0.2, 1.0]", "x = [1.0, 0.2]"),
            vec!["propeller.span.x", "increasing"],
        ),
        (
            prop().replace("[0.40, 0.05]", "[0.40, 0.2, 0.05]"),
            vec!["propeller.span.thickness_ratio", "3 values"],
        ),
        (
            prop().replace("\"9 in\"", "\"-9 in\""),
            vec!["propeller.span.chord", "positive"],
        ),
        (
            prop().replace("blades = 4", "blades = 0"),
            vec!["propeller.blades"],
        ),
        (
            prop().replace("blades = 4", "blades = [4"),
            vec!["malformed TOML"],
        ),
        (
            prop().replace("cd_min", "cdmin"),
            vec!["propeller.span.cdmin", "unknown key"],
        ),
        (
            prop().replace("\"110 in\"", "110"),
            vec!["propeller.diameter", "unit"],
        ),
        (
            prop().replace("x = [0.2, 1.0]", "x = [0.3, 1.0]"),
            vec!["propeller.span.x", "cover"],
        ),
    ];
    for (text, expect) in cases {
        fails(&text, "analyze", &TAKEOFF, &expect);
    }
}

#[test]
fn condition_and_target_errors() {
    fails(
        &prop(),
        "analyze",
        &["-J", "0", "--rpm", "1725", "--wake", "light"],
        &["advance ratio", "light wake", "displaced"],
    );
    fails(
        &prop(),
        "optimize",
        &["-J", "0", "--rpm", "1725"],
        &["zero speed", "maximum efficiency", "--power"],
    );
    fails(
        &prop(),
        "analyze",
        &["--advance-ratio=-1", "--rpm", "1725"],
        &["advance ratio"],
    );
    fails(
        &prop(),
        "analyze",
        &["-J", "0.7", "--rpm", "1725", "--altitude", "30 km"],
        &["altitude"],
    );
    fails(
        &prop(),
        "analyze",
        &["-J", "0.7", "--rpm", "1725", "--altitude", "3 kt"],
        &["--altitude", "speed"],
    );
    // Tip speed 9000 rpm * pi * 2.794 m / 60 = 1317 m/s: supersonic sections.
    fails(
        &prop(),
        "analyze",
        &["-J", "0.7", "--rpm", "9000"],
        &["Mach", "x = "],
    );
    fails(
        &prop(),
        "analyze",
        &["-J", "0.7173", "--rpm", "1725", "--power-coefficient", "50"],
        &["power coefficient", "where the blade thrusts", "takes from"],
    );
    fails(
        &prop(),
        "analyze",
        &["-J", "0.7173", "--rpm", "1725", "--stations", "1"],
        &["stations"],
    );
    fails(
        &prop().replace("beta = [\"60 deg\", \"20 deg\"]\n", ""),
        "analyze",
        &TAKEOFF,
        &["beta"],
    );
}

#[test]
fn optimizer_errors() {
    fails(
        &prop(),
        "optimize",
        &["-J", "0.7173", "--rpm", "1725", "--power-coefficient", "5"],
        &["power coefficient", "spans"],
    );
    fails(
        &prop(),
        "optimize",
        &["-J", "0.7173", "--rpm", "1725", "--thrust-coefficient", "3"],
        &["thrust coefficient", "spans"],
    );
    fails(
        &prop(),
        "optimize",
        &["-J", "0.7173", "--rpm", "1725", "--thrust-coefficient=-0.1"],
        &["--thrust-coefficient", "zero or positive"],
    );
    fails(
        &prop(),
        "optimize",
        &["-J", "0.7173", "--rpm", "1725", "--multiplier", "0"],
        &["multiplier must be positive"],
    );
    fails(
        &prop(),
        "optimize",
        &["-J", "0.7173", "--rpm", "1725", "--multiplier=-1"],
        &["multiplier must be positive"],
    );
    fails(
        &prop(),
        "optimize",
        &["-J", "0.7173", "--rpm", "1725", "--power", "9000 hp"],
        // In the units given, the family's range too, and what would bring it in reach.
        &[
            "a power of 6711.3 kW (9000.0 hp)",
            "hp) to ",
            "raise the rpm or the diameter",
        ],
    );
    fails(
        &prop(),
        "optimize",
        &["-J", "0.7173", "--rpm", "1725", "--thrust", "20000 lbf"],
        &[
            "a thrust of 88964.4 N (20000.0 lbf)",
            "lbf) to ",
            "fly slower",
        ],
    );
}

#[test]
fn missing_file_and_unknown_flag() {
    let out = run(&["analyze", "no/such/file.toml", "-J", "1", "--rpm", "1500"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/file.toml"));
    let beech = beech_path();
    let out = run(&[
        "analyze",
        beech.to_str().unwrap(),
        "-J",
        "1",
        "--rpm",
        "1500",
        "--tip-loss",
        "magic",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
}

/// One lower bound of the light wake's advance ratio for every tip-loss model (issue 22,
/// item 5; issue 36): a near-static J is refused by `analyze` and `optimize` in the light
/// wake with Goldstein's, Prandtl's or no tip loss alike, naming the bound, the light wake
/// and the displaced one, which flies there (`static_thrust.rs`); just above it every model
/// flies, with thrust.
#[test]
fn a_near_static_advance_ratio_is_refused_by_every_model() {
    let bound = proptrade::aero::strip::condition::MIN_ADVANCE_RATIO;
    assert!((bound - 0.02 * std::f64::consts::PI).abs() < 1e-15);
    for tip_loss in ["goldstein", "prandtl", "none"] {
        for command in ["analyze", "optimize"] {
            let extra = [
                "-J",
                "1e-6",
                "--rpm",
                "1700",
                "--tip-loss",
                tip_loss,
                "--wake",
                "light",
            ];
            fails(
                &prop(),
                command,
                &extra,
                &["advance ratio", "0.0628", "light wake", "displaced"],
            );
        }
        let beech = beech_path();
        let above = format!("{}", bound * 1.001);
        let out = run(&[
            "analyze",
            beech.to_str().unwrap(),
            "-J",
            &above,
            "--rpm",
            "1700",
            "--tip-loss",
            tip_loss,
            "--wake",
            "light",
            "--format",
            "json",
        ]);
        assert!(
            out.status.success(),
            "{tip_loss}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let ct = v["coefficients"]["ct"]
            .as_f64()
            .or_else(|| v["ct"].as_f64());
        assert!(ct.is_some_and(|ct| ct > 0.0), "{tip_loss}: {v}");
    }
}

/// A design no propeller file may hold is refused (issue 22, item 3): at a high advance
/// ratio and the most thrust the family gives, the optimum's inboard blade angle passes
/// 90 deg (the helix angle at 89 deg plus the section's angle of attack); the optimiser
/// says so with the station and the limit, as the reader would refuse the written blade.
#[test]
fn an_optimum_beyond_ninety_degrees_is_refused() {
    for prop in ["beech1900d-parametric.toml", "beech1900d-naca4412.toml"] {
        let path = crate::common::root().join("missions/props").join(prop);
        let args = [
            "optimize",
            path.to_str().unwrap(),
            "-J",
            "3",
            "--rpm",
            "600",
            "--multiplier",
            "0.0001",
        ];
        let out = run(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{prop}: {stderr}");
        assert!(out.stdout.is_empty(), "{prop}");
        assert!(
            stderr.contains("blade angle") && stderr.contains("90 deg"),
            "{prop}: {stderr}"
        );
    }
}

/// Issue 39, item 8: a pitch that turns some station beyond 90 deg is refused, as files and
/// optima refuse such angles: the TBM blade at `--pitch "80 deg"` would hold 111 deg at its
/// hub (41 deg of twist above the 0.75 station's 80). At 40 deg every station holds.
#[test]
fn a_pitch_beyond_a_blade_angle_is_refused() {
    let prop = root().join("missions/props/tbm850.toml");
    let at = |pitch: &str| {
        run(&[
            "analyze",
            prop.to_str().unwrap(),
            "-J",
            "1",
            "--rpm",
            "1500",
            "--pitch",
            pitch,
        ])
    };
    let o = at("80 deg");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--pitch") && err.contains("111.1 deg") && err.contains("90 deg"),
        "{err}"
    );
    assert!(at("40 deg").status.success());
}

/// Issue 39, item 8: a negative thrust or power reaches the field's own message (it was
/// taken for a flag: "unexpected argument '-1'"), and a power too small to thrust with says
/// the least propulsive power instead of a range that contains the target. The least is
/// checked against the blade's own CP at the pitch of zero thrust, found from the command
/// line by a brute-force scan of `--pitch` (0.1 deg steps): it lies between the CP of the
/// last braking and the first thrusting pitch.
#[test]
fn a_target_that_is_not_propulsive_is_refused_as_such() {
    let prop = root().join("missions/props/tbm850.toml");
    let p = prop.to_str().unwrap();
    let base = ["analyze", p, "--speed", "150 kt", "--rpm", "2000"];
    let with = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        run(&args)
    };
    for (flag, value, bound) in [
        ("--thrust", "-100 N", "zero or positive"),
        ("--power", "-5 hp", "positive"),
        ("--thrust-coefficient", "-0.01", "zero or positive"),
    ] {
        let o = with(&[flag, value]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(
            err.contains(&format!("{flag}: {value} must be {bound}")),
            "{flag} {value}: {err}"
        );
    }
    let o = with(&["--power", "20 hp"]);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("brake or windmill"), "{err}");
    let least: f64 = err
        .split("below ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("no least power in: {err}"));
    let at = |pitch: f64| {
        let o = with(&["--pitch", &format!("{pitch} deg"), "--format", "json"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        (v["ct"].as_f64().unwrap(), v["cp"].as_f64().unwrap())
    };
    let (mut pitch, mut last) = (10.0, at(10.0));
    assert!(last.0 < 0.0, "the scan starts braking: {last:?}");
    loop {
        let next = at(pitch + 0.1);
        if next.0 > 0.0 {
            assert!(
                last.1 <= least && least <= next.1,
                "least {least} outside {} .. {} at {pitch} deg",
                last.1,
                next.1
            );
            break;
        }
        (pitch, last) = (pitch + 0.1, next);
        assert!(pitch < 60.0, "no thrust up to 60 deg");
    }
}

/// Issue 40, item 4: a blade file's record of its design model (`[propeller.model]`) is
/// checked where it is used, naming the field: a word that is not an option's, stations out
/// of range, a key the record does not have.
#[test]
fn a_blade_files_model_record_names_its_field() {
    for (record, expect) in [
        ("wake = \"heavy\"", vec!["propeller.model.wake", "'heavy'"]),
        (
            "tip_loss = \"betz\"",
            vec!["propeller.model.tip_loss", "'betz'"],
        ),
        (
            "stations = 3",
            vec!["propeller.model.stations", "3 must be from 4 to 2000"],
        ),
        (
            "stations = 0",
            vec!["propeller.model.stations", "must be positive"],
        ),
        ("wakes = \"light\"", vec!["propeller.model", "wakes"]),
    ] {
        let text = format!("{}\n[propeller.model]\n{record}\n", prop());
        fails(
            &text,
            "analyze",
            &["-J", "0.7173", "--rpm", "1725"],
            &expect,
        );
    }
}
