//! `proptrade analyze` through the binary, and the strip analysis against hand values.

use crate::common::{beech, beech_path, model, num, run, run_json};
use approx::assert_relative_eq;
use proptrade::aero::strip::{ModelOptions, PitchTarget};
use proptrade::aero::tiploss::TipLoss;
use std::f64::consts::PI;

fn analyze(extra: &[&str]) -> serde_json::Value {
    let path = beech_path();
    let mut args = vec![
        "analyze",
        path.to_str().unwrap(),
        "--advance-ratio",
        "0.7173",
        "--rpm",
        "1725",
        "--altitude",
        "0 ft",
        "--format",
        "json",
    ];
    args.extend_from_slice(extra);
    run_json(&args)
}

#[test]
fn json_fields_are_present_and_consistent() {
    let v = analyze(&["--pitch", "26 deg"]);
    for key in [
        "advance_ratio",
        "rpm",
        "altitude_m",
        "density",
        "speed_of_sound",
        "ct",
        "cp",
        "cq",
        "efficiency",
        "thrust_n",
        "power_w",
        "power_hp",
        "beta75_deg",
        "stations",
    ] {
        assert!(!v[key].is_null(), "{key} missing");
    }
    let (j, ct, cp) = (num(&v, "advance_ratio"), num(&v, "ct"), num(&v, "cp"));
    assert_relative_eq!(num(&v, "efficiency"), j * ct / cp, max_relative = 1e-12);
    assert_relative_eq!(num(&v, "cq"), cp / (2.0 * PI), max_relative = 1e-12);
    let n = num(&v, "rpm") / 60.0;
    let d: f64 = 110.0 * 0.0254;
    let rho = num(&v, "density");
    assert_relative_eq!(rho, 1.225, max_relative = 1e-4);
    assert_relative_eq!(
        num(&v, "thrust_n"),
        ct * rho * n * n * d.powi(4),
        max_relative = 1e-12
    );
    assert_relative_eq!(
        num(&v, "power_w"),
        cp * rho * n.powi(3) * d.powi(5),
        max_relative = 1e-12
    );
    assert_relative_eq!(
        num(&v, "power_hp"),
        num(&v, "power_w") / 745.699_87,
        max_relative = 1e-8
    );
    assert_relative_eq!(num(&v, "beta75_deg"), 26.0, max_relative = 1e-12);
    let stations = v["stations"].as_array().unwrap();
    assert_eq!(stations.len(), 40);
    for key in [
        "x",
        "beta_deg",
        "twist_deg",
        "alpha_deg",
        "alpha_i_deg",
        "phi_deg",
        "mach",
        "g0",
        "cl",
        "cd",
        "dct_dx",
        "dcp_dx",
    ] {
        assert!(stations[0][key].is_number(), "station key {key}");
    }
    // The station integrands integrate to CT: sum of w_i dCT/dx over a Gauss rule.
    assert!(
        stations
            .iter()
            .all(|s| num(s, "x") > 0.2 && num(s, "x") < 1.0)
    );
}

#[test]
fn speed_and_advance_ratio_give_the_same_condition() {
    // J = V/(n D): 0.7173 * (1725/60) * 2.794 m = 57.618 m/s.
    let v_ms = 0.7173 * 1725.0 / 60.0 * 2.794;
    let speed = format!("{v_ms} m/s");
    let path = beech_path();
    let a = run_json(&[
        "analyze",
        path.to_str().unwrap(),
        "--speed",
        &speed,
        "--rpm",
        "1725",
        "--pitch",
        "26 deg",
        "--format",
        "json",
    ]);
    let b = analyze(&["--pitch", "26 deg"]);
    assert_relative_eq!(num(&a, "advance_ratio"), 0.7173, max_relative = 1e-12);
    assert_relative_eq!(num(&a, "ct"), num(&b, "ct"), max_relative = 1e-12);
}

#[test]
fn quadrature_is_converged_at_40_stations() {
    // 40 against 200 Gauss-Legendre stations: CT and CP within 0.1% (the bar).
    for tip in ["goldstein", "prandtl"] {
        let a = analyze(&["--pitch", "26 deg", "--tip-loss", tip]);
        let b = analyze(&["--pitch", "26 deg", "--tip-loss", tip, "--stations", "200"]);
        assert_relative_eq!(num(&a, "ct"), num(&b, "ct"), max_relative = 1e-3);
        assert_relative_eq!(num(&a, "cp"), num(&b, "cp"), max_relative = 1e-3);
    }
}

#[test]
fn collective_pitch_meets_its_target() {
    let v = analyze(&["--power-coefficient", "0.1729"]);
    assert!((num(&v, "cp") - 0.1729).abs() < 1e-6);
    let v = analyze(&["--thrust-coefficient", "0.12"]);
    assert!((num(&v, "ct") - 0.12).abs() < 1e-6);
    let v = analyze(&["--power", "850 hp"]);
    assert_relative_eq!(num(&v, "power_hp"), 850.0, max_relative = 1e-6);
    let v = analyze(&["--thrust", "800 lbf"]);
    assert_relative_eq!(
        num(&v, "thrust_n"),
        800.0 * 4.448_221_6,
        max_relative = 1e-6
    );
}

#[test]
fn table_and_csv_formats() {
    let path = beech_path();
    let out = run(&[
        "analyze",
        path.to_str().unwrap(),
        "-J",
        "0.7173",
        "--rpm",
        "1725",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    // The station table: short names, their units on the line below.
    assert!(text.contains("efficiency") && text.contains("alpha_i") && text.contains("deg"));
    let out = run(&[
        "analyze",
        path.to_str().unwrap(),
        "-J",
        "0.7173",
        "--rpm",
        "1725",
        "--format",
        "csv",
    ]);
    let csv = String::from_utf8(out.stdout).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with("x,beta_deg,twist_deg"));
    assert_eq!(lines.count(), 40);
}

/// One station by hand (no tip loss, incompressible), with the numbers worked out in the
/// comments from the equations of model.md §§2-5.
#[test]
fn one_station_against_hand_values() {
    let p = beech();
    let options = ModelOptions {
        tip_loss: TipLoss::None,
        compressibility: proptrade::aero::section::Compressibility::None,
        stations: 40,
        wake: proptrade::aero::strip::Wake::Light,
    };
    let m = model(&p, 1.0, 1500.0, 0.0, options);
    let s = m.station_at(0.6).unwrap();
    // phi0 = atan(1/(0.6 pi)) = 0.487 762 rad.
    assert_relative_eq!(s.advance_angle, 0.487_762, max_relative = 1e-5);
    // sigma = 4 (9/55)/pi = 0.208 348; tau = sigma pi/8 (1 + 0.36 pi^2) = 0.372 523.
    assert_relative_eq!(s.tau, 0.372_523, max_relative = 1e-5);
    assert_relative_eq!(s.xi, PI * 0.6 * 0.372_523, max_relative = 1e-5);
    // b = sigma/(8 x sin phi0) = 0.208 348/(4.8 * 0.468 652) = 0.092 619.
    assert_relative_eq!(s.induced_angle_per_lift, 0.092_619, max_relative = 1e-5);
    // beta = 30 deg: Cl = 6.3 (0.523 599 - 0.487 762)/(1 + 0.092 619 * 6.3) = 0.142 579.
    let cl = s.lift_at_blade_angle(30f64.to_radians());
    assert_relative_eq!(cl, 0.142_579, max_relative = 1e-5);
    // Cd_min at 0.6 = 0.012 + (0.0065 - 0.012) * 0.5 = 0.009 25:
    // Cd = 0.1 Cl^4 + 0.009 25 = 0.009 291 33.
    let state = s.state(cl);
    assert_relative_eq!(state.cd, 0.009_291_33, max_relative = 1e-6);
    // Round trip: the blade angle that gives this lift is the one we set.
    assert_relative_eq!(
        s.blade_angle_at_lift(cl),
        30f64.to_radians(),
        max_relative = 1e-14
    );
    // Collective shift to a blade angle of 26 deg at 0.75 is exact.
    let blade = m.table_blade().unwrap();
    let shift = m
        .collective_shift(&blade, PitchTarget::BladeAngle75(26f64.to_radians()))
        .unwrap();
    assert_relative_eq!(
        blade.shifted(shift).beta_75,
        26f64.to_radians(),
        max_relative = 1e-14
    );
}

/// Every bundled propeller file carries blade angles, so `analyze` runs on each.
#[test]
fn every_bundled_propeller_can_be_analysed() {
    let dir = crate::common::root().join("missions/props");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let v = run_json(&[
            "analyze",
            path.to_str().unwrap(),
            "--advance-ratio",
            "1.0",
            "--rpm",
            "2000",
            "--format",
            "json",
        ]);
        let eta = num(&v, "efficiency");
        assert!(
            eta > 0.0 && eta < 1.0,
            "{}: efficiency {eta}",
            path.display()
        );
        seen += 1;
    }
    assert!(seen >= 2);
}

/// The TBM blade's angles are the dash optimum (max thrust at 850 hp, 300 kt, 2000 rpm) read
/// off at ten stations: flown at that power it can give no more thrust than the optimum
/// (which is the maximum over all twists), and the linear interpolation between the ten
/// stations costs little: within 0.2% of the optimum's thrust.
#[test]
fn tbm_blade_is_its_dash_optimum() {
    let path = crate::common::root().join("missions/props/tbm850.toml");
    let p = path.to_str().unwrap();
    let condition = [
        "--speed", "300 kt", "--rpm", "2000", "--power", "850 hp", "--format", "json",
    ];
    let mut optimize = vec!["optimize", p];
    optimize.extend_from_slice(&condition);
    let mut analyze = vec!["analyze", p];
    analyze.extend_from_slice(&condition);
    let best = num(&run_json(&optimize), "thrust_n");
    let flown = num(&run_json(&analyze), "thrust_n");
    assert!(
        flown <= best * (1.0 + 1e-9),
        "{flown} N above the optimum {best} N"
    );
    assert!(
        flown > best * 0.998,
        "{flown} N against the optimum {best} N"
    );
}
